"""``behavior_expert``: tracked boxes (+ flow and image of the same stamp) in, ``beh`` out (Sec. 4.3).

The model's ``inputs`` decide what the node subscribes to:

* ``("box",)`` - the box-only model: boxes only, no camera.
* with ``flow`` and/or ``image``: the node also subscribes (SensorDataQoS) to
  the camera (``image_topic``, raw or compressed like the scene expert) and
  pairs each box message with the image of the **same stamp**. The flow is
  :class:`xen_core.inputs.flow.DISFlow` from the previous model-rate frame to this
  one (none on the first frame after a reset; the scorer uses zeros and counts
  it), exactly as ``xen score behavior`` does offline. A box message whose
  image does not arrive within ``pair_timeout`` seconds is scored without
  flow/image (counted as ``unpaired_boxes``); images without boxes are dropped.
  With ``image_topic`` empty the node runs without a camera.

Frames are subsampled by stamp to ``model_rate``; one ``DiagnosticArray`` with
status ``xen/beh`` per scored frame on ``scores_topic``.
"""
from __future__ import annotations

import sys
import time
from typing import Any

from xen_core.errors import XenError
from xen_ros import conversions as cv
from xen_ros.nodes.interaction_node import BoxesInput
from xen_ros.nodes.base import ExpertNode, spin_node, steady_clock


class BehaviorExpertNode(ExpertNode):
    """The behavior expert node."""

    EXPERT = "behavior"
    SCORES = ("beh",)
    DEFAULT_CLASS = "xen_core.experts.behavior:BehaviorScorer"

    def __init__(self, scorer: Any = None, flow: Any = None, **kwargs: Any) -> None:
        super().__init__("behavior_expert", scorer=scorer, **kwargs)
        self.input = BoxesInput(self, self.on_boxes)
        self.image_topic = self.declare("image_topic", "camera/image_raw", "camera topic (relative); empty: no "
                                        "camera (box-only model)", read_only=True)
        self.transport = self.declare("image_transport", "raw", "raw or compressed (<image_topic>/compressed)",
                                      read_only=True)
        self.pair_timeout = float(self.declare("pair_timeout", 0.5, "seconds a box message waits for the image "
                                               "of its stamp"))
        inputs = tuple(getattr(self.scorer, "inputs", ("box",)))
        self.need_flow, self.need_image = "flow" in inputs, "image" in inputs
        self.use_camera = (self.need_flow or self.need_image) and bool(self.image_topic)
        if (self.need_flow or self.need_image) and not self.image_topic:
            self.get_logger().warning(f"the behavior model needs {','.join(inputs)} but image_topic is empty: "
                                      "running without a camera, flow/image inputs are zeros (counted)")
        self.flow = flow
        self.pending: dict[int, dict[str, Any]] = {}
        self.prev_rgb = None
        self.unpaired_images = 0
        if self.use_camera:
            if self.flow is None and self.need_flow:
                from xen_core.inputs.flow import DISFlow

                self.flow = DISFlow()
            if self.transport == "compressed":
                from sensor_msgs.msg import CompressedImage

                self.img_sub = self.create_subscription(CompressedImage, self.image_topic + "/compressed",
                                                        self.guarded(self.on_image), self.sensor_qos())
                self.decode = cv.compressed_to_rgb
            elif self.transport == "raw":
                from sensor_msgs.msg import Image

                self.img_sub = self.create_subscription(Image, self.image_topic, self.guarded(self.on_image),
                                                        self.sensor_qos())
                self.decode = cv.image_to_rgb
            else:
                raise XenError(f"image_transport must be raw or compressed, got {self.transport!r}")
            self.pair_timer = self.create_timer(0.02, self.guarded(self.expire),
                                                clock=steady_clock())
        self.get_logger().info(f"behavior model inputs {','.join(inputs)}; camera {'on' if self.use_camera else 'off'}")

    # -- box-only
    def on_boxes(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("in").tick()
        stamp = cv.stamp_to_ns(msg.header.stamp)
        if not self.use_camera:
            if self.gate(stamp):
                self.score_frame(stamp, msg.header.frame_id, t_in,
                                 lambda: {"beh": self.scorer.update(self.input.boxes(msg))})
            return
        self._add(stamp, "boxes", msg, t_in)

    # -- with camera: pair by stamp
    def on_image(self, msg: Any) -> None:
        self.meter("images_in").tick()
        self._add(cv.stamp_to_ns(msg.header.stamp), "image", msg, time.monotonic())

    def _add(self, stamp: int, key: str, msg: Any, t_in: float) -> None:
        if self.pending and stamp < max(self.pending) - self.order.jump:
            for s in sorted(self.pending):  # a time jump back: finish the old stream first
                self._process(s, paired=False)
        p = self.pending.setdefault(stamp, {"t": t_in})
        if key in p:
            self.bad("duplicate_stamp", f"two {key} messages with stamp {stamp * 1e-9:.9f} s")
            return
        p[key] = msg
        if "boxes" in p and "image" in p:
            # Box messages of earlier stamps can no longer be paired in order: score them without a camera.
            for s in sorted(k for k in self.pending if k < stamp):
                self._process(s, paired=False)
            self._process(stamp, paired=True)

    def expire(self) -> None:
        now = time.monotonic()
        for s in sorted(self.pending):
            p = self.pending[s]
            if now - p["t"] >= self.pair_timeout:
                self._process(s, paired=False)

    def _process(self, stamp: int, paired: bool) -> None:
        p = self.pending.pop(stamp)
        if "boxes" not in p:
            self.unpaired_images += 1  # an image without boxes: not a frame for this expert
            return
        if not paired:
            self.bad("unpaired_boxes", f"no image with stamp {stamp * 1e-9:.9f} s within {self.pair_timeout} s")
        if not self.gate(stamp):
            return
        boxes_msg, img_msg = p["boxes"], p.get("image")

        def run() -> dict:
            rgb = None
            if img_msg is not None:
                try:
                    rgb = self.decode(img_msg)
                except cv.ConversionError as e:
                    self.bad(e.reason, str(e))  # boxes are still scored, without flow/image
            size = None if rgb is None else (rgb.shape[1], rgb.shape[0])
            boxes = self.input.boxes(boxes_msg, size)
            kw: dict[str, Any] = {}
            if self.need_flow:
                kw["flow"] = (self.flow.compute(self.prev_rgb, rgb)
                              if (rgb is not None and self.prev_rgb is not None) else None)
            if self.need_image:
                kw["image"] = rgb
            self.prev_rgb = rgb
            return {"beh": self.scorer.update(boxes, **kw)}

        self.score_frame(stamp, boxes_msg.header.frame_id, p["t"], run)

    def reset_stream(self) -> None:
        super().reset_stream()
        self.prev_rgb = None

    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        values["camera"] = "on" if self.use_camera else "off"
        values["pending_pairs"] = len(self.pending)
        values["images_without_boxes"] = self.unpaired_images
        for k, v in dict(getattr(self.scorer, "missing_inputs", {}) or {}).items():
            values[f"missing_input_{k}"] = int(v)
        return level, msg, values


def main(args: list[str] | None = None) -> int:
    return spin_node(BehaviorExpertNode, "behavior_expert", args)


if __name__ == "__main__":
    sys.exit(main())
