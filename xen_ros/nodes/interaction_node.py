"""``interaction_expert``: tracked boxes in, the interaction score ``int`` out (Sec. 4.2).

Subscribes to ``boxes_topic``: the box cloud (``sensor_msgs/PointCloud2``) or,
with ``boxes_type: vision_msgs`` (or ``auto`` when vision_msgs imports),
``vision_msgs/Detection2DArray``. Boxes are in pixels and are normalised by
the image size: the ``image_width``/``image_height`` parameters, or, when
those are 0, the size in the latest ``sensor_msgs/CameraInfo`` on
``camera_info_topic``. Frames are subsampled by stamp to ``model_rate`` and
fed to :class:`xen_core.experts.interaction.InteractionScorer` (the class ``xen score
interaction`` steps offline). One ``DiagnosticArray`` with status ``xen/int``
per scored frame on ``scores_topic``.
"""
from __future__ import annotations

import sys
import time
from typing import Any

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from xen_core.errors import XenError
from xen_ros import conversions as cv
from xen_ros.nodes.base import ExpertNode, spin_node


class BoxesInput:
    """The box subscription of an expert node: type choice, image size, the 1000-box guard."""

    def __init__(self, node: ExpertNode, callback) -> None:
        self.node = node
        self.topic = node.declare("boxes_topic", "tracks", "tracked boxes topic (relative)", read_only=True)
        kind = node.declare("boxes_type", "auto", "cloud: sensor_msgs/PointCloud2 box cloud; vision_msgs: "
                            "vision_msgs/Detection2DArray; auto: vision_msgs when installed, else cloud",
                            read_only=True)
        self.width = int(node.declare("image_width", 0, "image width (px) the boxes refer to; 0: from camera_info "
                                      "(or from the image, for the behavior expert with a camera)"))
        self.height = int(node.declare("image_height", 0, "image height (px) the boxes refer to; 0: from camera_info"))
        self.info_topic = node.declare("camera_info_topic", "camera/camera_info",
                                       "sensor_msgs/CameraInfo giving the image size when image_width/height are 0",
                                       read_only=True)
        self.max_boxes = int(node.declare("max_boxes", 256, "more boxes than this in one frame are cut to the most "
                                          "confident ones (counted as too_many_boxes); 0: no limit"))
        if kind == "auto":
            kind = "vision_msgs" if cv.vision_msgs_available() else "cloud"
        if kind == "vision_msgs":
            from vision_msgs.msg import Detection2DArray

            msg_type, self.convert = Detection2DArray, cv.detections_to_boxes
        elif kind == "cloud":
            from sensor_msgs.msg import PointCloud2

            msg_type, self.convert = PointCloud2, cv.cloud_to_boxes
        else:
            raise XenError(f"boxes_type must be auto, cloud or vision_msgs, got {kind!r}")
        self.kind = kind
        qos = QoSProfile(depth=node.qos_depth, reliability=ReliabilityPolicy.RELIABLE)
        self.sub = node.create_subscription(msg_type, self.topic, node.guarded(callback), qos)
        self.info_size: tuple[int, int] | None = None
        if not (self.width > 0 and self.height > 0) and self.info_topic:
            from sensor_msgs.msg import CameraInfo

            # Volatile: matches both volatile and transient-local (latched) camera_info publishers.
            info_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                  durability=DurabilityPolicy.VOLATILE)
            self.info_sub = node.create_subscription(CameraInfo, self.info_topic, node.guarded(self.on_info),
                                                     info_qos)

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


class InteractionExpertNode(ExpertNode):
    """The interaction expert node."""

    EXPERT = "interaction"
    SCORES = ("int",)
    DEFAULT_CLASS = "xen_core.experts.interaction:InteractionScorer"

    def __init__(self, scorer: Any = None, **kwargs: Any) -> None:
        super().__init__("interaction_expert", scorer=scorer, **kwargs)
        self.input = BoxesInput(self, self.on_boxes)

    def on_boxes(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("in").tick()
        stamp = cv.stamp_to_ns(msg.header.stamp)
        if not self.gate(stamp):
            return
        self.score_frame(stamp, msg.header.frame_id, t_in,
                         lambda: {"int": self.scorer.update(self.input.boxes(msg))})


def main(args: list[str] | None = None) -> int:
    return spin_node(InteractionExpertNode, "interaction_expert", args)


if __name__ == "__main__":
    sys.exit(main())
