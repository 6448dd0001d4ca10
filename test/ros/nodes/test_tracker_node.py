"""The ``tracker`` node: a camera topic alone drives a box expert (tracker node + interaction expert node)."""
from __future__ import annotations


import cv2
import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")
pytest.importorskip("onnxruntime", reason="onnxruntime not installed")
pytest.importorskip("trackers", reason="trackers not installed")

from ros_harness import InProcess, reliable  # noqa: E402
from xen_core.inputs.detect import Detections  # noqa: E402
from xen_core.inputs.track import Tracker  # noqa: E402

pytestmark = pytest.mark.ros


class ContentScript:
    """Scripted detections keyed by the frame's top-left pixel (the frame index): two cars moving right."""

    def detect(self, rgb: np.ndarray) -> Detections:
        k = int(rgb[0, 0, 0])
        return Detections(np.array([[100 + 4 * k, 200, 160 + 4 * k, 240], [400 - 3 * k, 180, 440 - 3 * k, 260]], float),
                          np.array([0.8, 0.7]), np.array([2, 2]))


def scripted_frames(n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(0)
    base = cv2.GaussianBlur(rng.integers(0, 255, (360, 700, 3), dtype=np.uint8), (5, 5), 0)
    out = []
    for k in range(n):
        f = np.ascontiguousarray(base[:, k:k + 640])
        f[0, 0, 0] = k
        out.append(f)
    return out


class Rig(InProcess):
    """Tracker node + interaction expert node (real scorer, shipped weights) + a test node, one executor."""

    def __init__(self, tracker: Tracker) -> None:
        from rclpy.parameter import Parameter

        from diagnostic_msgs.msg import DiagnosticArray
        from sensor_msgs.msg import Image, PointCloud2
        from xen_core.experts.interaction import InteractionScorer
        from xen_ros.nodes.expert_node import GenericExpertNode
        from xen_ros.nodes.tracker_node import TrackerNode

        super().__init__("xen_test_tracker_io")
        self.tracker = TrackerNode(tracker=tracker, context=self.ctx,
                                   parameter_overrides=[Parameter("qos_depth", value=50)])
        self.expert = GenericExpertNode(
            "interaction", scorer=InteractionScorer.from_checkpoint(None), context=self.ctx,
            parameter_overrides=[Parameter("image_width", value=640), Parameter("image_height", value=360),
                                 Parameter("qos_depth", value=50), Parameter("boxes_type", value="pointcloud2")])
        q = reliable(50)
        self.img_pub = self.publisher(Image, "camera/image_raw", q)
        self.clouds = self.collect(PointCloud2, "tracks", q)
        self.scores = self.collect(DiagnosticArray, "xen/interaction/scores", q)
        self.add(self.tracker, self.expert, self.io)
        assert self.spin_until(lambda: self.img_pub.get_subscription_count() >= 1
                               and self.tracker.pub.get_subscription_count() >= 2, 10.0)


def _publish_and_collect(rig: Rig, frames: list[np.ndarray], period_ns: int, timeout: float) -> int:
    from xen_ros.messages.images import rgb_to_image

    for k, f in enumerate(frames):
        rig.img_pub.publish(rgb_to_image(f, k * period_ns))
        # Let the tracker take each image before the next (best-effort QoS drops a backlog).
        rig.spin_until(lambda: rig.tracker.meters.get("in") is not None and rig.tracker.meters["in"].total >= k + 1,
                       timeout)
    expected = (len(frames) + 1) // 2 if period_ns == 50_000_000 else len(frames)
    rig.spin_until(lambda: len(rig.clouds) >= expected and len(rig.scores) >= expected, timeout)
    return expected


def test_camera_alone_drives_the_interaction_expert():
    from xen_ros.messages.boxes import cloud_to_boxes
    from xen_ros.messages.common import stamp_to_ns
    from xen_ros.messages.diagnostics import diagnostic_to_scores

    frames = scripted_frames(16)
    rig = Rig(Tracker(ContentScript(), method="botsort"))
    try:
        expected = _publish_and_collect(rig, frames, 50_000_000, 20.0)  # a 20 Hz camera
        assert expected == 8
        # One cloud per model-rate (10 Hz grid) frame, stamped with the image stamp: every other image.
        stamps = [stamp_to_ns(c.header.stamp) for c in rig.clouds]
        assert stamps == [k * 100_000_000 for k in range(8)]
        assert rig.tracker.skipped == 8
        boxes = [cloud_to_boxes(c) for c in rig.clouds]
        # min_hits 2 -> from the second kept frame on both cars, with stable IDs and class car (COCO 2).
        assert all(len(b) == 2 for b in boxes[1:]), [len(b) for b in boxes]
        assert {tuple(sorted(b.track_id.tolist())) for b in boxes[1:]} == {(1, 2)}
        assert set(np.concatenate([b.class_id for b in boxes[1:]]).tolist()) == {2}
        # the cloud carries the scripted detection of image 14 (frame index 14): centre x = 130 + 4 * 14
        last = boxes[-1]
        i = int(np.argmin(last.xywh[:, 0]))
        np.testing.assert_allclose(last.xywh[i], [130 + 4 * 14, 220, 60, 40], atol=1e-3)
        # The expert scored every cloud, and produced a valid interaction score once it had history.
        got = [diagnostic_to_scores(m) for m in rig.scores]
        assert [s for s, _ in got] == stamps
        assert any(v.get("int") is not None for _, v in got)
    finally:
        rig.close()


def test_time_jump_resets_the_tracker():
    from xen_ros.messages.boxes import cloud_to_boxes
    from xen_ros.messages.images import rgb_to_image

    frames = scripted_frames(6)
    rig = Rig(Tracker(ContentScript(), method="sort"))
    try:
        for k, f in enumerate(frames):
            rig.img_pub.publish(rgb_to_image(f, (100 + k) * 100_000_000))
            rig.spin_until(lambda: len(rig.clouds) >= k + 1, 10.0)
        ids_before = {int(t) for c in rig.clouds for t in cloud_to_boxes(c).track_id}
        n = len(rig.clouds)
        for k, f in enumerate(frames[:3]):  # a bag loop: the stamps go back by 10 s
            rig.img_pub.publish(rgb_to_image(f, k * 100_000_000))
            rig.spin_until(lambda: len(rig.clouds) >= n + k + 1, 10.0)
        assert rig.tracker.resets == 1
        after = [cloud_to_boxes(c) for c in rig.clouds[n:]]
        assert len(after[0]) == 0  # a fresh tracker: nothing confirmed on its first frame
        assert {int(t) for b in after for t in b.track_id} <= ids_before and ids_before == {1, 2}
    finally:
        rig.close()


def test_real_detector_on_dad_frames_gives_cars(shared_data):
    from xen_ros.messages.boxes import cloud_to_boxes
    from xen_ros.messages.images import rgb_to_image

    clip = shared_data / "dad" / "000478"
    frames = [cv2.cvtColor(cv2.imread(str(clip / f"{k:03d}.jpg")), cv2.COLOR_BGR2RGB) for k in range(1, 5)]
    rig = Rig(Tracker(method="botsort"))
    try:
        for k, f in enumerate(frames):
            rig.img_pub.publish(rgb_to_image(f, k * 100_000_000))
            rig.spin_until(lambda: len(rig.clouds) >= k + 1, 60.0)
        assert len(rig.clouds) == 4
        last = cloud_to_boxes(rig.clouds[-1])
        assert len(last) >= 3 and set(last.class_id.tolist()) <= {0, 1, 2, 3, 5, 7}
        assert (last.xywh[:, 0] > 0).all() and (last.xywh[:, 0] < 640).all()
    finally:
        rig.close()
