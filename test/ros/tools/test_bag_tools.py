"""Bag tools: ``xen bag from-video`` round trip, ``xen bag record`` / ``play`` stop cleanly on SIGINT / SIGTERM,
``*.bag`` folder names work, ``to-csv`` writes what the bag holds."""
from __future__ import annotations

import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from ros_harness import ros_env  # noqa: E402
from xen_core.errors import XenError  # noqa: E402
from xen_ros.tools import bag  # noqa: E402


class Lines:
    """Collect a pipe's lines in a thread so that the test can poll them."""

    def __init__(self, pipe) -> None:
        self.lines: list[str] = []
        self.t = threading.Thread(target=self._read, args=(pipe,), daemon=True)
        self.t.start()

    def _read(self, pipe) -> None:
        for line in iter(pipe.readline, ""):
            self.lines.append(line)

    def wait_for(self, text: str, proc: subprocess.Popen, timeout: float = 120.0) -> None:
        t_end = time.monotonic() + timeout
        while not any(text in ln for ln in self.lines):
            if proc.poll() is not None:
                self.t.join(5)
                if any(text in ln for ln in self.lines):
                    return
                raise AssertionError(f"exited ({proc.returncode}) before {text!r}:\n{''.join(self.lines)}")
            if time.monotonic() > t_end:
                raise AssertionError(f"no {text!r} within {timeout} s:\n{''.join(self.lines)}")
            time.sleep(0.05)

    @property
    def text(self) -> str:
        return "".join(self.lines)


PUBLISHER = """
import sys, rclpy
from rclpy.duration import Duration
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
rclpy.init()
node = rclpy.create_node("xen_test_talker")
pub = node.create_publisher(String, "/chatter", QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
while pub.get_subscription_count() == 0:
    rclpy.spin_once(node, timeout_sec=0.05)
for i in range({n}):
    pub.publish(String(data=f"hello {{i}}"))
pub.wait_for_all_acked(Duration(seconds=30))
print("acked", flush=True)
while True:  # keep the publisher alive until the test stops it
    rclpy.spin_once(node, timeout_sec=0.1)
"""


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_record_stops_cleanly_on_signal(tmp_path, sig):
    env = ros_env(tmp_path)
    out = tmp_path / "rec.bag"  # a .bag folder name, read back below
    rec = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "record", "-o", str(out), "/chatter"],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    talker = None
    try:
        err = Lines(rec.stderr)
        err.wait_for("recording", rec)
        script = tmp_path / "talker.py"
        script.write_text(PUBLISHER.format(n=25))
        talker = subprocess.Popen([sys.executable, str(script)], env=env, stdout=subprocess.PIPE, text=True)
        Lines(talker.stdout).wait_for("acked", talker)
        rec.send_signal(sig)
        rc = rec.wait(120)
        err.t.join(10)
    finally:
        for p in (rec, talker):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()
    assert rc == 0, err.text
    assert "Traceback" not in err.text and "ExternalShutdownException" not in err.text
    assert f"stopped ({signal.Signals(sig).name})" in err.text
    assert "25 messages" in err.text, err.text
    r = bag.open_reader(out)
    try:
        msgs = [r.deserialize(raw, c.msgtype).data for c, _, raw in r.messages()]
    finally:
        r.close()
    assert msgs == [f"hello {i}" for i in range(25)]


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_bag_from_frames_round_trip(tmp_path, rng, storage):
    import cv2

    from xen_ros.messages.boxes import cloud_to_boxes
    from xen_ros.messages.images import image_to_rgb

    frames = tmp_path / "clip"
    frames.mkdir()
    for n in range(1, 5):
        cv2.imwrite(str(frames / f"{n:03d}.png"), rng.integers(0, 256, (18, 32, 3), dtype=np.uint8))
    tracks = tmp_path / "tracks.csv"
    tracks.write_text("frame,track_id,label,x1,y1,x2,y2,score\n1,4,car,2,2,10,8,1\n3,4,car,4,2,12,8,1\n")
    out = tmp_path / "b"
    s = bag.from_video(str(frames), out, str(tracks), fps=10.0, storage=storage, progress=False)
    assert s["frames"] == 4 and s["boxes"] == 2 and s["first_frame"] == 1
    meta = bag.read_custom_data(out)
    assert meta["xen.fps"] == "10.0" and meta["xen.first_frame"] == "1" and meta["xen.clip"] == "clip"
    r = bag.open_reader(out)
    try:
        got = {}
        for c, t, raw in r.messages():
            got.setdefault(c.topic, []).append((t, r.deserialize(raw, c.msgtype)))
    finally:
        r.close()
    assert [t for t, _ in got["/camera/image_raw"]] == [0, 100_000_000, 200_000_000, 300_000_000]
    clouds = [m for _, m in got["/tracks"]]
    assert [c.width for c in clouds] == [1, 0, 1, 0]  # every frame has a cloud, empty without objects
    b = cloud_to_boxes(clouds[2])
    np.testing.assert_allclose(b.xywh[0], [8.0, 5.0, 8.0, 6.0])
    img = image_to_rgb(got["/camera/image_raw"][0][1])
    np.testing.assert_array_equal(img, cv2.cvtColor(cv2.imread(str(frames / "001.png")), cv2.COLOR_BGR2RGB))


def _frames(tmp: Path, n: int = 3) -> Path:
    import cv2

    d = tmp / "clip"
    d.mkdir()
    rng = np.random.default_rng(0)
    for i in range(1, n + 1):
        cv2.imwrite(str(d / f"{i:03d}.png"), rng.integers(0, 256, (12, 16, 3), dtype=np.uint8))
    return d


def test_dot_bag_folder_works_everywhere(tmp_path):
    frames = _frames(tmp_path)
    out = tmp_path / "run.bag"
    s = bag.from_video(str(frames), out, fps=10.0, progress=False)
    assert s["frames"] == 3 and out.is_dir()
    r = bag.open_reader(out)  # rosbags' AnyReader alone takes *.bag for a ROS 1 file
    try:
        assert sorted(c.topic for c in r.connections) == ["/camera/camera_info", "/camera/image_raw"]
        assert sum(1 for _ in r.messages()) == 6
    finally:
        r.close()
    # and through the CLI: play publishes it (no subscriber needed)
    env = ros_env(tmp_path)
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "bag", "play", str(out), "--delay", "0",
                        "--no-progress", "--rate", "10"], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "published 6 messages" in p.stderr


def test_ros1_bag_file_is_refused_clearly(tmp_path):
    f = tmp_path / "old.bag"
    f.write_bytes(b"#ROSBAG V2.0\n")
    with pytest.raises(XenError, match="ROS 1 bag file"):
        bag.open_reader(f)


def _fusion_only_bag(path: Path, n: int = 3) -> None:
    from rclpy.serialization import serialize_message

    from xen_core.fusion.kalman import FusionStep
    from xen_ros.messages.diagnostics import fusion_state_to_msg

    w = bag.open_writer(path)
    try:
        conn = w.add_connection(bag.STATE_TOPIC, "diagnostic_msgs/msg/DiagnosticArray", typestore=bag.typestore())
        for k in range(n):
            stamp = k * 100_000_000  # 10 Hz
            step = FusionStep(0.5 * k, 1.0, 0.5 * k > 1.0, {"ffp": 0.1 * k}, {"ffp": 0.2 * k}, ("ffp",))
            w.write(conn, stamp, serialize_message(fusion_state_to_msg(stamp, "cam", step, step.alarm)))
    finally:
        w.close()


def test_to_csv_writes_the_fused_csv_without_expert_topics(tmp_path):
    from xen_core.scores.io import read_scores_csv

    b = tmp_path / "fused_only"
    _fusion_only_bag(b)
    r = bag.to_csv(b, tmp_path / "scores.csv", tmp_path / "fused.csv", clip="c")
    assert r["score_frames"] == 0 and r["fused_frames"] == 3
    assert len(r["missing"]) == 1 and "no scores CSV" in r["missing"][0] and "/xen/scene/scores" in r["missing"][0]
    assert not (tmp_path / "scores.csv").exists()
    clips = read_scores_csv(tmp_path / "fused.csv", ["score", "alarm"])
    np.testing.assert_array_equal(clips["c"].frames, [1, 2, 3])  # first_frame 1 + round(t * 10 Hz)
    np.testing.assert_allclose(clips["c"].columns["score"], [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(clips["c"].columns["alarm"], [0, 0, 0])
    with pytest.raises(XenError, match="nothing to write.*no scores CSV"):
        bag.to_csv(b, tmp_path / "s2.csv", None)


def test_to_csv_cli_notes_what_was_missing(tmp_path):
    b = tmp_path / "fused_only.bag"
    _fusion_only_bag(b)
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "bag", "to-csv", str(b), "-o", str(tmp_path / "s.csv"),
                        "--fused", str(tmp_path / "f.csv")], env=ros_env(tmp_path), capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    assert "wrote 3 fused rows" in p.stdout
    assert "note: no scores CSV" in p.stderr


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_play_stops_cleanly_on_signal(tmp_path, sig):
    out = tmp_path / "slow.bag"
    bag.from_video(str(_frames(tmp_path)), out, fps=10.0, progress=False)
    p = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "play", str(out), "--delay", "0",
                          "--no-progress", "--rate", "0.001"], env=ros_env(tmp_path), stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)  # 0.2 s of bag = 200 s of replay
    try:
        err = Lines(p.stderr)
        err.wait_for("playing", p)
        p.send_signal(sig)
        rc = p.wait(120)
        err.t.join(10)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert rc == 0, err.text
    assert "Traceback" not in err.text and f"stopped ({signal.Signals(sig).name})" in err.text
