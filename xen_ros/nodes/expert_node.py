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
from collections import deque
from typing import Any, Callable


from xen_core.errors import XenError
from xen_core.experts import get
from xen_core.experts.offline import scheduled_update
from xen_core.inputs.frame import Frame
from xen_ros.messages.boxes import cloud_to_boxes, detections_to_boxes
from xen_ros.messages.common import ConversionError, stamp_to_ns
from xen_ros.messages.images import compressed_to_rgb, image_to_rgb
from xen_ros.nodes.base import ExpertNode, die_with_parent, spin_node, steady_clock


def lost_counter(node: ExpertNode, topic: str, owner: Any = None):
    """Subscription event callbacks that count a message lost by the middleware as ``message_lost`` (an input-
    level counter: such a message never reaches the callback, issue 20)."""
    from rclpy.event_handler import SubscriptionEventCallbacks

    def lost(info: Any) -> None:
        n = int(getattr(info, "total_count_change", 0) or 0)
        for _ in range(n):
            node.bad("message_lost", f"message(s) on {topic} lost by the middleware")

    return SubscriptionEventCallbacks(message_lost=owner.on_lost if owner is not None else lost)


class BoxesInput:
    """The box subscription of an expert node: message type, image size, the 1000-box guard."""

    def __init__(self, node: ExpertNode, callback) -> None:
        self.node = node
        self.topic = node.declare_param("boxes_topic", "tracks", "tracked boxes topic (relative)", read_only=True)
        kind = node.declare_param("boxes_type", "pointcloud2", "pointcloud2: sensor_msgs/PointCloud2 box cloud "
                                  "(what every xen tool publishes); vision_msgs: vision_msgs/Detection2DArray",
                                  read_only=True, choices=("pointcloud2", "vision_msgs"))
        self.width = int(node.declare_param("image_width", 0, "image width (px) the boxes refer to; 0: from the "
                                            "image or camera_info", min_value=0, max_value=65535,
                                            on_set=lambda v: setattr(self, "width", v)))
        self.height = int(node.declare_param("image_height", 0, "image height (px) the boxes refer to; 0: from "
                                             "the image or camera_info", min_value=0, max_value=65535,
                                             on_set=lambda v: setattr(self, "height", v)))
        self.info_topic = node.declare_param("camera_info_topic", "camera/camera_info", "sensor_msgs/CameraInfo "
                                             "giving the image size when image_width/height are 0", read_only=True)
        self.max_boxes = int(node.declare_param("max_boxes", 256, "more boxes than this in one frame are cut to the "
                                                "most confident ones (counted as too_many_boxes); 0: no limit",
                                                min_value=0, max_value=100000,
                                                on_set=lambda v: setattr(self, "max_boxes", v)))
        if kind == "pointcloud2":
            from sensor_msgs.msg import PointCloud2

            msg_type, self.convert = PointCloud2, cloud_to_boxes
        elif kind == "vision_msgs":
            try:
                from vision_msgs.msg import Detection2DArray
            except ImportError:
                raise XenError("boxes_type vision_msgs: the vision_msgs package is not installed") from None
            msg_type, self.convert = Detection2DArray, detections_to_boxes
        self.info_wait = float(node.declare_param(
            "camera_info_wait", 2.0, "seconds (steady) box messages wait for the first camera_info when the image "
                                     "size is not known yet (image_width/height 0, no image); 0: do not wait",
            min_value=0.0, max_value=60.0, on_set=lambda v: setattr(self, "info_wait", v)))
        self.kind = kind
        self.sub = node.create_subscription(msg_type, self.topic, node.guarded(callback), node.input_qos("boxes"),
                                            event_callbacks=lost_counter(node, self.topic))
        self.info_size: tuple[int, int] | None = None
        #: box messages that came before the image size was known: (stamp, msg, t_in, then), in order
        self.waiting: deque[tuple[int, Any, float, Callable[[int, Any, float], None]]] = deque()
        self.waited = 0
        if self.info_topic:
            from sensor_msgs.msg import CameraInfo

            self.info_sub = node.create_subscription(CameraInfo, self.info_topic, node.guarded(self.on_info),
                                                     node.input_qos("camera_info"))
            # armed only while box messages wait for a camera_info (no idle wake-ups of the executor)
            self.wait_timer = node.create_timer(0.05, node.guarded(self.expire_wait), clock=steady_clock())
            self.wait_timer.cancel()

    def on_info(self, msg: Any) -> None:
        if int(msg.width) > 0 and int(msg.height) > 0:
            self.info_size = (int(msg.width), int(msg.height))
            self.flush_waiting()

    def size_known(self) -> bool:
        return (self.width > 0 and self.height > 0) or self.info_size is not None

    def wait_for_size(self, stamp: int, msg: Any, t_in: float, then: Callable[[int, Any, float], None]) -> bool:
        """Hold a box message while the image size is unknown (a camera_info may come just after the first
        boxes: a bag replay, a tracker faster than the camera driver). True when held: ``then(stamp, msg,
        t_in)`` runs once camera_info gives the size, or after ``camera_info_wait`` seconds (it then fails as
        ``no_image_size``). Order is kept: once one message waits, every later one waits behind it."""
        if not self.info_topic or self.info_wait <= 0 or (self.size_known() and not self.waiting):
            return False
        if len(self.waiting) >= max(1, self.node.qos_depth) * 10:  # bounded: the oldest goes on now
            self._release(1)
        self.waiting.append((stamp, msg, t_in, then))
        self.waited += 1
        self.wait_timer.reset()
        return True

    def flush_waiting(self) -> None:
        self._release(len(self.waiting))

    def _release(self, n: int) -> None:
        for _ in range(min(n, len(self.waiting))):
            stamp, msg, t_in, then = self.waiting.popleft()
            then(stamp, msg, t_in)

    def expire_wait(self) -> None:
        """Timer: box messages that waited ``camera_info_wait`` for a camera_info go on (without a size)."""
        now = time.monotonic()
        while self.waiting and (self.size_known() or now - self.waiting[0][2] >= self.info_wait):
            self._release(1)
        if not self.waiting:
            self.wait_timer.cancel()  # until a message waits again

    def size(self, image_size: tuple[int, int] | None = None) -> tuple[int, int]:
        """The image size (W, H) for normalisation: parameters, else the image's, else camera_info."""
        if self.width > 0 and self.height > 0:
            return self.width, self.height
        if image_size is not None:
            return image_size
        if self.info_size is not None:
            return self.info_size
        raise ConversionError("no_image_size", "image size unknown: set image_width/image_height or publish "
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
        self.topic = node.declare_param("image_topic", "camera/image_raw", "camera topic (relative)", read_only=True)
        transport = node.declare_param("image_transport", "raw", "raw: sensor_msgs/Image on image_topic; "
                                       "compressed: sensor_msgs/CompressedImage on <image_topic>/compressed",
                                       read_only=True, choices=("raw", "compressed"))
        if transport == "compressed":
            from sensor_msgs.msg import CompressedImage

            msg_type, topic, self.decode = CompressedImage, self.topic + "/compressed", compressed_to_rgb
        elif transport == "raw":
            from sensor_msgs.msg import Image

            msg_type, topic, self.decode = Image, self.topic, image_to_rgb
        self.node = node
        self.sub = node.create_subscription(msg_type, topic, node.guarded(callback), node.input_qos("image"),
                                            event_callbacks=lost_counter(node, topic, self))

    def on_lost(self, info: Any) -> None:
        """Messages the middleware lost before the callback (a best-effort image too big for the transport)."""
        n = int(getattr(info, "total_count_change", 0) or 0)
        for _ in range(n):
            self.node.bad("message_lost", f"{n} message(s) on {self.sub.topic_name} lost by the middleware "
                                          f"({int(getattr(info, 'total_count', n))} in all): too big for the "
                                          "transport? (config/fastdds_shm.xml sets a 32 MB shared-memory segment)")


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
