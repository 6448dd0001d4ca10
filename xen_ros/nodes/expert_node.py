"""``<name>_expert``: one generic expert node, driven by an entry of the expert registry.

The node is the same for every expert (``xen_core.experts.REGISTRY``); only the entry differs:

* it builds the entry's streaming scorer from the ``checkpoint`` parameter (the shipped default
  ``xen_core/weights/<checkpoint>`` when empty) and publishes the calibration carried by the checkpoint once,
  latched (transient-local), on ``xen/<name>/calibration``, so that the fusion never loads weights;
* it subscribes to what the scorer reads from a frame (``frame_inputs``: the camera image, the tracked boxes,
  or both, paired by stamp: :mod:`xen_ros.nodes.expert_inputs`), drops frames that are not on the model-rate
  grid *before* decoding them, builds one :class:`xen_core.inputs.frame.Frame` per model-rate stamp and calls
  ``scorer.update(frame)``, exactly as ``xen score`` does offline;
* it publishes the frame's raw and normalised scores on ``xen/<name>/scores``;
* an expert of ``period`` k > 1 (the registry's, or the ``period`` parameter) scores every k-th model-rate frame
  and only advances its scorer on the others (:func:`xen_core.experts.offline.scheduled_update`, as offline),
  still publishing one message per frame (no score: ``not scheduled``), so the fusion never waits for it;
* it holds a time jump back until it is confirmed (:meth:`ExpertNode.admit`, :class:`xen_core.fusion.stamps.StampGate`):
  by the next stamp continuing from it, or after ``jump_hold`` seconds without another stamp; an isolated stray
  old stamp (the next one continues the old stream) is dropped and counted as ``stray``, never a stream reset.

:class:`ExpertNode` is the common part (the scorer, the stamp and rate gate, the latched calibration, the score
message), :class:`GenericExpertNode` adds the subscriptions of what the scorer reads. A frame whose conversion
fails is still published, with no score, and counted in ``/diagnostics``; no callback ever raises.
"""
from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass
from typing import Any, Callable, Mapping

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import LOWPASS_COLUMNS, get
from xen_core.experts.offline import scheduled_update
from xen_core.fusion.stamps import DUPLICATE, HELD, NEW, StampGate, Verdict
from xen_core.inputs.frame import Frame
from xen_core.inputs.timing import RateSubsampler
from xen_core.scores.calibration import Calibration
from xen_core.scores.normalizer import ScoreNormalizer
from xen_ros.messages.calibration import calibration_to_msg
from xen_ros.messages.common import ConversionError, stamp_to_ns
from xen_ros.messages.diagnostics import NOTHING_TO_SCORE, ScoreValue, scores_to_diagnostic
from xen_ros.messages.qos import QOS_KINDS, subscription_qos
from xen_ros.nodes.base import XenNode
from xen_ros.nodes.diagnostics import diagnostic_array_type, steady_clock
from xen_ros.nodes.expert_inputs import BoxesInput, ImageInput
from xen_ros.nodes.process import die_with_parent, spin_node


@dataclass(frozen=True)
class ScorerBuild:
    """What ``configure`` builds the scorer from: the expert's read-only parameters, or a ready scorer."""

    checkpoint: str
    scorer_class: str
    threads: int
    runtime: str
    period: int
    scorer: Any = None


class ExpertNode(XenNode):
    """Common part of the expert nodes: the scorer, the stamp and rate gate, the calibration and the score message.

    Args:
        spec: The expert's registry entry (``xen_core.experts``).
        scorer: A ready scorer object (tests); default: built by the entry (``spec.build``) from the
            ``checkpoint`` parameter.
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
        self._build = ScorerBuild(ckpt, cls_path, threads, runtime, period, scorer)
        self.scorer = scorer
        self.stamp_gate: StampGate | None = None  # made by configure
        self._held_since = 0.0  # steady time of the jump back the gate holds
        self.stray = 0
        self._bad_boxes_seen = 0
        self.calibration_pub = None
        self._cal_to_publish: Calibration | None = None

    def configure_node(self) -> None:
        """Build the scorer from its checkpoint, the normalisers, the stamp gate and the score publisher."""
        build, spec = self._build, self.spec
        threads = build.threads
        if threads > 0:
            import torch

            torch.set_num_threads(threads)
            try:
                import cv2

                cv2.setNumThreads(threads)  # flow, resizes (process-wide, like torch's)
            except ImportError:
                pass
        self.threads = threads
        scorer = build.scorer
        if scorer is None:
            scorer = spec.build(build.checkpoint or None, build.scorer_class, threads=threads, runtime=build.runtime)
        self.scorer = scorer
        from xen_core.experts.offline import ScoreSchedule, takes_score_flag

        self.schedule = ScoreSchedule(build.period or spec.period)
        self.score_flag = takes_score_flag(scorer)
        self.due = True  # the schedule's verdict on the frame being scored (score_frame)
        self.unscheduled = 0
        cal = getattr(scorer, "calibration", None) or Calibration()
        self.cal = {e: cal.experts[e] for e in spec.columns if e in cal.experts}
        self.normalizers = {e: ScoreNormalizer(e, cal, LOWPASS_COLUMNS) for e in spec.columns}
        self.stamp_gate = StampGate(int(self.jump_threshold * 1e9))
        self.subsampler = RateSubsampler(self.model_rate_hz or None, grid=True)
        self.pub = self.create_publisher(diagnostic_array_type(), self.scores_topic, self.qos_depth)
        self.skipped = 0
        self.not_ready = 0
        self.nothing_frames = 0  # frames the scorer looked at and found nothing to score in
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
        self.stamp_gate = None  # the next configure makes a new one
        if self._build.scorer is None:
            self.scorer = None  # the weights are loaded again by the next configure

    def set_jump_threshold(self, value: float) -> None:
        super().set_jump_threshold(value)
        if self.stamp_gate is not None:
            self.stamp_gate.jump_ns = int(float(value) * 1e9)

    def input_qos(self, kind: str) -> QoSProfile:
        """QoS of the ``kind`` subscription from its ``<kind>_qos`` parameter
        (:func:`xen_ros.messages.qos.subscription_qos`)."""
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
        v = self.stamp_gate.update(stamp_ns, work)
        if v.stray is not None:
            self.stray += 1
            self.bad("stray", f"an isolated stamp {v.stray.stamp * 1e-9:.9f} s dropped" + (
                f" (the stream continued at {stamp_ns * 1e-9:.9f} s)" if v.continued else ""))
        if v.of_held:
            self.bad(DUPLICATE, f"stamp {stamp_ns * 1e-9:.9f} s twice")
            return
        self._take(v)
        if v.kind == HELD:
            if self.jump_hold <= 0:
                self._take(self.stamp_gate.confirm())
            else:
                self._held_since = time.monotonic()
                self.hold_timer.reset()
        elif v.kind != NEW:
            self.bad(v.kind, f"stamp {stamp_ns * 1e-9:.9f} s is not after the last one "
                             f"{self.stamp_gate.last * 1e-9:.9f} s")

    def _take(self, v: Verdict) -> None:
        """Run the work of the frames the gate took, on the rate grid; the stream resets first after a jump."""
        for i, m in enumerate(v.take):
            if i == 0 and v.jump is not None:
                self.reset_stream()
            if not self.subsampler.update(m.stamp * 1e-9):
                self.skipped += 1
                continue
            m.payload()

    def release_held(self) -> None:
        """Timer: a held jump back with no further stamp for ``jump_hold`` seconds is confirmed."""
        if self.stamp_gate.held is not None and time.monotonic() - self._held_since >= self.jump_hold:
            self._take(self.stamp_gate.confirm())
        if self.stamp_gate.held is None:
            self.hold_timer.cancel()  # until the next held jump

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


class GenericExpertNode(ExpertNode):
    """An expert node for any registry entry.

    Args:
        name: Registry name (``scene``, ``interaction``, ``behavior``, or a baseline).
        scorer: A ready scorer (tests); default: built from the ``checkpoint`` parameter.
    """

    def __init__(self, name: str, scorer: Any = None, **kwargs: Any) -> None:
        spec = get(name)
        self.spec = spec
        super().__init__(spec, scorer=scorer, **kwargs)

    def configure_node(self) -> None:
        """The scorer (:class:`ExpertNode`), then the subscriptions of what it reads."""
        super().configure_node()
        spec = self.spec
        needs = tuple(getattr(self.scorer, "frame_inputs", spec.inputs))
        self.need_image, self.need_boxes = "image" in needs, "boxes" in needs
        self.paired = self.need_image and self.need_boxes
        self.image_in = ImageInput(self, self.on_image) if self.need_image else None
        self.boxes_in = BoxesInput(self, self.on_boxes) if self.need_boxes else None
        self.pair_timeout = 0.5
        self.pending: dict[int, dict[str, Any]] = {}
        self.images_without_boxes = 0
        if self.paired:
            self.pair_timeout = float(self.declare_param("pair_timeout", 0.5, "seconds a box message waits for "
                                                         "the image of its stamp", min_value=0.0, max_value=60.0,
                                                         on_set=lambda v: setattr(self, "pair_timeout", v)))
            self.pair_timer = self.create_timer(0.02, self.guarded(self.expire), clock=steady_clock())
        # The latched calibration is published on activate (ExpertNode.on_activated), once these exist.
        self.get_logger().info(f"{spec.name} expert: inputs {','.join(needs)}; scores {','.join(spec.columns)}")

    # -- one input
    def on_image(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("images_in").tick()
        stamp = stamp_to_ns(msg.header.stamp)
        if self.paired:
            self._add(stamp, "image", msg, t_in)
        else:  # off-grid images are dropped by admit, before decoding
            self.admit(stamp, lambda: self.score_frame(stamp, msg.header.frame_id, t_in,
                                                       lambda: self._frame(stamp, msg, None)))

    def on_boxes(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("boxes_in").tick()
        stamp = stamp_to_ns(msg.header.stamp)
        if self.paired:
            self._add(stamp, "boxes", msg, t_in)
        elif self.boxes_in.wait_for_size(stamp, msg, t_in, self._boxes_now):
            return
        else:
            self._boxes_now(stamp, msg, t_in)

    def _boxes_now(self, stamp: int, msg: Any, t_in: float) -> None:
        self.admit(stamp, lambda: self.score_frame(stamp, msg.header.frame_id, t_in,
                                                   lambda: self._frame(stamp, None, msg)))

    def _frame(self, stamp: int, img_msg: Any, boxes_msg: Any) -> dict:
        rgb = None
        if img_msg is not None:
            try:
                rgb = self.image_in.decode(img_msg)
            except ConversionError as e:
                if boxes_msg is None:
                    raise
                self.bad(e.reason, str(e))  # the boxes are still scored, without the image
        boxes = None
        if boxes_msg is not None:
            size = None if rgb is None else (rgb.shape[1], rgb.shape[0])
            boxes = self.boxes_in.boxes(boxes_msg, size)
        elif self.need_boxes:
            boxes = {}
        return scheduled_update(self.scorer, Frame(stamp * 1e-9, rgb, boxes), self.due, self.score_flag)

    # -- two inputs: pair by stamp
    def _add(self, stamp: int, key: str, msg: Any, t_in: float) -> None:
        if self.pending and self.stamp_gate.jumps_back(stamp, max(self.pending)):
            for s in sorted(self.pending):  # a time jump back: finish the old stream first
                self._process(s, paired=False)
        p = self.pending.setdefault(stamp, {"t": t_in})
        if key in p:
            self.bad("duplicate_stamp", f"two {key} messages with stamp {stamp * 1e-9:.9f} s")
            return
        p[key] = msg
        if "boxes" in p and "image" in p:
            # Box messages of earlier stamps cannot be paired in order any more: score them without the image.
            for s in sorted(k for k in self.pending if k < stamp):
                self._process(s, paired=False)
            self._process(stamp, paired=True)

    def expire(self) -> None:
        now = time.monotonic()
        for s in sorted(self.pending):
            if now - self.pending[s]["t"] >= self.pair_timeout:
                self._process(s, paired=False)

    def _process(self, stamp: int, paired: bool) -> None:
        p = self.pending.pop(stamp)
        if "boxes" not in p:
            self.images_without_boxes += 1  # an image without boxes is not a frame of a box expert
            return
        if not paired:
            self.bad("unpaired_boxes", f"no image with stamp {stamp * 1e-9:.9f} s within {self.pair_timeout} s")
        boxes_msg, img_msg = p["boxes"], p.get("image")
        if img_msg is None and self.boxes_in.wait_for_size(stamp, boxes_msg, p["t"], self._boxes_unpaired):
            return
        self._boxes_unpaired(stamp, boxes_msg, p["t"], img_msg)

    def _boxes_unpaired(self, stamp: int, boxes_msg: Any, t_in: float, img_msg: Any = None) -> None:
        self.admit(stamp, lambda: self.score_frame(stamp, boxes_msg.header.frame_id, t_in,
                                                   lambda: self._frame(stamp, img_msg, boxes_msg)))

    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        if self.paired:
            values["pending_pairs"] = len(self.pending)
            values["images_without_boxes"] = self.images_without_boxes
        if self.boxes_in is not None:
            values["boxes_waiting_camera_info"] = len(self.boxes_in.waiting)
            values["boxes_waited_camera_info"] = self.boxes_in.waited
        for k, v in dict(getattr(self.scorer, "missing_inputs", {}) or {}).items():
            values[f"missing_input_{k}"] = int(v)
        return level, msg, values


def main(args: list[str] | None = None, name: str | None = None) -> int:
    """Run the expert ``name`` (or the ``--expert NAME`` argument before ``--ros-args``)."""
    die_with_parent()  # before anything heavy: a killed `xen run` takes this node with it
    argv = list(sys.argv[1:] if args is None else args)
    if name is None:
        if "--expert" in argv:
            i = argv.index("--expert")
            name = argv[i + 1] if i + 1 < len(argv) else ""
            del argv[i:i + 2]
        else:
            print("usage: expert_node --expert NAME [--ros-args ...]", file=sys.stderr)
            return 2
    try:
        spec = get(name)
    except XenError as e:
        print(f"expert_node: error: {e}", file=sys.stderr)
        return 2
    return spin_node(lambda: GenericExpertNode(spec.name), spec.node, [sys.argv[0], *argv])


if __name__ == "__main__":
    sys.exit(main())
