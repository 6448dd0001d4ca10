"""The overlay (issue 20): contributions, colours, the ``overlay`` node on ``xen/overlay``, ``xen demo --video``."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from xen_core.overlay import box_contributions, contribution_color, render_overlay


def test_box_contributions_by_hand():
    class Beh:
        last_object_scores = {3: 0.5, 7: 2.0}

    class Int:
        last_object_scores = None
        last_pairs = [(1, 2, 0.1, 0.4), (1, 5, 0.2, 0.8)]

    assert box_contributions(Beh(), 0.5) == {3: 1.0, 7: 4.0}
    assert box_contributions(Int(), 0.4) == pytest.approx({1: 1.5, 2: 1.0, 5: 2.0})  # mean loss of its pairs
    assert box_contributions(object(), 1.0) == {}
    assert box_contributions(Beh(), None) == {3: 0.5, 7: 2.0}  # no threshold: the raw scores


def test_colours_and_drawing():
    assert contribution_color(None) == (160, 160, 160)
    assert contribution_color(0.0) == (0, 200, 0) and contribution_color(1.0) == (255, 0, 0)
    assert contribution_color(5.0) == (255, 0, 0) and contribution_color(0.5)[0] == 255
    rgb = np.zeros((180, 320, 3), np.uint8)
    out = render_overlay(rgb, {1: (20, 20, 40, 30), 2: (200, 20, 40, 30), 3: (120, 60, 30, 20)},
                         {1: 0.0, 2: 1.2}, [0.1, 0.5, 2.0], tau=1.0, alarm=True, health="degraded", stamp_s=1.5)
    assert out.shape == rgb.shape and out.dtype == np.uint8 and not np.shares_memory(out, rgb)
    assert tuple(out[35, 20]) == (0, 200, 0)  # left edge of box 1: green
    assert tuple(out[35, 200]) == (255, 0, 0)  # box 2 above its threshold: red
    assert tuple(out[70, 120]) == (160, 160, 160)  # box 3: no contribution, grey
    assert tuple(out[90, 319]) == (255, 40, 40)  # the alarm frame
    quiet = render_overlay(rgb, {}, {}, [], tau=None, alarm=False)
    assert tuple(quiet[90, 319]) == (0, 0, 0)


def test_banner_names_nothing_to_score_and_stays_green():
    """An expert that found nothing to score is named in the banner, which keeps the colour of ``ok``."""
    rgb = np.full((360, 640, 3), 255, np.uint8)  # white: the banner's black box is measurable

    def banner(**kw):
        img = render_overlay(rgb, {}, {}, [0.1], tau=1.0, alarm=False, **kw)
        box = img[:30]
        colours = {tuple(int(v) for v in px) for px in box.reshape(-1, 3)}
        return int((img[1].sum(axis=1) == 0).sum()), colours

    w_ok, c_ok = banner()
    w_named, c_named = banner(nothing_to_score=("int", "beh"))
    w_degraded, c_degraded = banner(health="degraded")
    assert w_named > w_ok and (60, 220, 60) in c_named and (255, 170, 0) not in c_named
    assert (255, 170, 0) in c_degraded and (60, 220, 60) in c_ok


def test_overlay_node_publishes_one_image_per_fused_frame():
    rclpy = pytest.importorskip("rclpy")
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import Image

    from test_ros_nodes import Graph, make_clip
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


def test_overlay_video_writes_an_mp4(tmp_path):
    pytest.importorskip("rclpy")
    import cv2

    from xen_ros.messages.images import rgb_to_image
    from xen_ros.commands.demo import OverlayVideo

    v = OverlayVideo(tmp_path / "demo.mp4", 10.0)
    for k in range(12):
        v.add(rgb_to_image(np.full((64, 96, 3), 20 * k, np.uint8), k))
    v.close()
    cap = cv2.VideoCapture(str(tmp_path / "demo.mp4"))
    n = 0
    while cap.read()[0]:
        n += 1
    cap.release()
    assert v.frames == 12 and n == 12


@pytest.mark.slow
def test_demo_video_of_the_box_experts(tmp_path):
    """``xen demo --experts interaction,behavior --video``: demo.mp4 beside demo.png, one overlay per fused frame."""
    pytest.importorskip("rclpy")
    import cv2

    repo = Path(__file__).resolve().parents[2]
    env = dict(os.environ, ROS_DOMAIN_ID=os.environ.get("XEN_TEST_DOMAIN_ID", os.environ.get("ROS_DOMAIN_ID", "0")),
               ROS_LOG_DIR=str(tmp_path / "log"), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONPATH=os.pathsep.join([str(repo), os.environ.get("PYTHONPATH", "")]))
    out = tmp_path / "demo"
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "demo", "--experts", "interaction,behavior", "--video",
                        "-o", str(out)], capture_output=True, text=True, env=env, timeout=600, cwd=tmp_path)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    assert "fused 89 frames" in (out / "summary.txt").read_text()
    cap = cv2.VideoCapture(str(out / "demo.mp4"))
    n = 0
    while cap.read()[0]:
        n += 1
    assert n == 89, (n, p.stdout[-1500:])


def test_foxglove_layout_shows_score_alarm_health_overlay():
    import json

    repo = Path(__file__).resolve().parents[2]
    d = json.loads((repo / "docs" / "foxglove_layout.json").read_text())
    text = json.dumps(d["configById"])
    for topic in ("/xen/overlay", "/anomaly_score", "/anomaly_alarm", "/diagnostics", "/xen/fusion/state"):
        assert topic in text, topic

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(d["layout"])) == sorted(d["configById"])  # every panel placed, none dangling
