"""``scene_expert``: camera images in, FFP and STR scores out (Sec. 4.1).

Subscribes (SensorDataQoS) to ``image_topic`` (``sensor_msgs/Image``) or, with
``image_transport: compressed``, to ``<image_topic>/compressed``
(``sensor_msgs/CompressedImage``). Frames are subsampled by stamp to
``model_rate`` and fed to :class:`xen_core.experts.scene.SceneScorer` - the same
streaming class ``xen score scene`` steps offline. Every scored frame is
published on ``scores_topic`` as a ``DiagnosticArray`` with statuses
``xen/ffp`` and ``xen/str``, stamped with the image stamp; a frame that
cannot be decoded is published with ``valid = false`` and counted.
"""
from __future__ import annotations

import sys
import time
from typing import Any

from xen_ros import conversions as cv
from xen_ros.nodes.base import ExpertNode, spin_node


class SceneExpertNode(ExpertNode):
    """The scene expert node (FFP + STR)."""

    EXPERT = "scene"
    SCORES = ("ffp", "str")
    DEFAULT_CLASS = "xen_core.experts.scene:SceneScorer"
    DEFAULT_THREADS = 2  # convolutions at 256x256 gain from a second core

    def __init__(self, scorer: Any = None, **kwargs: Any) -> None:
        super().__init__("scene_expert", scorer=scorer, **kwargs)
        self.image_topic = self.declare("image_topic", "camera/image_raw", "camera topic (relative)", read_only=True)
        self.transport = self.declare("image_transport", "raw", "raw: sensor_msgs/Image on image_topic; "
                                      "compressed: sensor_msgs/CompressedImage on <image_topic>/compressed",
                                      read_only=True)
        if self.transport == "compressed":
            from sensor_msgs.msg import CompressedImage

            self.sub = self.create_subscription(CompressedImage, self.image_topic + "/compressed",
                                                self.guarded(self.on_image), self.sensor_qos())
            self.decode = cv.compressed_to_rgb
        elif self.transport == "raw":
            from sensor_msgs.msg import Image

            self.sub = self.create_subscription(Image, self.image_topic, self.guarded(self.on_image),
                                                self.sensor_qos())
            self.decode = cv.image_to_rgb
        else:
            raise cv.XenError(f"image_transport must be raw or compressed, got {self.transport!r}")

    def on_image(self, msg: Any) -> None:
        t_in = time.monotonic()
        self.meter("in").tick()
        stamp = cv.stamp_to_ns(msg.header.stamp)
        if not self.gate(stamp):
            return
        self.score_frame(stamp, msg.header.frame_id, t_in, lambda: self.scorer.update(self.decode(msg)))


def main(args: list[str] | None = None) -> int:
    return spin_node(SceneExpertNode, "scene_expert", args)


if __name__ == "__main__":
    sys.exit(main())
