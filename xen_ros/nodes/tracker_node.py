"""``tracker``: camera images in, tracked boxes out - the track front-end online.

Subscribes (SensorDataQoS) to ``image_topic`` (``sensor_msgs/Image``) or, with ``image_transport:
compressed``, to ``<image_topic>/compressed``. Frames are subsampled by stamp to ``model_rate_hz`` on the
``k / model_rate_hz`` grid (:class:`xen_core.inputs.timing.RateSubsampler`, as every expert node does, so the box
experts receive a cloud for exactly the frames they score) and fed to
:class:`xen_core.inputs.track.Tracker` (the detector + tracker that ``xen track`` steps offline). Each processed
frame is published on ``boxes_topic`` as the box cloud (``sensor_msgs/PointCloud2``,
:func:`xen_ros.messages.boxes.boxes_to_cloud`: centre/size in pixels, score, COCO ``class_id``), stamped with the
image stamp and ``frame_id``; a frame without object is an empty cloud (it is still a frame). A time jump
back (bag loop) resets the tracker; a frame that cannot be decoded is counted and gets no cloud.
"""
from __future__ import annotations

import sys
import time
from typing import Any

from rclpy.qos import QoSProfile, ReliabilityPolicy

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.fusion.stamps import HELD, NEW, StampGate
from xen_core.inputs.timing import RateSubsampler
from xen_ros.messages.boxes import Boxes, boxes_to_cloud
from xen_ros.messages.common import stamp_to_ns
from xen_ros.messages.images import compressed_to_rgb, image_to_rgb
from xen_ros.nodes.base import XenNode
from xen_ros.nodes.process import spin_node


class TrackerNode(XenNode):
    """Detector + tracker node publishing the box cloud the interaction and behavior experts read.

    Args:
        tracker: A ready tracker with ``reset()`` / ``update(rgb) -> [TrackedBox]`` (tests); default: a
            :class:`xen_core.inputs.track.Tracker` built from the parameters.
    """

    def __init__(self, tracker: Any = None, **kwargs: Any) -> None:
        super().__init__("tracker", **kwargs)
        self.image_topic = self.declare_param("image_topic", "camera/image_raw", "camera topic (relative)",
                                              read_only=True)
        self.transport = self.declare_param("image_transport", "raw", "raw: sensor_msgs/Image on image_topic; "
                                            "compressed: sensor_msgs/CompressedImage on <image_topic>/compressed",
                                            read_only=True)
        self.boxes_topic = self.declare_param("boxes_topic", "tracks", "tracked boxes out (box cloud, relative)",
                                              read_only=True)
        self.model_rate_hz = float(self.declare_param(
            "model_rate_hz", MODEL_RATE_HZ, "frames per second tracked (by stamp, on the k/rate grid of the experts); "
            "0 tracks every frame", read_only=True))
        method = self.declare_param("tracker", "bytetrack", "tracker of the 'trackers' library: sort, bytetrack, "
                                    "ocsort, botsort (camera-motion compensated)", read_only=True)
        model = self.declare_param("detector_model", "", "detector ONNX; empty: the shipped "
                                   "xen_core/weights/detector.onnx", read_only=True)
        tiles = int(self.declare_param("tiles", 0, "0: detect on the whole frame; 2: also on two strips (3x the "
                                       "time)", read_only=True))
        threads = int(self.declare_param("threads", 1, "intra-op threads of the detector (ONNX Runtime / OpenVINO)",
                                         read_only=True))
        runtime = self.declare_param("runtime", "auto", "detector runtime: auto (INT8 on OpenVINO where its IR is "
                                     "valid, else f32 on ONNX Runtime), onnxruntime, openvino", read_only=True,
                                     choices=("auto", "onnxruntime", "openvino"))
        precision = self.declare_param("precision", "auto", "detector precision: auto (the INT8 IR next to the "
                                       "model when valid), f32, int8", read_only=True,
                                       choices=("auto", "f32", "int8"))
        score = float(self.declare_param("score_threshold", 0.3, "detections below this score are dropped",
                                         read_only=True))
        if tracker is None:
            from xen_core.inputs.detect import Detector
            from xen_core.inputs.track import Tracker

            tracker = Tracker(Detector(model or None, threads=threads, score_threshold=score, tiles=tiles,
                                       runtime=runtime, precision=precision),
                              method=method, model_rate_hz=self.model_rate_hz or MODEL_RATE_HZ)
        self.threads = threads
        self.tracker = tracker
        self.stamp_gate = StampGate(int(self.jump_threshold * 1e9))
        self.subsampler = RateSubsampler(self.model_rate_hz or None, grid=True)
        self.skipped = 0
        self.n_boxes = 0
        from sensor_msgs.msg import PointCloud2

        self.pub = self.create_publisher(PointCloud2, self.boxes_topic,
                                         QoSProfile(depth=self.qos_depth, reliability=ReliabilityPolicy.RELIABLE))
        if self.transport == "compressed":
            from sensor_msgs.msg import CompressedImage

            self.sub = self.create_subscription(CompressedImage, self.image_topic + "/compressed",
                                                self.guarded(self.on_image), self.sensor_qos())
            self.decode = compressed_to_rgb
        elif self.transport == "raw":
            from sensor_msgs.msg import Image

            self.sub = self.create_subscription(Image, self.image_topic, self.guarded(self.on_image),
                                                self.sensor_qos())
            self.decode = image_to_rgb
        else:
            raise XenError(f"image_transport must be raw or compressed, got {self.transport!r}")

    def on_image(self, msg: Any) -> None:
        t_in, cpu0 = time.monotonic(), time.thread_time()
        self.meter("in").tick()
        stamp = stamp_to_ns(msg.header.stamp)
        v = self.stamp_gate.update(stamp)
        if v.kind == HELD:  # a time jump back is confirmed at once
            self.stamp_gate.confirm()
            self.tracker.reset()
            self.subsampler.reset()
            self.resets += 1
            self.get_logger().info("time jump back: tracker reset")
        elif v.kind != NEW:
            self.bad(v.kind, f"stamp {stamp * 1e-9:.9f} s is not after the last one")
            return
        if not self.subsampler.update(stamp * 1e-9):
            self.skipped += 1
            return
        rgb = self.decode(msg)  # a ConversionError is counted by guarded()
        boxes = self.tracker.update(rgb)
        rows = [(b.track_id, *b.cxcywh(), b.score, b.class_id) for b in boxes]
        self.pub.publish(boxes_to_cloud(Boxes.from_pixels(rows), stamp, msg.header.frame_id))
        self.n_boxes += len(rows)
        self.meter("out").tick()
        self.latency.add((time.monotonic() - t_in) * 1e3)
        self.cpu.add((time.thread_time() - cpu0) * 1e3)  # this thread's CPU: detect + track + publish

    def diagnostics_values(self) -> tuple[str, str, dict[str, Any]]:
        level, msg, values = super().diagnostics_values()
        values["skipped_by_rate"] = self.skipped
        values["boxes_total"] = self.n_boxes
        values["threads"] = self.threads
        values["runtime"] = str(getattr(getattr(self.tracker, "detector", None), "runtime", "-"))
        return level, msg, values


def main(args: list[str] | None = None) -> int:
    return spin_node(TrackerNode, "tracker", args)


if __name__ == "__main__":
    sys.exit(main())
