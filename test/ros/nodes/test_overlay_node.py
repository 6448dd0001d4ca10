"""The ``overlay`` node on ``xen/overlay``, and the Foxglove layout that shows it with the score, alarm and health."""
from __future__ import annotations

import numpy as np
import pytest

from harness import make_clip, REPO
from ros_harness import Graph


def test_overlay_node_publishes_one_image_per_fused_frame():
    rclpy = pytest.importorskip("rclpy")
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import Image

    from xen_ros.messages.common import stamp_to_ns
    from xen_ros.messages.images import image_to_rgb
    from xen_ros.nodes.overlay_node import OverlayNode

    g = Graph()
    ov = OverlayNode(context=g.ctx)
    g.ex.add_node(ov)
    got = []
    g.io.create_subscription(Image, "xen/overlay", got.append, QoSProfile(depth=50,
                                                                          reliability=ReliabilityPolicy.RELIABLE))
    try:
        frames, boxes = make_clip(6)
        assert g.spin_until(lambda: g.img_pub.get_subscription_count() >= 2 and g.box_pub.get_subscription_count()
                            >= 3 and g.fusion.state_pub.get_subscription_count() >= 2
                            and g.inter.pub.get_subscription_count() >= 2, 10.0), "overlay not connected"
        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            g.publish(k, rgb, fb)
            assert g.spin_until(lambda: len(got) > k, 10.0), f"no overlay for frame {k}"
        assert len(got) == len(g.states) == 6
        assert [stamp_to_ns(m.header.stamp) for m in got] == [k * 100_000_000 for k in range(6)]
        img = image_to_rgb(got[-1])
        assert img.shape == frames[0].shape and not np.array_equal(img, frames[-1])
    finally:
        g.ex.remove_node(ov)
        ov.destroy_node()
        g.close()


def test_foxglove_layout_shows_score_alarm_health_overlay():
    import json

    d = json.loads((REPO / "docs" / "foxglove_layout.json").read_text())
    text = json.dumps(d["configById"])
    for topic in ("/xen/overlay", "/anomaly_score", "/anomaly_alarm", "/diagnostics", "/xen/fusion/state"):
        assert topic in text, topic

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(d["layout"])) == sorted(d["configById"])  # every panel placed, none dangling
