"""``<name>_expert``: one generic expert node, driven by an entry of the expert registry.

The node is the same for every expert (``xen_core.experts.REGISTRY``); only the entry differs:

* it builds the entry's streaming scorer from the ``checkpoint`` parameter (the shipped default
  ``xen_core/weights/<checkpoint>`` when empty) and publishes the calibration carried by the checkpoint once,
  latched (transient-local), on ``xen/<name>/calibration``, so that the fusion never loads weights;
* it subscribes to what the scorer reads from a frame (``frame_inputs``: the camera image, the tracked boxes,
  or both, paired by stamp), drops frames that are not on the model-rate grid *before* decoding them, builds
  one :class:`xen_core.inputs.frame.Frame` per model-rate stamp and calls ``scorer.update(frame)``, exactly
  as ``xen score`` does offline;
* it publishes the frame's raw and normalised scores on ``xen/<name>/scores``;
* an expert of ``period`` k > 1 (the registry's, or the ``period`` parameter) scores every k-th model-rate frame
  and only advances its scorer on the others (:func:`xen_core.experts.offline.scheduled_update`, as offline),
  still publishing one message per frame (no score: ``not scheduled``), so the fusion never waits for it.

A frame whose conversion fails is still published, with no score, and counted in ``/diagnostics``; no
callback ever raises.
"""
from __future__ import annotations

import sys
import time
from typing import Any


from xen_core.errors import XenError
from xen_core.experts import get
from xen_core.experts.offline import scheduled_update
from xen_core.inputs.frame import Frame
from xen_ros import conversions as cv
from xen_ros.nodes.base import ExpertNode, spin_node, steady_clock


class BoxesInput:
    """The box subscription of an expert node: message type, image size, the 1000-box guard."""

    def __init__(self, node: ExpertNode, callback) -> None:
        self.node = node
        self.topic = node.declare("boxes_topic", "tracks", "tracked boxes topic (relative)", read_only=True)
        kind = node.declare_param("boxes_type", "pointcloud2", "pointcloud2: sensor_msgs/PointCloud2 box cloud "
                                  "(what every xen tool publishes); vision_msgs: vision_msgs/Detection2DArray",
                                  read_only=True, choices=("pointcloud2", "vision_msgs"))
        self.width = int(node.declare_param("image_width", 0, "image width (px) the boxes refer to; 0: from the "
                                            "image or camera_info", min_value=0, max_value=65535,
                                            on_set=lambda v: setattr(self, "width", v)))
        self.height = int(node.declare_param("image_height", 0, "image height (px) the boxes refer to; 0: from "
                                             "the image or camera_info", min_value=0, max_value=65535,
                                             on_set=lambda v: setattr(self, "height", v)))
        self.info_topic = node.declare("camera_info_topic", "camera/camera_info",
                                       "sensor_msgs/CameraInfo giving the image size when image_width/height are 0",
                                       read_only=True)
        self.max_boxes = int(node.declare_param("max_boxes", 256, "more boxes than this in one frame are cut to the "
                                                "most confident ones (counted as too_many_boxes); 0: no limit",
                                                min_value=0, max_value=100000,
                                                on_set=lambda v: setattr(self, "max_boxes", v)))
        if kind == "pointcloud2":
            from sensor_msgs.msg import PointCloud2

            msg_type, self.convert = PointCloud2, cv.cloud_to_boxes
        elif kind == "vision_msgs":
            try:
                from vision_msgs.msg import Detection2DArray
            except ImportError:
                raise XenError("boxes_type vision_msgs: the vision_msgs package is not installed") from None
            msg_type, self.convert = Detection2DArray, cv.detections_to_boxes
        self.kind = kind
        self.sub = node.create_subscription(msg_type, self.topic, node.guarded(callback), node.input_qos("boxes"))
        self.info_size: tuple[int, int] | None = None
        if self.info_topic:
            from sensor_msgs.msg import CameraInfo

            self.info_sub = node.create_subscription(CameraInfo, self.info_topic, node.guarded(self.on_info),
                                                     node.input_qos("camera_info"))

    def on_info(self, msg: Any) -> None:
        if int(msg.width) > 0 and int(msg.height) > 0:
            self.info_size = (int(msg.width), int(msg.height))

    def size(self, image_size: tuple[int, int] | None = None) -> tuple[int, int]:
        """The image size (W, H) for normalisation: parameters, else the image's, else camera_info."""
        if self.width > 0 and self.height > 0:
            return self.width, self.height
        if image_size is not None:
            return image_size
        if self.info_size is not None:
            return self.info_size
        raise cv.ConversionError("no_image_size", "image size unknown: set image_width/image_height or publish "
                                                  f"sensor_msgs/CameraInfo on {self.info_topic}")

    def boxes(self, msg: Any, image_size: tuple[int, int] | None = None) -> dict[int, list[float]]:
        """Convert one message to normalised boxes ``{track_id: [cx, cy, w, h]}`` (counting bad parts)."""
        b = self.convert(msg)
        if b.duplicates:
            self.node.bad("duplicate_track_id", f"{b.duplicates} box(es) with a repeated track ID dropped")
        b, cut = b.limit(self.max_boxes)
        if cut:
            self.node.bad("too_many_boxes", f"{cut + self.max_boxes} boxes in one frame, kept {self.max_boxes}")
        w, h = self.size(image_size)
        return b.normalized(w, h)


class ImageInput:
    """The camera subscription of an expert node (raw or compressed transport)."""

    def __init__(self, node: ExpertNode, callback) -> None:
        self.topic = node.declare("image_topic", "camera/image_raw", "camera topic (relative)", read_only=True)
        transport = node.declare_param("image_transport", "raw", "raw: sensor_msgs/Image on image_topic; "
                                       "compressed: sensor_msgs/CompressedImage on <image_topic>/compressed",
                                       read_only=True, choices=("raw", "compressed"))
        if transport == "compressed":
            from sensor_msgs.msg import CompressedImage

            msg_type, topic, self.decode = CompressedImage, self.topic + "/compressed", cv.compressed_to_rgb
        elif transport == "raw":
            from sensor_msgs.msg import Image

            msg_type, topic, self.decode = Image, self.topic, cv.image_to_rgb
        self.sub = node.create_subscription(msg_type, topic, node.guarded(callback), node.input_qos("image"))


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
        # Latched, and only now that the subscriptions exist: a lockstep player takes it as "ready".
        self.calibration_pub = self.publish_calibration(self._cal_to_publish)
        self.get_logger().info(f"{spec.name} expert: inputs {','.join(needs)}; scores {','.join(spec.columns)}")

    # -- one input
    def on_image(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("images_in").tick()
        stamp = cv.stamp_to_ns(msg.header.stamp)
        if self.paired:
            self._add(stamp, "image", msg, t_in)
        elif self.gate(stamp):  # off-grid images are dropped here, before decoding
            self.score_frame(stamp, msg.header.frame_id, t_in, lambda: self._frame(stamp, msg, None))

    def on_boxes(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("boxes_in").tick()
        stamp = cv.stamp_to_ns(msg.header.stamp)
        if self.paired:
            self._add(stamp, "boxes", msg, t_in)
        elif self.gate(stamp):
            self.score_frame(stamp, msg.header.frame_id, t_in, lambda: self._frame(stamp, None, msg))

    def _frame(self, stamp: int, img_msg: Any, boxes_msg: Any) -> dict:
        rgb = None
        if img_msg is not None:
            try:
                rgb = self.image_in.decode(img_msg)
            except cv.ConversionError as e:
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
        if self.pending and stamp < max(self.pending) - self.order.jump:
            for s in sorted(self.pending):  # a time jump back: finish the old stream first
                self._process(s, paired=False)
        p = self.pending.setdefault(stamp, {"t": t_in})
        if key in p:
            self.bad("duplicate_stamp", f"two {key} messages with stamp {stamp * 1e-9:.9f} s")
            return
        p[key] = msg
        if "boxes" in p and "image" in p:
            # Box messages of earlier stamps can no longer be paired in order: score them without the image.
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
        if self.gate(stamp):
            boxes_msg, img_msg = p["boxes"], p.get("image")
            self.score_frame(stamp, boxes_msg.header.frame_id, p["t"], lambda: self._frame(stamp, img_msg, boxes_msg))

    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        if self.paired:
            values["pending_pairs"] = len(self.pending)
            values["images_without_boxes"] = self.images_without_boxes
        for k, v in dict(getattr(self.scorer, "missing_inputs", {}) or {}).items():
            values[f"missing_input_{k}"] = int(v)
        return level, msg, values


def main(args: list[str] | None = None, name: str | None = None) -> int:
    """Run the expert ``name`` (or the ``--expert NAME`` argument before ``--ros-args``)."""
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


def scene_main(args: list[str] | None = None) -> int:
    return main(args, "scene")


def interaction_main(args: list[str] | None = None) -> int:
    return main(args, "interaction")


def behavior_main(args: list[str] | None = None) -> int:
    return main(args, "behavior")


if __name__ == "__main__":
    sys.exit(main())
