"""The xen lifecycle node: the base of every xen node, its common parameters and its lifecycle.

* Every xen node is a **lifecycle (managed) node** (:class:`rclpy.lifecycle.LifecycleNode`): the constructor
  declares the parameters; ``configure`` (:meth:`XenNode.configure_node`) loads weights and calibration and
  creates the topics; ``activate`` starts the callbacks (an expert publishes its latched calibration then);
  ``deactivate`` stops them; ``cleanup`` and ``shutdown`` destroy what ``configure`` made. With the parameter
  ``autostart`` (default true: ``xen run``, ``ros2 run``) a node drives ``configure`` and ``activate`` itself
  as it is built, so nothing changes for a user who does not care; ``autostart:=false`` (``xen run
  --managed``) leaves it unconfigured for a vehicle's lifecycle manager. A configuration error
  (:class:`XenError`) fails ``configure`` with its one line; under ``autostart`` the process exits 2
  (:func:`xen_ros.nodes.process.spin_node`).
* Its parameters are declared and set as :mod:`xen_ros.nodes.parameters` describes (checked, all-or-nothing),
  its counters and ``/diagnostics`` status are :mod:`xen_ros.nodes.diagnostics`.
* Message stamps are checked by :class:`xen_core.fusion.stamps.StampGate` (``jump_threshold``) and frames are
  subsampled to the model rate by :class:`xen_core.inputs.timing.RateSubsampler` with ``grid=True`` (anchored on
  ``k / model_rate_hz``): every node (and the offline tools, whose clips start at t = 0) keeps the same stamps of a faster
  camera, even when a node missed the first frame.
"""
from __future__ import annotations

from typing import Any, Callable

from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn
from rclpy.qos import QoSProfile, qos_profile_sensor_data

from xen_core.errors import XenError
from xen_ros.messages.common import ConversionError
from xen_ros.nodes.diagnostics import NodeDiagnostics
from xen_ros.nodes.parameters import NodeParameters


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


class XenNode(NodeParameters, NodeDiagnostics, LifecycleNode, metaclass=_AutoStart):
    """Base node: parameters with descriptions, counters, the /diagnostics status and the lifecycle.

    Subclasses declare their parameters in ``__init__`` (:meth:`declare_param`) and build everything else
    (models, topics, timers) in :meth:`configure_node`, which ``configure`` calls; what it creates is destroyed
    again by ``cleanup``/``shutdown``. Callbacks wrapped by :meth:`guarded` run only while the node is active.
    """

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self._start_parameters()
        self.active = False
        self.config_error: XenError | None = None
        self.inactive_drops = 0
        self._configured: tuple[list, list, list] | None = None  # entities made by configure_node
        self.autostart_enabled = bool(self.declare_param(
            "autostart", True, "configure and activate this lifecycle node as it starts (xen run, ros2 run); "
                               "false: stay unconfigured for a lifecycle manager", read_only=True))
        self.qos_depth = int(self.declare_param("qos_depth", 10, "history depth of every subscription and "
                                                "publisher", read_only=True, min_value=1, max_value=100000))
        self.jump_threshold = float(self.declare_param(
            "jump_threshold", 1.0, "a stamp earlier than the last one by more than this (s) is a time jump "
                                   "(bag loop): the streams reset; smaller steps back are dropped as out of order",
            min_value=0.001, max_value=3600.0, on_set=self.set_jump_threshold))
        interval_s = float(self.declare_param("diagnostics_period", 1.0, "seconds between /diagnostics messages",
                                              min_value=0.01, max_value=3600.0, on_set=self._set_diag_period))
        self.diag_window = float(self.declare_param(
            "diagnostics_window", 10.0, "seconds of recent history that set the diagnostics level (a bad "
                                        "message makes the node WARN for this long)", min_value=0.1,
            max_value=86400.0, on_set=lambda v: setattr(self, "diag_window", v)))
        self.diag_topic = self.declare_param("diagnostics_topic", "diagnostics", "diagnostics topic (relative)",
                                             read_only=True)
        self._start_diagnostics(interval_s)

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

    # -- common parameters
    def set_jump_threshold(self, value: float) -> None:
        """Live ``jump_threshold``; subclasses extend it to update their stamp checks."""
        self.jump_threshold = float(value)

    def sensor_qos(self) -> QoSProfile:
        """SensorDataQoS (best effort, volatile) with the configured depth."""
        q = QoSProfile(depth=self.qos_depth)
        q.reliability = qos_profile_sensor_data.reliability
        q.durability = qos_profile_sensor_data.durability
        q.history = qos_profile_sensor_data.history
        return q

    def now_ns(self) -> int:
        """ROS time now (simulated time when ``use_sim_time`` is set)."""
        return self.get_clock().now().nanoseconds
