"""``xen demo`` end to end on the bundled clip (no shared data needed), and its overlay video."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from harness import REPO

pytest.importorskip("rclpy", reason="the demo runs the ROS 2 graph")


@pytest.mark.slow
def test_demo_on_the_bundled_clip(tmp_path):
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(60 + os.getpid() % 30)
    env["ROS_LOG_DIR"] = str(tmp_path / "log")
    out = tmp_path / "demo"
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "demo", "-o", str(out)], capture_output=True,
                       text=True, env=env, timeout=400, cwd=tmp_path)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    summary = (out / "summary.txt").read_text()
    # 221 frames at 25 fps -> 89 frames at the 10 Hz model rate, every one fused
    assert "fused 89 frames of 'solidWhiteRight'" in summary, summary
    assert (out / "demo.png").stat().st_size > 10_000
    assert "score=" in p.stdout  # the live line
    assert Path(out / "graph.log").read_text().count("[xen run] started") == 4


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

    env = dict(os.environ, ROS_DOMAIN_ID=os.environ.get("XEN_TEST_DOMAIN_ID", os.environ.get("ROS_DOMAIN_ID", "0")),
               ROS_LOG_DIR=str(tmp_path / "log"), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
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
