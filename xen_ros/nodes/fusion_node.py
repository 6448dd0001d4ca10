"""``fusion``: per-expert scores in, the final anomaly score, the alarm and a stamped health out (Sec. 5).

Glue only: the alignment of the score streams is :class:`xen_core.fusion.align.StampAligner`, the fusion
:class:`xen_core.fusion.kalman.XenFusion` (the class ``xen fuse`` steps offline), the alarm rule
:class:`xen_core.fusion.alarm.AlarmGate`. ``docs/fusion.md`` describes the rule, the health, the watchdog,
the alarm policy and every parameter (declared in :mod:`xen_ros.nodes.fusion_params`).

Inputs, from the expert registry :mod:`xen_core.experts` (the fused experts whose columns are in
``columns``): ``spec.scores_topic`` (``DiagnosticArray`` score messages) and ``spec.calibration_topic``
(latched ``std_msgs/String``, the expert's calibration JSON). A ``calibration_file`` (``xen calibrate``
output) overrides the received calibrations (:mod:`xen_ros.nodes.fusion_calibration`). Until every fused
column has a calibration, scores wait (counted as ``waiting_calibration``) and the node is blind.

Outputs: ``score_topic`` (``std_msgs/Float32``, one per fused frame), ``alarm_topic`` (``std_msgs/Bool``,
per fused frame and, while blind, per watchdog tick with the ``alarm_when_blind`` policy; transient-local
depth 1 by default), ``state_topic`` (the fusion-state ``DiagnosticArray`` of :mod:`xen_ros.messages.diagnostics`,
per fused frame and per watchdog tick while blind, always with ``health``), ``/diagnostics``. The three outputs
offer a deadline (``output_deadline``) and AUTOMATIC liveliness (``liveliness_lease``):
:func:`xen_ros.messages.qos.output_qos`.
"""
from __future__ import annotations

import sys
import time
from typing import Any

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import SCORE_COLUMNS, fused_experts
from xen_core.fusion.alarm import AlarmGate
from xen_core.fusion.align import DROP_REASONS, FusedCell, StampAligner
from xen_core.fusion.freshness import Freshness
from xen_core.fusion.kalman import XenFusion
from xen_core.scores.calibration import Calibration
from xen_ros.messages.calibration import msg_to_calibration
from xen_ros.messages.diagnostics import diagnostic_to_scores, fusion_state_to_msg, nothing_to_score, score_period
from xen_ros.messages.qos import output_qos
from xen_ros.nodes.base import XenNode
from xen_ros.nodes.diagnostics import Latency
from xen_ros.nodes.fusion_calibration import CalibrationIntake
from xen_ros.nodes.fusion_params import FusionParameters
from xen_ros.nodes.process import die_with_parent, spin_node

#: Shortest delay of the wait timer (ns): a wait that ends now (a strict comparison, rounding) is polled
#: again just after, never in a busy loop.
MIN_WAIT_NS = 1_000_000


class FusionNode(FusionParameters, XenNode):
    """The fusion node.

    Args:
        calibration: A ready :class:`Calibration` (tests); it overrides the received calibrations like
            ``calibration_file``.
    """

    def __init__(self, calibration: Calibration | None = None, **kwargs: Any) -> None:
        super().__init__("fusion", **kwargs)
        self._outputs = self._declare_parameters(calibration)
        self.threshold_rule = "paper"
        self.gate = AlarmGate(**self.alarm_cfg)
        self._alarm_dirty: list[str] = []
        self.fusion: XenFusion | None = None

    def configure_node(self) -> None:
        """Load the calibration override, create the aligner, the subscriptions, the publishers and timers."""
        out = self._outputs
        max_wait = float(self.get_parameter("max_wait").value)
        period_wait = float(self.get_parameter("period_wait").value)

        self.specs = {s.name: s for s in fused_experts() if set(s.columns) & set(self.columns)}
        self.sources = tuple(self.specs)
        self.aligner = StampAligner({n: [c for c in s.columns if c in self.columns] for n, s in self.specs.items()},
                                    self.model_rate_hz, max_wait, self.stale_after, self.jump_threshold,
                                    {n: s.period for n, s in self.specs.items()}, period_wait)
        # which columns are fresh, and for how long a score stays fresh (the expert's period on the grid)
        self.freshness = Freshness({c: s.period for s in self.specs.values() for c in s.columns if c in self.columns},
                                   self.model_rate_hz)
        self.last_fresh: tuple[str, ...] = ()
        self.compute = Latency()  # fuse(): filter + alarm + publishing, per frame (latency = wait + this)
        override = out.calibration if out.calibration is not None else (
            Calibration.load(out.calibration_file, SCORE_COLUMNS) if out.calibration_file else None)
        self.calibrations = CalibrationIntake({n: [c for c in s.columns if c in self.columns]
                                               for n, s in self.specs.items()}, self.columns, override)
        self.fusion: XenFusion | None = None
        self.fused = self.incomplete = self.alarms = self.heartbeats = 0
        self.frame_id = ""
        self.last_alarm = False
        self.last_missing: tuple[str, ...] = ()
        self.last_no_score: tuple[str, ...] = ()  # fused columns without a fresh score in the last fused frame
        self.last_nothing: tuple[str, ...] = ()  # ... of which their expert found nothing to score (not a fault)
        self.last_fused_at: float | None = None
        self.last_stamp: int | None = None
        self.t_start: float | None = None
        self.health = "ok"
        self._stale: set[str] = set()
        self._drops_counted: dict[str, int] = {}  # aligner drops already counted by bad()
        self._t_steady: dict[int, float] = {}  # cell -> steady time of its first score (latency)

        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Bool, Float32, String

        self.Float32, self.Bool = Float32, Bool
        score_qos = QoSProfile(depth=max(self.qos_depth, 10), reliability=ReliabilityPolicy.RELIABLE)
        cal_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.subs = []
        for name, spec in self.specs.items():
            self.subs.append(self.create_subscription(DiagnosticArray, spec.scores_topic,
                                                      self.guarded(self._cb(name, self.on_scores)), score_qos))
            self.subs.append(self.create_subscription(  # latched, sent once: taken also while inactive
                String, spec.calibration_topic, self.guarded(self._cb(name, self.on_calibration), always=True),
                cal_qos))
        # reliable; deadline and liveliness offered, so that a planner can ask the middleware whether the fusion
        # still publishes (docs/ros.md); a subscriber that asks for neither matches as before
        rel = output_qos(self.qos_depth, out.deadline, out.lease)
        self.score_pub = self.create_publisher(Float32, out.score_topic, rel)
        self.alarm_pub = self.create_publisher(Bool, out.alarm_topic, output_qos(
            1 if out.alarm_latched else self.qos_depth, out.deadline, out.lease, latched=out.alarm_latched))
        self.state_pub = self.create_publisher(DiagnosticArray, out.state_topic, rel)
        self.now()  # the watchdog's reference before the first frame
        self._build_fusion()
        # a frame waiting for a late score is fused by a message, or by this one-shot timer at the end of its
        # wait (StampAligner.next_deadline), on the node clock like the wait itself; armed only while a frame
        # is pending, so an idle or a complete stream never wakes the executor for it
        self.wait_timer = self.create_timer(1.0, self.guarded(self.step), autostart=False)
        # the watchdog runs on the node clock (use_sim_time honoured)
        tick_hz = self.model_rate_hz if self.model_rate_hz > 0 else MODEL_RATE_HZ  # one tick per model-rate frame
        self.watchdog = self.create_timer(1.0 / tick_hz, self.guarded(self.on_watchdog))
        self.get_logger().info(f"fusing {','.join(self.columns)} ({self.start}) from {','.join(self.sources)}; "
                               f"calibration: {'override' if self.calibrations.override else 'from the experts'}; "
                               f"alarm {self.alarm_cfg['mode']}, when blind: {self.alarm_when_blind}")

    def _cb(self, src: str, fn):
        return lambda msg: fn(src, msg)

    def now(self) -> float:
        """Node clock (s): ROS time, simulated with ``use_sim_time``."""
        t = self.now_ns() * 1e-9
        if self.t_start is None or t < self.t_start:
            self.t_start = t
        return t

    # -- calibration
    def on_calibration(self, src: str, msg: Any) -> None:
        if not self.calibrations.receive(src, msg_to_calibration(msg)):
            return  # the same one again (an expert restarted)
        self.get_logger().info(f"calibration of {src} received ({','.join(self.calibrations.sources[src])})")
        if self.fusion is None or not self.calibrations.overridden(src):
            self._build_fusion(rebuild=self.fusion is not None)

    def _build_fusion(self, rebuild: bool = False) -> None:
        try:
            cal = self.calibrations.merged()
        except XenError as e:
            self.bad("calibration", str(e))
            return
        if any(e not in cal.columns for e in self.columns):
            return
        tau, why = (self.operating_point.threshold_for(self.columns, self.start, cal) if self.operating_point
                    else (None, "operating_point: paper"))
        self.threshold_rule = "operating point" if tau is not None else f"paper Sec. 5.2 ({why})"
        self.fusion = XenFusion(cal, self.columns, self.start, tau)
        if rebuild:
            self.gate.reset()
            self.get_logger().warning("calibration changed: fusion restarted")
        self.get_logger().info(f"fusion ready, tau={self.fusion.threshold:.4f} ({self.threshold_rule})")
        for src, stamp, values, t, frame_id, nothing in self.calibrations.backlog():
            self._add(src, stamp, values, t, frame_id, nothing)
        self.step()

    # -- input
    def on_scores(self, src: str, msg: Any) -> None:
        self.meter(f"{src}_in").tick()
        stamp, values = diagnostic_to_scores(msg)
        nothing = nothing_to_score(msg)
        period = score_period(msg)
        if period is not None and period != self.aligner.periods[src]:
            self.aligner.set_period(src, period)
            for c in self.specs[src].columns:
                if c in self.columns:
                    self.freshness.set_period(c, period)
            self.get_logger().info(f"{src} expert scores one frame in {period}: fresh for "
                                   f"{self.freshness.fresh_for(self.specs[src].columns[0]):g} s")
        now = self.now()
        if self.fusion is None:
            if self.calibrations.wait((src, stamp, values, now, msg.header.frame_id, nothing)):
                self.bad("calibration_wait_overflow", "scores waited too long for a calibration")
            return
        self._add(src, stamp, values, now, msg.header.frame_id, nothing)
        self.step()

    def _add(self, src: str, stamp: int, values: dict, now: float, frame_id: str,
             nothing: tuple[str, ...] = ()) -> None:
        before = sum(self.aligner.dropped.values())
        r = self.aligner.add(src, stamp, values, now, nothing)
        if sum(self.aligner.dropped.values()) != before:
            self._count_drops(src, stamp)
        if r == "ok":
            self._t_steady.setdefault(self.aligner.cell_of(stamp), time.monotonic())
            if len(self._t_steady) > 4096:
                for c in sorted(self._t_steady)[:2048]:
                    del self._t_steady[c]
        if r not in DROP_REASONS and frame_id:
            self.frame_id = frame_id

    def _count_drops(self, src: str, stamp: int) -> None:
        """Count every aligner drop as a bad message, also those decided later than their own message (a held
        stamp found stray when the next one continues the stream)."""
        for reason, n in self.aligner.dropped.items():
            for _ in range(n - self._drops_counted.get(reason, 0)):
                self.bad(reason, f"{src} score stamped {stamp * 1e-9:.9f} s" if reason != "stray"
                         else f"an isolated {src} score stamp dropped (the stream continued at {stamp * 1e-9:.9f} s)")
            self._drops_counted[reason] = n

    # -- fusion
    def step(self) -> None:
        """Fuse every aligned frame that is ready."""
        if self.fusion is None:
            return
        now = self.now()
        for cell in self.aligner.poll(now):
            self.fuse(cell, now)
        self._arm_wait_timer(now)
        stale = set(self.stale_sources())
        for s in sorted(stale - self._stale):  # throttled: a lagging expert may flap around stale_after
            self.get_logger().warning(f"{s} expert is stale (nothing, or lagging, for {self.stale_after:g} s)",
                                      throttle_duration_sec=5.0)
        for s in sorted(self._stale - stale):
            self.get_logger().info(f"{s} expert recovered", throttle_duration_sec=5.0)
        self._stale = stale

    def on_deactivate(self, state: Any) -> Any:
        """Also disarm the wait timer (an inactive node runs no callback; the next message after activate
        arms it again for a frame still pending)."""
        result = super().on_deactivate(state)
        timer = getattr(self, "wait_timer", None)
        if timer is not None:
            timer.cancel()
        return result

    def _arm_wait_timer(self, now: float) -> None:
        """Fire :meth:`step` once, when the oldest pending frame's wait can end without a message; cancel it
        while nothing is pending."""
        timer = getattr(self, "wait_timer", None)
        if timer is None:
            return
        deadline = self.aligner.next_deadline(now)
        if deadline is None:
            timer.cancel()
            return
        timer.timer_period_ns = max(int(round((deadline - now) * 1e9)), MIN_WAIT_NS)
        timer.reset()

    def fuse(self, cell: FusedCell, now: float) -> None:
        t_compute, cpu0 = time.perf_counter(), time.thread_time()
        if cell.reset:
            self.freshness.reset()
        if cell.reset and self.fused:
            self.fusion.reset()
            self.gate.reset()
            self.resets += 1
            self.get_logger().info("time jump back: fusion reset")
        step = self.fusion.update(cell.scores)
        alarm = self.gate.update(step.score, step.threshold)
        stale = self.stale_sources()
        fresh = self.freshness.update(cell.cell, step.contributed,
                                      {c: at for src, at in cell.carried.items() for c in self.specs[src].columns},
                                      cell.nothing_to_score)
        # a column without a fresh score (a source missing, or reporting without a score: not ready, bad
        # input) is out of the score: the planner sees degraded, not ok. A slow expert (period k) between its
        # scored frames is fresh: its score of the last k frames stands. An expert that looked and found
        # nothing to score (no pair, no track long enough) is out of the score too, but that is the scene,
        # not a fault: named in nothing_to_score, health stays ok.
        nothing = self.freshness.nothing_to_score(cell.cell)
        no_score = tuple(e for e in self.columns if e not in fresh and e not in nothing)
        health = "ok" if not no_score and not stale else "degraded"
        self.score_pub.publish(self.Float32(data=float(step.score)))
        self.alarm_pub.publish(self.Bool(data=bool(alarm)))
        self.state_pub.publish(fusion_state_to_msg(cell.stamp, self.frame_id, step, alarm, cell.missing,
                                                      cell.reset, self.get_name(), health, stale,
                                                      fresh=fresh, fresh_for={e: self.freshness.fresh_for(e)
                                                                              for e in self.columns},
                                                      nothing_to_score=nothing))
        self.last_fresh = fresh
        self.last_alarm, self.last_missing, self.last_fused_at, self.last_stamp = alarm, cell.missing, now, cell.stamp
        self.last_no_score, self.last_nothing = no_score, nothing
        self.fused += 1
        self.incomplete += bool(cell.missing)
        self.alarms += bool(alarm)
        self.meter("out").tick()
        t0 = self._t_steady.pop(cell.cell, None)
        if t0 is not None:  # steady time: a simulated clock would quantise the latency
            self.latency.add((time.monotonic() - t0) * 1e3)
        self.compute.add((time.perf_counter() - t_compute) * 1e3)
        self.cpu.add((time.thread_time() - cpu0) * 1e3)
        self._set_health(health)

    def stale_sources(self) -> list[str]:
        return [s for s in self.sources if self.aligner.status[s].stale]

    # -- watchdog
    def is_blind(self, now: float) -> bool:
        """No frame fused for ``stale_after`` seconds of node clock (or none since the start)."""
        ref = self.last_fused_at if self.last_fused_at is not None else self.t_start
        if ref is None or now < ref:  # clock went back
            self.last_fused_at = now if self.last_fused_at is not None else None
            return False
        return now - ref > self.stale_after

    def on_watchdog(self) -> None:
        """Model-rate tick on the node clock: while blind, publish the alarm policy and a heartbeat state."""
        self.step()
        now = self.now()
        if not self.is_blind(now):
            if self.health == "blind" and self.fused:
                self._set_health("degraded" if self.stale_sources() or self.last_no_score
                                 else "ok")
            return
        alarm = {"raise": True, "clear": False, "hold": self.last_alarm}[self.alarm_when_blind]
        self.alarm_pub.publish(self.Bool(data=bool(alarm)))
        stale = list(self.sources) if self.fusion is None else self.stale_sources()
        self.state_pub.publish(fusion_state_to_msg(
            self.now_ns(), self.frame_id, None, alarm, self.sources, False, self.get_name(), "blind", stale,
            self.columns, self.fusion.threshold if self.fusion is not None else None))
        self.heartbeats += 1
        self._set_health("blind")

    def _set_health(self, health: str) -> None:
        if health != self.health:
            self.health = health
            if health == "ok":  # (rclpy: one severity per logging call site)
                self.get_logger().info("health: ok")
            else:
                self.get_logger().warning(f"health: {health}")
            self._publish_diagnostics()  # a planner-facing change is not held back to the next period

    # -- diagnostics
    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        now = self.now()
        stale = self.stale_sources()
        blind = self.is_blind(now)
        cal_missing = self.calibrations.missing()
        values.update({"health": "blind" if blind else self.health, "frames_fused": self.fused,
                       "frames_incomplete": self.incomplete, "alarm_frames": self.alarms,
                       "heartbeats": self.heartbeats, "pending": self.aligner.pending,
                       "threshold": self.fusion.threshold if self.fusion is not None else float("nan"),
                       "threshold_rule": self.threshold_rule,
                       "columns": ",".join(self.columns), "stale": ",".join(stale),
                       "waiting_calibration": self.calibrations.waited,
                       "calibration_missing": ",".join(cal_missing),
                       "calibration_source": "override" if self.calibrations.override is not None else "experts",
                       "time_jumps": self.aligner.time_jumps, "alarm_when_blind": self.alarm_when_blind,
                       "fresh": ",".join(self.last_fresh), "nothing_to_score": ",".join(self.last_nothing),
                       "carried": self.aligner.carried,
                       "max_wait": self.aligner.max_wait, "period_wait": self.aligner.period_wait,
                       **{f"period_{s}": self.aligner.periods[s] for s in self.sources},
                       **self.compute.report("compute"),
                       "last_fused_age_s": (now - self.last_fused_at) if self.last_fused_at is not None
                       else float("nan"),
                       "stamp_age_ms": (self.now_ns() - self.last_stamp) * 1e-6 if self.last_stamp is not None
                       else float("nan")})
        for s in self.sources:
            st = self.aligner.status[s]
            values[f"{s}_stale"] = "true" if st.stale else "false"
            values[f"{s}_messages"] = st.messages
            values[f"{s}_stale_events"] = st.stale_events
            values[f"{s}_calibration"] = "true" if s in self.calibrations.received else "false"
        tail = "" if msg == "ok" else "; " + msg
        if blind:
            why = (f"waiting for calibration of {','.join(cal_missing)}" if cal_missing
                   else f"no fused frame for {self.stale_after:g} s")
            level, msg = "error", f"blind: {why}" + (f"; stale: {', '.join(stale)}" if stale else "") + tail
        elif cal_missing:  # not blind yet (within stale_after of the start), but it cannot fuse: never ok
            level, msg = "warn", f"waiting for calibration of {','.join(cal_missing)}" + tail
        elif stale:
            level, msg = "stale", "stale: " + ", ".join(stale) + tail
        elif self.health == "degraded":
            why = (["missing " + ", ".join(self.last_missing)] if self.last_missing else []) + \
                (["no score for " + ", ".join(self.last_no_score)] if self.last_no_score else [])
            level, msg = "warn", "degraded: " + "; ".join(why) + tail
        return level, msg, values


def main(args: list[str] | None = None) -> int:
    die_with_parent()  # a killed `xen run` takes this node with it
    return spin_node(FusionNode, "fusion", args)


if __name__ == "__main__":
    sys.exit(main())
