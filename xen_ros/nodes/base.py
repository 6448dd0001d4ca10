"""What every xen node shares: declared parameters, bad-message counters, /diagnostics, stamp order.

* :class:`XenNode` declares parameters with descriptions, counts bad messages
  per reason (never raising out of a callback), measures input/output rates and
  per-frame latency, and publishes one ``DiagnosticStatus`` to ``diagnostics``
  every ``diagnostics_period`` seconds (on a steady-clock timer, so it runs
  even while a simulated clock is paused).
* :class:`StampOrder` classifies each message stamp as new, a reset (a jump
  back by more than ``jump_threshold`` seconds: a bag loop or a clock reset) or
  out of order (older than or equal to the last one: dropped and counted).
* Frames are subsampled to the model rate by :class:`xen_core.inputs.timing.RateSubsampler`
  with ``grid=True`` (anchored on ``k / rate``): every node (and the offline
  tools, whose clips start at t = 0) keeps the same stamps of a faster camera,
  even when a node missed the first frame.
* Every xen node is a **lifecycle (managed) node** (:class:`rclpy.lifecycle.LifecycleNode`): the constructor
  declares the parameters; ``configure`` (:meth:`XenNode.configure_node`) loads weights and calibration and
  creates the topics; ``activate`` starts the callbacks (an expert publishes its latched calibration then);
  ``deactivate`` stops them; ``cleanup`` and ``shutdown`` destroy what ``configure`` made. With the parameter
  ``autostart`` (default true: ``xen run``, ``ros2 run``) a node drives ``configure`` and ``activate`` itself
  as it is built, so nothing changes for a user who does not care; ``autostart:=false`` (``xen run
  --managed``) leaves it unconfigured for a vehicle's lifecycle manager. A configuration error
  (:class:`XenError`) fails ``configure`` with its one line; under ``autostart`` the process exits 2.
* A parameter set is all-or-nothing (issue 20): every value of the batch is checked, then the whole batch is
  validated (:meth:`XenNode.validate_parameters`) before any ``on_set`` runs, so a refused set has no side
  effect and the node runs with exactly the values it reports.
* An expert holds a time jump back until it is confirmed (:meth:`ExpertNode.admit`): by the next stamp
  continuing from it, or after ``jump_hold`` seconds without another stamp; an isolated stray old stamp
  (the next one continues the old stream) is dropped and counted as ``stray``, never a stream reset.
* :class:`ExpertNode` is the common part of every expert node (the generic node of
  :mod:`xen_ros.nodes.expert_node`): the scorer (built from its checkpoint), the order/rate gate, the
  latched calibration, and the score message.
"""
from __future__ import annotations

import ctypes
import math
import os
import signal
import time
from collections import Counter, deque
from typing import Any, Callable, Mapping

import rclpy
import rclpy.executors
from dataclasses import dataclass

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import Calibration
from xen_core.errors import XenError
from xen_core.experts import LOWPASS_COLUMNS
from xen_core.scores.normalizer import ScoreNormalizer
from xen_core.inputs.timing import RateSubsampler
from xen_ros.messages.calibration import calibration_to_msg
from xen_ros.messages.common import ConversionError
from xen_ros.messages.diagnostics import NOTHING_TO_SCORE, diagnostic_status, scores_to_diagnostic, ScoreValue
from xen_ros.messages.qos import QOS_KINDS, subscription_qos


def die_with_parent(sig: int = signal.SIGTERM) -> bool:
    """Ask the kernel to send ``sig`` to this process when the ``xen run`` that started it dies.

    ``prctl(PR_SET_PDEATHSIG)`` through ctypes (Linux), only when ``XEN_PARENT_PID`` (set by the launcher)
    names the parent; if the parent is already gone (it died before the call), the signal is sent at once.
    Returns True when the signal is armed.
    """
    want = os.environ.get("XEN_PARENT_PID")
    if not want or not want.isdigit():
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(1, int(sig), 0, 0, 0) != 0:  # PR_SET_PDEATHSIG = 1
            return False
    except (OSError, AttributeError):
        return False
    if os.getppid() != int(want):  # the launcher died before prctl: act as if the signal had come
        os.kill(os.getpid(), sig)
    return True


class StampOrder:
    """Order check of message stamps (integer ns).

    Args:
        jump_s: A stamp earlier than the last one by more than this many seconds is a reset.
    """

    NEW, RESET, DUPLICATE, OLD = "new", "reset", "duplicate_stamp", "out_of_order"

    def __init__(self, jump_s: float = 1.0) -> None:
        self.jump = int(jump_s * 1e9)
        self.last: int | None = None

    def reset(self) -> None:
        self.last = None

    def peek(self, ns: int) -> str:
        """The class of ``ns`` without taking it as the last stamp."""
        if self.last is None or ns > self.last:
            return self.NEW
        if ns < self.last - self.jump:
            return self.RESET
        return self.DUPLICATE if ns == self.last else self.OLD

    def classify(self, ns: int) -> str:
        kind = self.peek(ns)
        if kind in (self.NEW, self.RESET):
            self.last = ns
        return kind


class RateMeter:
    """Counts events and reports their rate over the last report period (steady time)."""

    def __init__(self) -> None:
        self.n = 0
        self.total = 0
        self.t0 = time.monotonic()

    def tick(self, k: int = 1) -> None:
        self.n += k
        self.total += k

    def rate(self) -> float:
        now = time.monotonic()
        r = self.n / max(now - self.t0, 1e-9)
        self.n, self.t0 = 0, now
        return r


class Latency:
    """Per-frame latency samples (ms) over a sliding window of the last ``window`` frames.

    ``report`` gives the last value and the window's p50, p99 and max, so a
    benchmark can read percentiles straight from ``/diagnostics``.
    """

    def __init__(self, window: int = 1000) -> None:
        self.samples: deque[float] = deque(maxlen=window)
        self.last = math.nan

    def add(self, ms: float) -> None:
        self.samples.append(ms)
        self.last = ms

    def report(self, prefix: str) -> dict[str, float]:
        s = sorted(self.samples)

        def pct(q: float) -> float:
            return s[min(len(s) - 1, int(round(q * (len(s) - 1))))] if s else math.nan

        return {f"{prefix}_last_ms": self.last, f"{prefix}_p50_ms": pct(0.50), f"{prefix}_p99_ms": pct(0.99),
                f"{prefix}_max_ms": s[-1] if s else math.nan, f"{prefix}_frames": float(len(s))}


def steady_clock() -> Clock:
    return Clock(clock_type=ClockType.STEADY_TIME)


@dataclass
class ParamSpec:
    """Checks of one declared parameter (see :meth:`XenNode.declare_param`)."""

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


class _AutoStart(type):
    """Metaclass of :class:`XenNode`: once a node is fully built, drive ``configure`` and ``activate`` when its
    ``autostart`` parameter is true (a configuration error raises its :class:`XenError`)."""

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        node = super().__call__(*args, **kwargs)
        try:
            node.autostart()
        except BaseException:
            node.destroy_node()
            raise
        return node


class XenNode(LifecycleNode, metaclass=_AutoStart):
    """Base node: parameters with descriptions, counters, the /diagnostics status and the lifecycle.

    Subclasses declare their parameters in ``__init__`` and build everything else (models, topics,
    timers) in :meth:`configure_node`, which ``configure`` calls; what it creates is destroyed again by
    ``cleanup``/``shutdown``. Callbacks wrapped by :meth:`guarded` run only while the node is active.

    Parameters are declared with :meth:`declare_param`: a type check (a float parameter also takes an int:
    ``max_wait: 1`` in a YAML file), optional range (published in the ``ParameterDescriptor``) or choices,
    and either ``read_only`` or an ``on_set`` callback that applies a new value at run time. One on-set
    callback dispatches every ``set_parameters`` call: a value that fails its check, or whose ``on_set``
    raises :class:`XenError`, is rejected with that reason; a parameter without ``on_set`` that is not
    read-only is stored only (the subclass reads it when it needs it).

    Diagnostics levels come from a recent window (``diagnostics_window`` s): one bad message makes the node
    WARN for that long, not forever; the lifetime counters stay in the values.
    """

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self._specs: dict[str, ParamSpec] = {}
        self._declaring: str | None = None
        self.active = False
        self.config_error: XenError | None = None
        self.inactive_drops = 0
        self._configured: tuple[list, list, list] | None = None  # entities made by configure_node
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.autostart_enabled = bool(self.declare_param(
            "autostart", True, "configure and activate this lifecycle node as it starts (xen run, ros2 run); "
                               "false: stay unconfigured for a lifecycle manager", read_only=True))
        self.qos_depth = int(self.declare_param("qos_depth", 10, "history depth of every subscription and "
                                                "publisher", read_only=True, min_value=1, max_value=100000))
        self.jump_threshold = float(self.declare_param(
            "jump_threshold", 1.0, "a stamp earlier than the last one by more than this (s) is a time jump "
                                   "(bag loop): the streams reset; smaller steps back are dropped as out of order",
            min_value=0.001, max_value=3600.0, on_set=self.set_jump_threshold))
        period = float(self.declare_param("diagnostics_period", 1.0, "seconds between /diagnostics messages",
                                          min_value=0.01, max_value=3600.0, on_set=self._set_diag_period))
        self.diag_window = float(self.declare_param(
            "diagnostics_window", 10.0, "seconds of recent history that set the diagnostics level (a bad "
                                        "message makes the node WARN for this long)", min_value=0.1,
            max_value=86400.0, on_set=lambda v: setattr(self, "diag_window", v)))
        self.diag_topic = self.declare_param("diagnostics_topic", "diagnostics", "diagnostics topic (relative)",
                                             read_only=True)
        self.bad_counts: Counter = Counter()
        self.recent_bad: deque[tuple[float, str]] = deque(maxlen=10000)  # (steady time, reason)
        self.meters: dict[str, RateMeter] = {}
        self.latency = Latency()
        #: Thread CPU time (``time.thread_time``) of each frame's work, beside its wall time (``latency``, the
        #: fusion's ``compute``): wall minus CPU is the time the work waited for a core or the GIL.
        self.cpu = Latency()
        self.resets = 0
        self._diag_pub = self.create_publisher(_diag_type(), self.diag_topic, 10)
        self._diag_timer = self.create_timer(period, self._publish_diagnostics, clock=steady_clock())

    # -- lifecycle
    def configure_node(self) -> None:
        """``configure``: load models and calibration, create topics and timers (subclasses; may raise XenError)."""

    def cleanup_node(self) -> None:
        """``cleanup``/``shutdown``: release what :meth:`configure_node` loaded (its topics are destroyed here)."""

    def on_activated(self) -> None:
        """``activate`` succeeded (subclasses: e.g. publish a latched calibration)."""

    def lifecycle_state(self) -> str:
        """The lifecycle state's label (unconfigured, inactive, active, finalized...)."""
        return str(self._state_machine.current_state[1])

    def autostart(self) -> None:
        """Configure and activate now when ``autostart`` is true.

        Raises:
            XenError: ``configure`` failed (the node's configuration error).
        """
        if not self.autostart_enabled:
            self.get_logger().info("autostart false: unconfigured, waiting for a lifecycle manager")
            return
        if self.trigger_configure() != TransitionCallbackReturn.SUCCESS:
            raise self.config_error or XenError(f"{self.get_name()}: configure failed")
        if self.trigger_activate() != TransitionCallbackReturn.SUCCESS:
            raise XenError(f"{self.get_name()}: activate failed")

    def _entities(self) -> tuple[list, list, list]:
        return list(self.publishers), list(self.subscriptions), list(self.timers)

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        before = self._entities()
        self.config_error = None
        try:
            self.configure_node()
        except Exception as e:  # one clear line; the node stays unconfigured
            self.config_error = e if isinstance(e, XenError) else XenError(f"{type(e).__name__}: {e}")
            if not self.autostart_enabled:  # under autostart, spin_node prints the one line
                self.get_logger().error(f"configure failed: {self.config_error}")
            self._configured = self._new_entities(before)
            self._destroy_configured()
            return TransitionCallbackReturn.FAILURE
        self._configured = self._new_entities(before)
        return TransitionCallbackReturn.SUCCESS

    def _new_entities(self, before: tuple[list, list, list]) -> tuple[list, list, list]:
        return tuple([e for e in now if all(e is not b for b in old)]  # type: ignore[return-value]
                     for now, old in zip(self._entities(), before))

    def _destroy_configured(self) -> None:
        pubs, subs, timers = self._configured or ([], [], [])
        for t in timers:
            self.destroy_timer(t)
        for sub in subs:
            self.destroy_subscription(sub)
        for pub in pubs:
            self.destroy_publisher(pub)
        self._configured = None

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = True
        self.on_activated()
        self.get_logger().info("active")
        return TransitionCallbackReturn.SUCCESS

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        self._destroy_configured()
        self.cleanup_node()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        return self.on_cleanup(state)

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        return TransitionCallbackReturn.SUCCESS

    # -- parameters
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

    def set_jump_threshold(self, value: float) -> None:
        """Live ``jump_threshold``; subclasses extend it to update their stamp checks."""
        self.jump_threshold = float(value)

    def _set_diag_period(self, value: float) -> None:
        self.destroy_timer(self._diag_timer)
        self._diag_timer = self.create_timer(float(value), self._publish_diagnostics, clock=steady_clock())

    def sensor_qos(self) -> QoSProfile:
        """SensorDataQoS (best effort, volatile) with the configured depth."""
        q = QoSProfile(depth=self.qos_depth)
        q.reliability = qos_profile_sensor_data.reliability
        q.durability = qos_profile_sensor_data.durability
        q.history = qos_profile_sensor_data.history
        return q

    # -- counters
    def meter(self, name: str) -> RateMeter:
        return self.meters.setdefault(name, RateMeter())

    def note_recent(self, reason: str, n: int = 1) -> None:
        """Record ``n`` bad events of ``reason`` in the recent window only (those counted elsewhere)."""
        t = time.monotonic()
        for _ in range(max(0, int(n))):
            self.recent_bad.append((t, reason))

    def bad(self, reason: str, detail: str = "") -> None:
        """Count a bad message under ``reason`` and log it (throttled)."""
        self.bad_counts[reason] += 1
        self.recent_bad.append((time.monotonic(), reason))
        self.get_logger().warning(f"bad input ({reason}): {detail}" if detail else f"bad input ({reason})",
                                  throttle_duration_sec=5.0)

    def guarded(self, fn: Callable[..., None], always: bool = False) -> Callable[..., None]:
        """Wrap a callback so that no exception escapes it (counted as ``internal_error``).

        The callback runs only while the node is active (a message that arrives before ``activate`` or after
        ``deactivate`` is counted as ``inactive_drops``), unless ``always`` (configuration data such as a
        latched calibration, which is sent only once).
        """
        def cb(*args: Any) -> None:
            if not (self.active or always):
                self.inactive_drops += 1
                return
            try:
                fn(*args)
            except ConversionError as e:
                self.bad(e.reason, str(e))
            except Exception as e:  # a node never dies of one message
                self.bad("internal_error", f"{type(e).__name__}: {e}")
        return cb

    # -- diagnostics
    def diagnostics_values(self) -> tuple[str, str, dict[str, Any]]:
        """(level, message, values) of this node's status; subclasses extend it."""
        values: dict[str, Any] = {f"rate_{k}_hz": m.rate() for k, m in self.meters.items()}
        values.update({f"count_{k}": m.total for k, m in self.meters.items()})
        values.update(self.latency.report("latency"))
        values.update(self.cpu.report("cpu"))
        values["bad_total"] = sum(self.bad_counts.values())
        values.update({f"bad_{k}": v for k, v in sorted(self.bad_counts.items())})
        values["resets"] = self.resets
        values["inactive_drops"] = self.inactive_drops
        recent = self.recent_bad_counts()
        values["bad_recent"] = sum(recent.values())
        level = "warn" if recent else "ok"
        msg = (f"bad input in the last {self.diag_window:g} s: " + ", ".join(f"{k}={v}" for k, v in sorted(recent.items()))
               if recent else "ok")
        return level, msg, values

    def recent_bad_counts(self) -> Counter:
        """Bad messages per reason within the last ``diagnostics_window`` seconds (steady time)."""
        t = time.monotonic() - self.diag_window
        while self.recent_bad and self.recent_bad[0][0] < t:
            self.recent_bad.popleft()
        return Counter(r for _, r in self.recent_bad)

    def _publish_diagnostics(self) -> None:
        try:
            if self.active:
                level, msg, values = self.diagnostics_values()
            else:  # not configured yet, or deactivated: its counters may not exist
                state = self.lifecycle_state()
                level, msg = "warn", f"lifecycle state {state}" + (f": {self.config_error}" if self.config_error
                                                                  else "")
                values = {"inactive_drops": self.inactive_drops}
            values["lifecycle_state"] = self.lifecycle_state()
            arr = _diag_type()()
            arr.header.stamp = self.get_clock().now().to_msg()
            arr.status.append(diagnostic_status(f"xen: {self.get_name()}", level, msg, values,
                                                   hardware_id=self.get_fully_qualified_name()))
            self._diag_pub.publish(arr)
        except Exception as e:
            self.get_logger().error(f"diagnostics failed: {type(e).__name__}: {e}", throttle_duration_sec=10.0)

    def now_ns(self) -> int:
        """ROS time now (simulated time when ``use_sim_time`` is set)."""
        return self.get_clock().now().nanoseconds


def _diag_type():
    from diagnostic_msgs.msg import DiagnosticArray

    return DiagnosticArray


class ExpertNode(XenNode):
    """Common part of the expert nodes: the scorer, the order/rate gate, the calibration and the score message.

    Args:
        spec: The expert's registry entry (``xen_core.experts``).
        scorer: A ready scorer object (tests); default: built by
            :func:`xen_ros.nodes.expert_node.build_scorer` from the ``checkpoint`` parameter.
    """

    def __init__(self, spec: Any, scorer: Any = None, **kwargs: Any) -> None:
        super().__init__(spec.node, **kwargs)
        self.spec = spec
        ckpt = self.declare_param("checkpoint", "", f"{spec.name} expert checkpoint (.pt); empty: the shipped "
                                  f"default xen_core/weights/{spec.checkpoint}", read_only=True)
        cls_path = self.declare_param("scorer_class", "", "advanced/testing: module:Class of a scorer with the "
                                      "from_checkpoint/reset/update(frame) API; empty: the real expert",
                                      read_only=True)
        self.model_rate_hz = float(self.declare_param("model_rate_hz", MODEL_RATE_HZ,
                                                      "rate (Hz) the model was trained at; a faster input is "
                                                      "subsampled by stamp; 0 keeps every frame", read_only=True,
                                                      min_value=0.0, max_value=1000.0))
        self.scores_topic = self.declare_param("scores_topic", spec.scores_topic,
                                               "per-expert scores (diagnostic_msgs/DiagnosticArray)", read_only=True)
        self.calibration_topic = self.declare_param("calibration_topic", spec.calibration_topic,
                                                    "the checkpoint's calibration, published once, latched "
                                                    "(std_msgs/String, JSON)", read_only=True)
        threads = int(self.declare_param("threads", 1, "intra-op threads of this node's model (0: the runtime's "
                                         "default). The nodes share the CPU: give each a budget that sums to the "
                                         "cores", read_only=True, min_value=0, max_value=256))
        period = int(self.declare_param("period", 0, "model-rate frames per scored frame (multi-rate ensemble): "
                                        "k scores frames 0, k, 2k, ... after a reset and only advances the "
                                        "scorer on the others, as xen score/evaluate do; 0: the registry's "
                                        f"period ({spec.period})", read_only=True, min_value=0, max_value=1000))
        runtime = self.declare_param("runtime", "auto", "inference runtime for experts that offer one",
                                     read_only=True, choices=("auto", "torch", "onnxruntime", "openvino"))
        self.qos_names = {k: self.declare_param(f"{k}_qos", "sensor_data", f"QoS of the {k} subscription: "
                                                "sensor_data (best effort, REP 2003: connects to reliable and "
                                                "best-effort publishers) | reliable | default", read_only=True,
                                                choices=QOS_KINDS)
                          for k in ("image", "boxes", "camera_info")}
        self.jump_hold = float(self.declare_param(
            "jump_hold", 0.5, "seconds (steady) a time jump back waits for the next stamp to confirm it; an "
                              "isolated stray old stamp is dropped (counted as stray), not a stream reset",
            min_value=0.0, max_value=60.0, on_set=lambda v: setattr(self, "jump_hold", v)))
        self._build = (ckpt, cls_path, threads, runtime, scorer, period)
        self.scorer = scorer
        self._held: tuple[int, Callable[[], None], float] | None = None  # a jump back waiting for confirmation
        self.stray = 0
        self._bad_boxes_seen = 0
        self.calibration_pub = None
        self._cal_to_publish: Calibration | None = None

    def configure_node(self) -> None:
        """Build the scorer from its checkpoint, the normalisers, the stamp gate and the score publisher."""
        ckpt, cls_path, threads, runtime, scorer, period = self._build
        spec = self.spec
        if threads > 0:
            import torch

            torch.set_num_threads(threads)
            try:
                import cv2

                cv2.setNumThreads(threads)  # flow, resizes (process-wide, like torch's)
            except ImportError:
                pass
        self.threads = threads
        if scorer is None:
            scorer = spec.build(ckpt or None, cls_path, threads=threads, runtime=runtime)
        self.scorer = scorer
        from xen_core.experts.offline import ScoreSchedule, takes_score_flag

        self.schedule = ScoreSchedule(period or spec.period)
        self.score_flag = takes_score_flag(scorer)
        self.due = True  # the schedule's verdict on the frame being scored (score_frame)
        self.unscheduled = 0
        cal = getattr(scorer, "calibration", None) or Calibration()
        self.cal = {e: cal.experts[e] for e in spec.columns if e in cal.experts}
        self.normalizers = {e: ScoreNormalizer(e, cal, LOWPASS_COLUMNS) for e in spec.columns}
        self.order = StampOrder(self.jump_threshold)
        self.subsampler = RateSubsampler(self.model_rate_hz or None, grid=True)
        self.pub = self.create_publisher(_diag_type(), self.scores_topic, self.qos_depth)
        self.skipped = 0
        self.not_ready = 0
        self.nothing_frames = 0  # frames the scorer looked at and found nothing to score in
        self._held = None
        if not self.cal:
            self.get_logger().warning(f"the {spec.name} checkpoint has no calibration: scores are published "
                                      "without normalised value or WARN level")
        self._cal_to_publish = cal  # published on activate, once the subscriptions exist
        # armed only while a jump back is held (admit), so an idle expert does not wake its executor 20 times a
        # second (each wake-up of an rclpy executor rebuilds its wait set in Python)
        self.hold_timer = self.create_timer(0.05, self.guarded(self.release_held), clock=steady_clock())
        self.hold_timer.cancel()

    def on_activated(self) -> None:
        """Publish the latched calibration (a lockstep player takes it as "ready")."""
        if self.calibration_pub is None and self._cal_to_publish is not None:
            self.calibration_pub = self.publish_calibration(self._cal_to_publish)

    def cleanup_node(self) -> None:
        if self.calibration_pub is not None:
            self.destroy_publisher(self.calibration_pub)
        self.calibration_pub = None
        self._held = None
        if self._build[4] is None:
            self.scorer = None  # the weights are loaded again by the next configure

    def set_jump_threshold(self, value: float) -> None:
        super().set_jump_threshold(value)
        if hasattr(self, "order"):
            self.order.jump = int(float(value) * 1e9)

    def input_qos(self, kind: str) -> QoSProfile:
        """QoS of the ``kind`` subscription from its ``<kind>_qos`` parameter (:func:`cv.subscription_qos`)."""
        return subscription_qos(self.qos_names.get(kind, "sensor_data"), self.qos_depth)

    def publish_calibration(self, cal: Calibration):
        """Publish this expert's calibration once on its latched topic (``calibration_topic``).

        The fusion node merges these instead of loading the checkpoints (weights) itself. Returns the
        publisher (kept alive so that late subscribers still get the message), None without a calibration.
        """
        from std_msgs.msg import String

        cols = [e for e in self.spec.columns if e in cal.experts]
        if not cols:
            return None
        pub = self.create_publisher(String, self.calibration_topic, QoSProfile(
            depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
        pub.publish(calibration_to_msg(cal, cols))
        return pub

    def reset_stream(self) -> None:
        """A time jump: restart the scorer and the rate grid."""
        self.scorer.reset()
        self.subsampler.reset()
        self.schedule.reset()
        for n in self.normalizers.values():
            n.reset()
        self.resets += 1
        self.get_logger().info("time jump back: stream reset")

    def admit(self, stamp_ns: int, work: Callable[[], None]) -> None:
        """Order and rate gate with a held time jump: run ``work`` (score the frame) when its stamp passes.

        A stamp more than ``jump_threshold`` before the last one is held (with its ``work``) until the next
        stamp: if that one continues from the held stamp, or none came within ``jump_hold`` seconds, the jump
        is confirmed (the stream resets and the held frame is scored); if it continues the old stream, the
        held stamp was stray: dropped and counted (``stray``), the stream goes on untouched.
        """
        if self._held is not None:
            h_stamp, h_work, _ = self._held
            if self.order.peek(stamp_ns) == StampOrder.NEW:  # the old stream goes on: the held one was stray
                self._held = None
                self.stray += 1
                self.bad("stray", f"an isolated stamp {h_stamp * 1e-9:.9f} s dropped (the stream continued at "
                                  f"{stamp_ns * 1e-9:.9f} s)")
            elif stamp_ns == h_stamp:
                self.bad(StampOrder.DUPLICATE, f"stamp {stamp_ns * 1e-9:.9f} s twice")
                return
            elif h_stamp < stamp_ns <= h_stamp + self.order.jump:  # continues from the held stamp: a jump
                self._confirm_held()
            else:  # led nowhere: stray, and this one is judged on its own
                self._held = None
                self.stray += 1
                self.bad("stray", f"an isolated stamp {h_stamp * 1e-9:.9f} s dropped")
        kind = self.order.peek(stamp_ns)
        if kind == StampOrder.RESET:
            if self.jump_hold <= 0:
                self.order.classify(stamp_ns)
                self.reset_stream()
                self._run_on_grid(stamp_ns, work)
            else:
                self._held = (stamp_ns, work, time.monotonic())
                self.hold_timer.reset()
            return
        if kind != StampOrder.NEW:
            self.bad(kind, f"stamp {stamp_ns * 1e-9:.9f} s is not after the last one {self.order.last * 1e-9:.9f} s")
            return
        self.order.classify(stamp_ns)
        self._run_on_grid(stamp_ns, work)

    def _run_on_grid(self, stamp_ns: int, work: Callable[[], None]) -> None:
        if not self.subsampler.update(stamp_ns * 1e-9):
            self.skipped += 1
            return
        work()

    def _confirm_held(self) -> None:
        h_stamp, h_work, _ = self._held
        self._held = None
        self.order.classify(h_stamp)
        self.reset_stream()
        self._run_on_grid(h_stamp, h_work)

    def release_held(self) -> None:
        """Timer: a held jump back with no further stamp for ``jump_hold`` seconds is confirmed."""
        if self._held is not None and time.monotonic() - self._held[2] >= self.jump_hold:
            self._confirm_held()
        if self._held is None:
            self.hold_timer.cancel()  # until the next held jump

    def gate(self, stamp_ns: int) -> bool:
        """Order and rate gate: True when the frame stamped ``stamp_ns`` is to be scored (no held jumps;
        the expert node uses :meth:`admit`)."""
        kind = self.order.classify(stamp_ns)
        if kind == StampOrder.RESET:
            self.reset_stream()
        elif kind != StampOrder.NEW:
            self.bad(kind, f"stamp {stamp_ns * 1e-9:.9f} s is not after the last one {self.order.last * 1e-9:.9f} s")
            return False
        if not self.subsampler.update(stamp_ns * 1e-9):
            self.skipped += 1
            return False
        return True

    def publish_scores(self, stamp_ns: int, frame_id: str, raw: Mapping[str, float | None], t_in: float,
                       message: str = "", nothing_to_score: bool = False) -> None:
        """Publish one frame's raw scores (None = no score) with normalised value and WARN level.

        ``message`` goes with the columns without a score, and ``nothing_to_score`` (the scorer looked and
        found nothing to score) marks them; every status carries the expert's ``period`` (the fusion takes its
        schedule from it)."""
        values = {}
        for e in self.spec.columns:
            v = raw.get(e)
            v = None if v is None or not math.isfinite(v) else float(v)
            norm = self.normalizers[e]
            signal, z = norm.update(v)
            values[e] = ScoreValue(v, z, norm.above_threshold(signal), signal if norm.lowpass is not None else None,
                                   message if v is None else "", nothing_to_score and v is None)
        if all(s.raw is None for s in values.values()):
            if not self.due:
                self.unscheduled += 1
            elif nothing_to_score:
                self.nothing_frames += 1
            else:
                self.not_ready += 1
        self.pub.publish(scores_to_diagnostic(stamp_ns, frame_id, values, self.get_name(),
                                                 {"period": self.schedule.period, **(self.box_scores_extra(raw) or {})}))
        self.meter("out").tick()
        self.latency.add((time.monotonic() - t_in) * 1e3)

    def box_scores_extra(self, raw: Mapping[str, float | None]) -> dict[str, str] | None:
        """``{"box_scores": JSON {track_id: score / threshold}}`` of a box expert's frame (the overlay colours
        boxes by it: :func:`xen_core.overlay.box_contributions`), None for other experts or without a score."""
        if "boxes" not in self.spec.inputs or all(raw.get(e) is None for e in self.spec.columns):
            return None
        import json

        from xen_core.overlay import box_contributions

        col = self.spec.columns[0]
        c = box_contributions(self.scorer, self.cal[col].threshold if col in self.cal else None)
        return {"box_scores": json.dumps({str(k): round(v, 4) for k, v in c.items()})} if c else None

    def score_frame(self, stamp_ns: int, frame_id: str, t_in: float, fn: Callable[[], Mapping[str, Any]]) -> None:
        """Run ``fn`` (the scorer update, which reads :attr:`due`: the schedule's verdict on this frame) and
        publish; a failure publishes an invalid score and is counted. The thread CPU time of it all (decode,
        update, publish) goes to :attr:`cpu`."""
        cpu0 = time.thread_time()
        self.due = self.schedule.due()
        nothing = False
        try:
            raw = fn()
            # the scorer's own verdict on its None (no pair, no track long enough), read right after its update
            nothing = self.due and bool(getattr(self.scorer, "nothing_to_score", False))
            msg = (NOTHING_TO_SCORE if nothing else "") if self.due else "not scheduled"
        except ConversionError as e:
            self.bad(e.reason, str(e))
            raw, msg = {}, f"bad input: {e.reason}"
        except XenError as e:
            self.bad("rejected", str(e))
            raw, msg = {}, "bad input: rejected"
        except Exception as e:
            self.bad("internal_error", f"{type(e).__name__}: {e}")
            raw, msg = {}, "internal error"
        self.publish_scores(stamp_ns, frame_id, raw, t_in, msg, nothing)
        self.cpu.add((time.thread_time() - cpu0) * 1e3)
        bb = getattr(self.scorer, "bad_boxes", None)
        if bb is not None:  # the scorer's lifetime counter -> the recent window
            if int(bb) > self._bad_boxes_seen:
                self.note_recent("bad_boxes", int(bb) - self._bad_boxes_seen)
            self._bad_boxes_seen = int(bb)

    def diagnostics_values(self) -> tuple[str, str, dict[str, Any]]:
        level, msg, values = super().diagnostics_values()
        values["skipped_by_rate"] = self.skipped
        values["frames_not_ready"] = self.not_ready
        values["frames_nothing_to_score"] = self.nothing_frames
        values["period"] = self.schedule.period
        values["threads"] = self.threads
        values["runtime"] = str(getattr(getattr(self.scorer, "runtime", None), "name", "torch"))
        values["frames_not_scheduled"] = self.unscheduled
        values["stray"] = self.stray
        bb = getattr(self.scorer, "bad_boxes", None)
        if bb is not None:  # lifetime counts in the values; the level follows the recent window (bad_boxes)
            values["bad_boxes"] = int(bb)
            for k, v in (getattr(self.scorer, "bad_box_reasons", None) or {}).items():
                values[f"bad_boxes_{k}"] = int(v)
        return level, msg, values


def spin_node(factory: Callable[[], Node], name: str, args: list[str] | None = None) -> int:
    """``rclpy.init``, build the node, spin until Ctrl-C / SIGTERM, shut down cleanly. Returns an exit status."""
    import signal
    import sys

    die_with_parent()  # (again: idempotent) every node of `xen run` dies with it
    rclpy.init(args=args)
    node = None
    try:
        signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
        node = factory()
        rclpy.spin(node)
    except KeyboardInterrupt:
        pass
    except XenError as e:
        print(f"{name}: error: {e}", file=sys.stderr)
        return 2
    except rclpy.executors.ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return 0
