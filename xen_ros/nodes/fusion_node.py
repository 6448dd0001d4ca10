"""``fusion``: per-expert scores in, the final anomaly score and the alarm out (Sec. 5).

Inputs: the score messages of the expert nodes (``scene_scores_topic``,
``interaction_scores_topic``, ``behavior_scores_topic``; only the sources of
the fused ``experts`` are subscribed).

Alignment rule (deterministic given the scores of each stamp):

1. Scores are grouped by their **source image stamp**.
2. Stamps are fused in increasing order. The oldest pending stamp is fused as
   soon as every expected source has reported for it, or when ``max_wait``
   seconds (steady time) have passed since its first score arrived. A source
   that is *stale* is not waited for.
3. The raw scores of that stamp go to :class:`xen_core.fusion.kalman.XenFusion` (the
   same class ``xen fuse`` steps offline): it low-passes ``int``/``beh``,
   normalises with the calibration merged from the experts' checkpoints and
   steps the Kalman filter. A missing score (a source that did not report, or
   reported ``valid = false``) is ``None``: "not ready" before the expert's
   first score, a skipped component after it - exactly as an empty cell in the
   scores CSV.
4. A score arriving for a stamp that is already fused is dropped and counted
   (``late``); a stamp of a source older than its previous one is dropped and
   counted (``out_of_order``); a jump back by more than ``jump_threshold``
   seconds (a bag loop) finishes the pending stamps and resets the fusion.

Staleness: a source is stale when it sent nothing for ``stale_after`` seconds
of ROS time (``use_sim_time`` honoured) or when the newest stamp seen is more
than ``stale_after`` seconds past its last stamp. Stale sources are named in
``/diagnostics`` and recover as soon as they publish again.

Outputs: ``score_topic`` (``std_msgs/Float32``, reliable), ``alarm_topic``
(``std_msgs/Bool``, reliable, transient-local depth 1 by default so a planner
that starts late gets the latest state), ``state_topic`` (the fusion-state
``DiagnosticArray``, see :mod:`xen_ros.conversions`), ``diagnostics``.
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from typing import Any

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import Calibration
from xen_core.checkpoint import resolve_checkpoint
from xen_core.fusion.kalman import START_MODES, XenFusion, parse_experts
from xen_ros import conversions as cv
from xen_core.fusion.alarm import ALARM_MODES, AlarmGate
from xen_ros.nodes.base import StampOrder, XenNode, spin_node, steady_clock

#: Expert node -> the scores it publishes.
SOURCES = {"scene": ("ffp", "str"), "interaction": ("int",), "behavior": ("beh",)}


@dataclass
class Pending:
    """The scores received so far for one stamp."""

    t_first: float
    frame_id: str
    got: dict[str, dict[str, float | None]] = field(default_factory=dict)


@dataclass
class SourceState:
    """Liveness of one expert source."""

    order: StampOrder
    epoch: int = 0
    seen: bool = False
    last_rx: int = 0  # ROS time (ns) of the last message
    last_stamp: int | None = None
    messages: int = 0
    stale: bool = False
    stale_events: int = 0


class FusionNode(XenNode):
    """The fusion node.

    Args:
        calibration: A ready :class:`Calibration` (tests); default: from the
            ``calibration`` parameter, else merged from the experts' checkpoints.
    """

    def __init__(self, calibration: Calibration | None = None, **kwargs: Any) -> None:
        super().__init__("fusion", **kwargs)
        d = self.declare
        self.experts = parse_experts(d("experts", "ffp,str,int,beh", "experts to fuse: a list like ffp,str,int or "
                                       "a variant S, SI, SIB", read_only=True))
        start = d("start", "all", f"Kalman start mode: {', '.join(START_MODES)}", read_only=True)
        cal_path = d("calibration", "", "calibration JSON (xen calibration show); empty: merged from the "
                                        "experts' checkpoints", read_only=True)
        ckpts = {src: d(f"{src}_checkpoint", "", f"{src} checkpoint whose calibration is used; empty: the "
                                                 "shipped default", read_only=True) for src in SOURCES}
        topics = {src: d(f"{src}_scores_topic", f"xen/{src}/scores", f"scores of the {src} expert",
                         read_only=True) for src in SOURCES}
        self.max_wait = float(d("max_wait", 0.5, "seconds (steady time) a stamp waits for every running expert "
                                                 "after its first score arrived"))
        self.model_rate = float(d("model_rate", MODEL_RATE_HZ, "Hz of the experts' frame grid: scores whose stamps "
                                  "fall in the same 1/rate cell are one frame (an expert that lost the on-grid "
                                  "image keeps the next one); 0 matches exact stamps only", read_only=True))
        self.cells: dict[int, int] = {}  # grid cell -> the stamp that stands for that frame
        self.stale_ns = int(float(d("stale_after", 1.0, "an expert that sent nothing for this long (s, ROS time "
                                                        "or stamp time) is stale and not waited for")) * 1e9)
        alarm_mode = d("alarm_mode", "threshold", f"alarm rule: {', '.join(ALARM_MODES)}; threshold = the "
                                                  "paper's score > tau")
        self.gate = AlarmGate(alarm_mode, float(d("alarm_on_margin", 0.0, "hysteresis: on above tau + margin")),
                              float(d("alarm_off_margin", 0.0, "hysteresis: off below tau - margin")),
                              int(d("alarm_k", 3, "k-of-n: frames above tau needed")),
                              int(d("alarm_n", 5, "k-of-n: window in frames")))
        latched = bool(d("alarm_transient_local", True, "alarm publisher is transient-local (late joiners get "
                                                         "the latest alarm)", read_only=True))
        score_topic = d("score_topic", "anomaly_score", "final anomaly score (std_msgs/Float32)", read_only=True)
        alarm_topic = d("alarm_topic", "anomaly_alarm", "alarm flag (std_msgs/Bool)", read_only=True)
        state_topic = d("state_topic", "xen/fusion/state", "stamped fusion state (DiagnosticArray)",
                        read_only=True)

        if calibration is None:
            if cal_path:
                calibration = Calibration.load(cal_path)
            else:
                calibration = Calibration()
                for src, names in SOURCES.items():
                    if set(names) & set(self.experts):
                        calibration = calibration.merged(resolve_checkpoint(ckpts[src] or None, src).calibration)
        self.fusion = XenFusion(calibration, self.experts, start)
        self.sources = [s for s, names in SOURCES.items() if set(names) & set(self.experts)]
        self.state = {s: SourceState(StampOrder(self.jump_threshold)) for s in self.sources}
        self.pending: dict[int, Pending] = {}
        self.epoch = 0
        self.last_fused: int | None = None
        self.newest: int | None = None
        self.epoch_first: int | None = None
        self.just_reset = True
        self.fused = self.incomplete = self.alarms = 0

        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Bool, Float32

        self.Float32, self.Bool = Float32, Bool
        self.subs = [self.create_subscription(DiagnosticArray, topics[s], self.guarded(self._cb(s)),
                                              QoSProfile(depth=max(self.qos_depth, 10),
                                                         reliability=ReliabilityPolicy.RELIABLE))
                     for s in self.sources]
        rel = QoSProfile(depth=self.qos_depth, reliability=ReliabilityPolicy.RELIABLE)
        self.score_pub = self.create_publisher(Float32, score_topic, rel)
        self.alarm_pub = self.create_publisher(Bool, alarm_topic, QoSProfile(
            depth=1 if latched else self.qos_depth, reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE))
        self.state_pub = self.create_publisher(DiagnosticArray, state_topic, rel)
        self.timer = self.create_timer(0.01, self.guarded(self.try_fuse), clock=steady_clock())
        self.get_logger().info(f"fusing {','.join(self.experts)} ({start}), tau={self.fusion.threshold:.4f}, "
                               f"sources {','.join(self.sources)}, alarm {alarm_mode}")

    def _cb(self, src: str):
        return lambda msg: self.on_scores(src, msg)

    # -- input
    def on_scores(self, src: str, msg: Any) -> None:
        self.meter(f"{src}_in").tick()
        stamp, values = cv.diagnostic_to_scores(msg)
        st = self.state[src]
        kind = st.order.classify(stamp)
        if kind == StampOrder.RESET:
            st.epoch += 1
        elif kind != StampOrder.NEW:
            self.bad(kind, f"{src} stamp {stamp * 1e-9:.9f} s is not after its last one")
            return
        if st.epoch < self.epoch:
            self.bad("old_epoch", f"{src} score from before the last time jump")
            return
        if st.epoch > self.epoch:
            self.time_jump(st.epoch)
        stamp = self.frame_stamp(stamp)
        if self.last_fused is not None and stamp <= self.last_fused:
            self.bad("late", f"{src} score for {stamp * 1e-9:.9f} s arrived after that frame was fused")
            self._alive(src, st, stamp)
            return
        p = self.pending.setdefault(stamp, Pending(time.monotonic(), msg.header.frame_id))
        p.got[src] = {e: v for e, v in values.items() if e in self.experts}
        self._alive(src, st, stamp)
        if self.epoch_first is None:
            self.epoch_first = stamp
        self.newest = stamp if self.newest is None else max(self.newest, stamp)
        self.try_fuse()

    def frame_stamp(self, stamp: int) -> int:
        """The stamp that stands for the model-rate frame of ``stamp`` (the first one seen in its grid cell).

        Every expert subsamples its input on the same grid, so without losses all of them report the same
        stamps and this is the identity. When one expert lost the on-grid image (best-effort camera QoS) it
        scores the next image instead; matching by grid cell keeps that score in the same fused frame.
        """
        if self.model_rate <= 0:
            return stamp
        cell = round(stamp * 1e-9 * self.model_rate)
        key = self.cells.setdefault(cell, stamp)
        if len(self.cells) > 1000:  # forget cells long fused
            for c in sorted(self.cells)[:500]:
                del self.cells[c]
        return key

    def _alive(self, src: str, st: SourceState, stamp: int) -> None:
        st.seen, st.last_rx, st.messages = True, self.now_ns(), st.messages + 1
        st.last_stamp = stamp if st.last_stamp is None else max(st.last_stamp, stamp)
        if st.stale:
            st.stale = False
            self.get_logger().info(f"{src} expert recovered")

    def time_jump(self, epoch: int) -> None:
        """A bag loop / clock reset: fuse what is pending, then restart the filter."""
        for s in sorted(self.pending):
            self.fuse(s, self.pending.pop(s))
        self.fusion.reset()
        self.gate.reset()
        self.epoch = epoch
        self.last_fused = self.newest = self.epoch_first = None
        self.cells.clear()
        for st in self.state.values():
            st.last_stamp = None
            st.last_rx = self.now_ns()
        self.just_reset = True
        self.resets += 1
        self.get_logger().info("time jump back: fusion reset")

    # -- staleness
    def is_stale(self, src: str) -> bool:
        st = self.state[src]
        stale = False
        if st.seen:
            age = self.now_ns() - st.last_rx
            stale = age > self.stale_ns
        if self.newest is not None:
            ref = st.last_stamp if st.last_stamp is not None else self.epoch_first
            if ref is not None and self.newest - ref > self.stale_ns:
                stale = True
        if stale and not st.stale:
            st.stale_events += 1
            self.get_logger().warning(f"{src} expert is stale (nothing for {self.stale_ns * 1e-9:g} s)")
        st.stale = stale
        return stale

    # -- fusion
    def try_fuse(self) -> None:
        now = time.monotonic()
        for src in self.sources:
            self.is_stale(src)
        while self.pending:
            s = min(self.pending)
            p = self.pending[s]
            waiting = [src for src in self.sources if src not in p.got and not self.state[src].stale]
            if waiting and now - p.t_first < self.max_wait:
                return
            del self.pending[s]
            self.fuse(s, p)

    def fuse(self, stamp: int, p: Pending) -> None:
        raw: dict[str, float | None] = {}
        for vals in p.got.values():
            raw.update(vals)
        missing = [src for src in self.sources if src not in p.got]
        step = self.fusion.update(raw)
        alarm = self.gate.update(step.score, step.threshold)
        self.score_pub.publish(self.Float32(data=float(step.score)))
        self.alarm_pub.publish(self.Bool(data=bool(alarm)))
        self.state_pub.publish(cv.fusion_state_to_msg(stamp, p.frame_id, step, alarm, missing, self.just_reset,
                                                      self.get_name()))
        self.just_reset = False
        self.last_fused = stamp
        self.fused += 1
        self.incomplete += bool(missing)
        self.alarms += bool(alarm)
        self.meter("out").tick()
        self.latency.add((time.monotonic() - p.t_first) * 1e3)
        self.age_ms = (self.now_ns() - stamp) * 1e-6

    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        stale = [s for s in self.sources if self.is_stale(s)]
        values.update({"frames_fused": self.fused, "frames_incomplete": self.incomplete, "alarm_frames": self.alarms,
                       "pending": len(self.pending), "threshold": self.fusion.threshold,
                       "experts": ",".join(self.experts), "stale": ",".join(stale),
                       "stamp_age_ms": getattr(self, "age_ms", float("nan"))})
        for s in self.sources:
            st = self.state[s]
            values[f"{s}_stale"] = "true" if st.stale else "false"
            values[f"{s}_messages"] = st.messages
            values[f"{s}_stale_events"] = st.stale_events
        if stale:
            level, msg = "warn", "stale: " + ", ".join(stale) + ("; " + msg if msg != "ok" else "")
        return level, msg, values


def main(args: list[str] | None = None) -> int:
    return spin_node(FusionNode, "fusion", args)


if __name__ == "__main__":
    sys.exit(main())
