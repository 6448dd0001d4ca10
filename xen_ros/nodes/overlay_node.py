"""``overlay``: a picture of what xen sees, for rviz or Foxglove (optional: ``xen run --overlay``).

Subscribes to the camera, the tracked boxes, the box experts' scores (their ``box_scores``: each box's score
over its expert's threshold) and the fusion state; for every fused frame it publishes on ``xen/overlay``
(``sensor_msgs/Image``, ``rgb8``, the camera's stamp) the camera image of that stamp with the boxes coloured by
their anomaly contribution, the trace of the fused score with τ, and the alarm and health
(:func:`xen_core.overlay.render_overlay`). Off by default: the graph without it publishes nothing extra.
"""
from __future__ import annotations

import json
import sys
from collections import OrderedDict, deque
from typing import Any

from rclpy.qos import QoSProfile, ReliabilityPolicy

from xen_core.experts import fused_experts
from xen_ros.messages.boxes import cloud_to_boxes
from xen_ros.messages.common import stamp_to_ns
from xen_ros.messages.diagnostics import msg_to_fusion_state
from xen_ros.messages.images import compressed_to_rgb, image_to_rgb, rgb_to_image
from xen_ros.nodes.base import XenNode
from xen_ros.nodes.process import die_with_parent, spin_node

#: Images and box messages kept per stamp, waiting for their fused state.
KEEP = 60


class OverlayNode(XenNode):
    """The overlay node (a lifecycle node like the others)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("overlay", **kwargs)
        P = self.declare_param
        self.image_topic = P("image_topic", "camera/image_raw", "camera topic (relative)", read_only=True)
        self.transport = P("image_transport", "raw", "raw | compressed (<image_topic>/compressed)", read_only=True,
                           choices=("raw", "compressed"))
        self.boxes_topic = P("boxes_topic", "tracks", "tracked boxes (box cloud)", read_only=True)
        self.state_topic = P("state_topic", "xen/fusion/state", "the fusion state", read_only=True)
        self.overlay_topic = P("overlay_topic", "xen/overlay", "overlay image out (sensor_msgs/Image rgb8)",
                               read_only=True)
        self.trace_len = int(P("trace_frames", 100, "fused frames in the score trace", min_value=2,
                               max_value=100000, on_set=lambda v: setattr(self, "trace_len", v)))

    def configure_node(self) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from sensor_msgs.msg import CompressedImage, Image, PointCloud2

        self.images: OrderedDict[int, Any] = OrderedDict()
        self.boxes: OrderedDict[int, Any] = OrderedDict()
        self.contrib: OrderedDict[int, dict[int, float]] = OrderedDict()
        self.trace: deque[float] = deque(maxlen=100000)
        self.published = self.no_image = 0
        q = self.sensor_qos()
        if self.transport == "compressed":
            self.create_subscription(CompressedImage, self.image_topic + "/compressed",
                                     self.guarded(lambda m: self._keep(self.images, m, compressed_to_rgb)), q)
        else:
            self.create_subscription(Image, self.image_topic,
                                     self.guarded(lambda m: self._keep(self.images, m, image_to_rgb)), q)
        self.create_subscription(PointCloud2, self.boxes_topic, self.guarded(lambda m: self._keep(self.boxes, m)), q)
        rel = QoSProfile(depth=max(self.qos_depth, 10), reliability=ReliabilityPolicy.RELIABLE)
        for spec in fused_experts():
            if "boxes" in spec.inputs:
                self.create_subscription(DiagnosticArray, spec.scores_topic, self.guarded(self.on_scores), rel)
        self.create_subscription(DiagnosticArray, self.state_topic, self.guarded(self.on_state), rel)
        self.pub = self.create_publisher(Image, self.overlay_topic, self.qos_depth)
        self.get_logger().info(f"overlay on {self.overlay_topic}")

    def _keep(self, store: OrderedDict, msg: Any, decode=None) -> None:
        store[stamp_to_ns(msg.header.stamp)] = (msg, decode)
        while len(store) > KEEP:
            store.popitem(last=False)

    def on_scores(self, msg: Any) -> None:
        stamp = stamp_to_ns(msg.header.stamp)
        for st in msg.status:
            for kv in st.values:
                if kv.key == "box_scores":
                    c = self.contrib.setdefault(stamp, {})
                    for k, v in json.loads(kv.value).items():
                        c[int(k)] = max(float(v), c.get(int(k), float("-inf")))
        while len(self.contrib) > KEEP:
            self.contrib.popitem(last=False)

    def on_state(self, msg: Any) -> None:
        from xen_core.overlay import render_overlay

        stamp, st = msg_to_fusion_state(msg)
        if not st.get("fused", True):
            return
        self.trace.append(float(st.get("score", float("nan"))))
        img = self.images.get(stamp)
        if img is None:
            self.no_image += 1
            return
        rgb = img[1](img[0])
        boxes_px = {}
        if stamp in self.boxes:
            b = cloud_to_boxes(self.boxes[stamp][0])
            boxes_px = {int(t): (x - w / 2, y - h / 2, w, h) for t, (x, y, w, h) in zip(b.track_id, b.xywh)}
        out = render_overlay(rgb, boxes_px, self.contrib.get(stamp, {}), list(self.trace)[-self.trace_len:],
                             st.get("threshold"), bool(st.get("alarm")), str(st.get("health", "ok")), stamp * 1e-9,
                             self.trace_len, tuple(st.get("nothing_to_score", ())))
        self.pub.publish(rgb_to_image(out, stamp, img[0].header.frame_id or "camera"))
        self.published += 1
        self.meter("out").tick()

    def diagnostics_values(self):
        level, msg, values = super().diagnostics_values()
        values.update({"overlays": self.published, "fused_without_image": self.no_image})
        return level, msg, values


def main(args: list[str] | None = None) -> int:
    die_with_parent()
    return spin_node(OverlayNode, "overlay", args)


if __name__ == "__main__":
    sys.exit(main())
