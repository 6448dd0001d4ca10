"""Parameter declaration and checking for xen nodes: described, typed, ranged parameters set all-or-nothing.

:meth:`NodeParameters.declare_param` declares a parameter with its description, a type check (a float parameter
also takes an int: ``max_wait: 1`` in a YAML file), an optional range (published in the ``ParameterDescriptor``)
or choices, and either ``read_only`` or an ``on_set`` callback that applies a new value at run time. One on-set
callback dispatches every ``set_parameters`` call, and a set is all-or-nothing: every value of the batch is
checked, then the whole batch is validated (:meth:`NodeParameters.validate_parameters`) before any ``on_set``
runs, so a refused set has no side effect and the node runs with exactly the values it reports. A parameter
without ``on_set`` that is not read-only is stored only (the node reads it when it needs it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult

from xen_core.errors import XenError


@dataclass
class ParamSpec:
    """Checks of one declared parameter (see :meth:`NodeParameters.declare_param`)."""

    kind: type
    min_value: float | None = None
    max_value: float | None = None
    choices: tuple[str, ...] | None = None
    on_set: Callable[[Any], None] | None = None

    def check(self, name: str, value: Any) -> tuple[Any, str]:
        """``(coerced value, "")`` or ``(None, reason)``."""
        if self.kind is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return None, f"{name} must be a number, got {type(value).__name__} {value!r}"
            value = float(value)
            if not math.isfinite(value):
                return None, f"{name} must be finite, got {value}"
        elif self.kind is int:
            if isinstance(value, bool) or not isinstance(value, int):
                return None, f"{name} must be an integer, got {type(value).__name__} {value!r}"
        elif not isinstance(value, self.kind):
            return None, f"{name} must be a {self.kind.__name__}, got {type(value).__name__} {value!r}"
        if self.min_value is not None and value < self.min_value:
            return None, f"{name} = {value} is below its minimum {self.min_value:g}"
        if self.max_value is not None and value > self.max_value:
            return None, f"{name} = {value} is above its maximum {self.max_value:g}"
        if self.choices is not None and value not in self.choices:
            return None, f"{name} = {value!r} is not one of {', '.join(self.choices)}"
        return value, ""


class NodeParameters:
    """The parameter part of :class:`xen_ros.nodes.base.XenNode` (a mixin of an rclpy node).

    A value that fails its check, or whose ``on_set`` raises :class:`XenError`, is rejected with that reason.
    """

    def _start_parameters(self) -> None:
        """Before the first :meth:`declare_param`: no spec yet, and the one on-set callback."""
        self._specs: dict[str, ParamSpec] = {}
        self._declaring: str | None = None
        self.add_on_set_parameters_callback(self._on_set_parameters)

    def declare_param(self, name: str, default: Any, description: str, *, read_only: bool = False,
                      min_value: float | None = None, max_value: float | None = None,
                      choices: tuple[str, ...] | list[str] | None = None,
                      on_set: Callable[[Any], None] | None = None) -> Any:
        """Declare a checked parameter and return its (coerced) value.

        Args:
            name: Parameter name.
            default: Default value; its type is the parameter's type (a float one also takes ints).
            description: Shown by ``ros2 param describe``.
            read_only: Setting it at run time is refused.
            min_value, max_value: Inclusive range (``floating_point_range`` / ``integer_range``).
            choices: Allowed string values (listed in ``additional_constraints``).
            on_set: Called with the new (coerced) value when it is set at run time; may raise
                :class:`XenError` to reject it. Not called for the initial value.

        Raises:
            XenError: The initial value (default or override) fails its check.
        """
        kind = float if isinstance(default, float) else type(default)
        spec = ParamSpec(kind, min_value, max_value, tuple(choices) if choices is not None else None, on_set)
        desc = ParameterDescriptor(description=description, read_only=read_only, dynamic_typing=kind is float)
        if min_value is not None or max_value is not None:
            lo = min_value if min_value is not None else (-1e300 if kind is float else -2**62)
            hi = max_value if max_value is not None else (1e300 if kind is float else 2**62)
            if kind is float:
                desc.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
            elif kind is int:
                desc.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=0)]
        if choices is not None:
            desc.additional_constraints = "one of: " + ", ".join(choices)
        self._specs[name] = spec
        if self.has_parameter(name):  # configured again after a cleanup: the current value
            value = self.get_parameter(name).value
            coerced, reason = spec.check(name, value)
            if reason:
                raise XenError(f"{self.get_name()}: parameter {reason}")
            return coerced
        self._declaring = name
        try:
            value = self.declare_parameter(name, default, desc).value
        except Exception as e:  # rclpy's InvalidParameterValueException / type errors: one clear line
            reason = getattr(e, "reason", None) or str(e).strip().splitlines()[-1]
            raise XenError(f"{self.get_name()}: parameter {name}: {reason}") from None
        finally:
            self._declaring = None
        coerced, reason = spec.check(name, value)
        if reason:
            raise XenError(f"{self.get_name()}: parameter {reason}")
        return coerced

    def validate_parameters(self, batch: dict[str, Any]) -> str:
        """Check a whole batch of new values (already type/range checked) before any is applied.

        Args:
            batch: ``{name: coerced value}`` of one ``set_parameters`` call (an atomic set: all its values).

        Returns:
            "" to accept, else the one-line reason to refuse the whole batch. Subclasses check values that
            depend on each other (``alarm_k <= alarm_n``) here; ``on_set`` callbacks must then not fail.
        """
        return ""

    def parameters_applied(self, names: list[str]) -> None:
        """After every ``on_set`` of an accepted batch ran (subclasses: rebuild what depends on several)."""

    def _on_set_parameters(self, params: list) -> SetParametersResult:
        checked = []
        for p in params:
            spec = self._specs.get(p.name)
            if spec is None:
                continue
            value, reason = spec.check(p.name, p.value)
            if reason:
                return SetParametersResult(successful=False, reason=reason)
            checked.append((p.name, spec, value))
        if self._declaring is not None:
            return SetParametersResult(successful=True)
        try:
            reason = self.validate_parameters({name: value for name, _, value in checked})
        except XenError as e:
            reason = str(e)
        if reason:
            return SetParametersResult(successful=False, reason=reason)
        for name, spec, value in checked:
            if spec.on_set is not None:
                try:
                    spec.on_set(value)
                except XenError as e:  # a contract breach: validate_parameters should have refused it
                    self.get_logger().error(f"parameter {name} = {value!r} accepted but not applied: {e}")
                    return SetParametersResult(successful=False, reason=str(e))
        self.parameters_applied([name for name, _, _ in checked])
        return SetParametersResult(successful=True)
