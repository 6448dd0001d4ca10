"""The subscriptions of an expert node: the camera image (raw or compressed) and the tracked boxes.

:class:`ImageInput` subscribes to the camera and decodes its messages; :class:`BoxesInput` subscribes to the box
messages (a box cloud or ``vision_msgs``), converts them to normalised boxes (the image size from the
parameters, the image or ``camera_info``; a box message may wait for the first ``camera_info``) and cuts a
frame with too many boxes. A message the middleware lost is counted as ``message_lost``
(:func:`lost_counter`).
"""
from __future__ import annotations

import time
from collections import deque
from typing import TYPE_CHECKING, Any, Callable

from xen_core.errors import XenError
from xen_ros.messages.boxes import cloud_to_boxes, detections_to_boxes
from xen_ros.messages.common import ConversionError
from xen_ros.messages.images import compressed_to_rgb, image_to_rgb
from xen_ros.nodes.diagnostics import steady_clock

if TYPE_CHECKING:
    from xen_ros.nodes.expert_node import ExpertNode


def lost_counter(node: ExpertNode, topic: str, owner: Any = None):
    """Subscription event callbacks that count a message lost by the middleware as ``message_lost`` (an input-
    level counter: such a message never reaches the callback)."""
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
