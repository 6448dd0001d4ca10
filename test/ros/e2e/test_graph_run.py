"""Real processes: ``xen run`` as an integrator runs it, with the shipped ``config/xen.yaml``.

* ``test_box_experts_only_lockstep_dad_no_image_size_equals_offline``: ``xen run --experts
  interaction,behavior`` (shipped parameters: no ``image_width``/``image_height``) on a DAD-layout clip's bag,
  replayed in lockstep, fuses int,beh on every frame and equals ``score_clip`` + ``xen fuse --experts int,beh``
  frame by frame; then ``kill -HUP`` of ``xen run`` leaves no node after 5 s.
* ``test_sigkill_of_xen_run_leaves_no_node``: the same for SIGKILL (the parent-death signal), and a second
  ``xen run`` on the same domain warns that a graph is already running.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from ros_harness import (gone_within as _gone_within, offline_contributed, offline_reference, ros_env,  # noqa: E402
                         xen_cli as _xen)

pytestmark = [pytest.mark.slow, pytest.mark.ros]


def _wait_text(path: Path, pattern: str, n: int, proc: subprocess.Popen, timeout: float = 240.0) -> str:
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        text = path.read_text()
        if len(re.findall(pattern, text)) >= n:
            return text
        if proc.poll() is not None:
            break
        time.sleep(0.2)
    raise AssertionError(f"{pattern!r} x{n} not seen:\n{path.read_text()}")


def _pids(text: str) -> list[int]:
    return [int(p) for p in re.findall(r"started \w+ \(pid (\d+)\)", text)]


def test_box_experts_only_lockstep_dad_no_image_size_equals_offline(tmp_path, shared_data):
    from xen_ros.tools.bag import read_outputs

    clip = shared_data / "dad" / "000493"
    env = ros_env(tmp_path, 61)
    raw, off, bag = offline_reference(tmp_path, clip, clip / "tracks.csv", ("interaction", "behavior"), "int,beh",
                                      env)
    cols = dict(raw.columns)

    log = tmp_path / "run.log"
    with open(log, "w") as lf:
        run = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--experts", "interaction,behavior",
                                "--use-sim-time", "--shutdown-timeout", "30"], env=env, stdout=lf,
                               stderr=subprocess.STDOUT)
    rec_log = tmp_path / "record.log"
    with open(rec_log, "w") as rf:
        rec = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "record", "-o", str(tmp_path / "out"),
                                "/xen/fusion/state", "/anomaly_score"], env=env, stdout=rf, stderr=subprocess.STDOUT)
    pids: list[int] = []
    try:
        _wait_text(rec_log, r"recording", 1, rec)
        text = _wait_text(log, r"\]: active", 3, run)
        assert "fusing int,beh" in text, text
        pids = _pids(text)
        assert len(pids) == 3
        _xen("bag", "play", bag, "--clock", "--lockstep", "--lockstep-experts", "interaction,behavior",
             "--wait-for-subscribers", 10, "--delay", 0.5, "--no-progress", env=env, timeout=900)
        time.sleep(2.0)  # the recorder's queue
    finally:
        rec.send_signal(signal.SIGINT)
        rec.wait(60)
        if run.poll() is None:
            run.send_signal(signal.SIGHUP)  # a closed terminal: the whole graph goes
            run.wait(90)
    text = log.read_text()
    assert run.returncode == 0, text
    assert not _gone_within(pids), f"nodes left after SIGHUP of xen run:\n{text}"
    _, states, anomaly = read_outputs(tmp_path / "out")
    assert len(states) == len(off), (len(states), len(off))
    # float32 rounding of the networks' raw scores in another process (~1e-6), times 1/σ of the normalisation
    # (σ_int ≈ 0.23): a few 1e-6 on the fused score
    np.testing.assert_allclose(np.float32(anomaly), np.float32(off.columns["score"]), rtol=1e-5, atol=1e-5)
    expected = offline_contributed(raw, tmp_path / "cal.json", ("int", "beh"))
    for k, (_, st) in enumerate(states):
        have = expected[k]
        assert set(st["contributed"]) == have, f"frame {raw.frames[k]}: online {st['contributed']} offline {have}"
    both = [set(st["contributed"]) == {"int", "beh"} for _, st in states]
    # int,beh fused together on many frames (the behavior expert counts an object after its 1 s horizon and
    # loses its objects near the crash; the per-frame sets equal the offline ones, checked above)
    assert sum(both) >= len(both) // 4, both


def test_sigkill_of_xen_run_leaves_no_node_and_a_second_run_warns(tmp_path):
    env = ros_env(tmp_path, 61)
    log = tmp_path / "run.log"
    with open(log, "w") as lf:
        run = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--experts", "interaction"], env=env,
                               stdout=lf, stderr=subprocess.STDOUT)
    pids: list[int] = []
    try:
        text = _wait_text(log, r"\]: active", 2, run)
        pids = _pids(text)
        second = _xen("run", "--experts", "interaction", "--ros-args", "-p", "no_such_parameter:=1", env=env,
                      check=False)  # refused before it starts anything: no second graph
        assert second.returncode != 0 and "no xen node has a parameter" in second.stderr
        with open(tmp_path / "run2.log", "w") as lf2:
            run2 = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--experts", "interaction",
                                     "--ros-args", "-p", "checkpoint:=/no/such.pt",
                                     "-p", "fusion:calibration_file:=/no/such.json"], env=env, stdout=lf2,
                                    stderr=subprocess.STDOUT)
        run2.wait(240)  # every node of it has a configuration error: it exits 2 by itself
        text2 = (tmp_path / "run2.log").read_text()
        assert "a xen graph is already running on ROS_DOMAIN_ID" in text2, text2
        assert run2.returncode == 2, text2
        os.kill(run.pid, signal.SIGKILL)
        run.wait(30)
    finally:
        if run.poll() is None:
            run.kill()
    left = _gone_within(pids)
    assert not left, f"nodes left after SIGKILL of xen run: {left}\n{log.read_text()}"
