"""``xen demo`` end to end on the bundled clip: no shared data needed."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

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
