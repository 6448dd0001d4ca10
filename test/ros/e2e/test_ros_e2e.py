"""End-to-end: bag -> `xen run` (four node processes) -> `xen bag play --clock` -> `xen bag record` -> CSV.

* ``test_e2e_real_experts_match_offline``: tiny real checkpoints are trained
  (``xen train <expert> --max-steps``) on a generated clip; the offline scores
  come from ``xen score`` + ``xen fuse``; the graph output must be the same per
  frame (float32) and have the same count.
* ``test_e2e_fake_scorers_match_offline``: the same graph with the fake scorers
  of ``harness`` (``scorer_class`` parameter), compared with XenFusion
  stepped offline over the same fakes: the process/bag machinery without
  the networks.
* ``[single-2]``: the fake-scorer lockstep tests also run the graph as ``xen run --single-process
  --executor-threads 2`` (every node in one process, two callbacks at once, one per node): still equal offline.
* ``test_fault_kill_interaction_expert``: the interaction expert is killed
  during the replay; fusion keeps publishing every frame, /diagnostics names
  the stale expert, the launcher restarts it and ``int`` contributes again
  in a second replay of the bag (a loop).

Every child gets ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, its own
ROS_DOMAIN_ID and a temporary ROS_LOG_DIR.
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

from harness import FakeBehavior, FakeInteraction, FakeScene, offline_fused  # noqa: E402
from ros_harness import (offline_contributed, offline_reference, read_fused_csv, ros_env,  # noqa: E402
                         write_params as harness_params, xen_cli as _xen)

pytestmark = [pytest.mark.slow, pytest.mark.ros]

W, H, FPS = 320, 180, 10.0


def _env(tmp: Path, domain: int) -> dict:
    """:func:`ros_harness.ros_env` on ``domain`` (``XEN_TEST_DOMAIN_ID`` pins it: a shared machine hands each
    engineer one)."""
    return ros_env(tmp, domain)


def make_clip(tmp: Path, n: int, seed: int = 0) -> tuple[Path, Path]:
    """A frame folder 001.png.. of a moving pattern and a MOT-style tracks.csv of three moving boxes."""
    import cv2

    rng = np.random.default_rng(seed)
    frames = tmp / "clip"
    frames.mkdir()
    base = rng.integers(0, 256, (H, W * 2, 3), dtype=np.uint8)
    base = cv2.GaussianBlur(base, (9, 9), 3)
    rows = ["frame,track_id,label,x1,y1,x2,y2,score"]
    for k in range(n):
        img = np.ascontiguousarray(base[:, 2 * k: 2 * k + W])
        boxes = {1: (20 + 3 * k, 60, 40, 30), 2: (200 - 2 * k, 90, 50, 40), 3: (150, 40 + k, 30, 30)}
        for tid, (x, y, bw, bh) in boxes.items():
            if tid == 3 and k % 10 >= 7:
                continue  # a track that comes and goes
            cv2.rectangle(img, (x, y), (x + bw, y + bh), (255, 255 * (tid % 2), 0), -1)
            rows.append(f"{k + 1},{tid},car,{x},{y},{x + bw},{y + bh},0.9")
        cv2.imwrite(str(frames / f"{k + 1:03d}.png"), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    tracks = tmp / "tracks.csv"
    tracks.write_text("\n".join(rows) + "\n")
    return frames, tracks


def write_params(path: Path, node_params: dict) -> Path:
    """:func:`ros_harness.write_params` with a deep queue (a whole clip may wait for a slow expert)."""
    return harness_params(path, node_params, qos_depth=200)


def fake_graph_on_clip(tmp: Path, n: int, domain: int, max_wait: float, stale_after: float,
                       periods: dict[str, int] | None = None):
    """A generated clip of ``n`` frames, its bag, and params running the test fakes with their calibration file
    (``periods``: ``{expert: period}``, the expert nodes' ``period`` parameter).

    Returns ``(env, frames, tracks, bag, params)``.
    """
    env = _env(tmp, domain)
    frames, tracks = make_clip(tmp, n)
    bag = tmp / "bag"
    _xen("bag", "from-video", frames, "--fps", FPS, "--tracks", tracks, "-o", bag, env=env)
    cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
    cal.save(tmp / "cal.json")
    box = {"image_width": W, "image_height": H}
    params = write_params(tmp / "params.yaml", {
        "scene_expert": {"scorer_class": "harness:FakeScene", "period": (periods or {}).get("scene", 0)},
        "interaction_expert": {"scorer_class": "harness:FakeInteraction", **box,
                               "period": (periods or {}).get("interaction", 0)},
        "behavior_expert": {"scorer_class": "harness:FakeBehavior", **box,
                            "period": (periods or {}).get("behavior", 0)},
        "fusion": {"calibration_file": str(tmp / "cal.json"), "max_wait": max_wait, "stale_after": stale_after}})
    return env, frames, tracks, bag, params


class Graph:
    """`xen run` + `xen bag record` as subprocesses; stops them with SIGINT like a user."""

    TOPICS = ["/anomaly_score", "/anomaly_alarm", "/xen/fusion/state", "/xen/scene/scores",
              "/xen/interaction/scores", "/xen/behavior/scores", "/diagnostics"]

    def __init__(self, tmp: Path, env: dict, params: Path, executor_threads: int | None = None) -> None:
        """``executor_threads``: run ``xen run --single-process --executor-threads N`` instead of one process
        per node."""
        self.tmp, self.env = tmp, env
        self.log = open(tmp / "run.log", "w+")
        mode = (["--single-process", "--executor-threads", str(executor_threads)] if executor_threads else
                # a node takes ~5.5 s to stop on SIGINT at load 20 (2 cores, 8 users)
                ["--restart-delay", "0.5", "--shutdown-timeout", "30"])
        self.run = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params),
                                     "--use-sim-time", "--fusion-columns", "ffp,str,int,beh",  # every expert fused
                                     *mode], env=env, stdout=self.log,
                                    stderr=subprocess.STDOUT, text=True)
        self.out = tmp / "out_bag"
        self.rec_log = open(tmp / "record.log", "w+")
        self.rec = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "record", "-o", str(self.out),
                                     *self.TOPICS], env=env, stdout=self.rec_log, stderr=subprocess.STDOUT)

    def wait_ready(self, timeout: float = 120.0) -> None:
        """Until every node has made its subscriptions (i.e. loaded its model) and the recorder subscribed."""
        import rclpy

        ctx = rclpy.Context()
        os.environ["ROS_DOMAIN_ID"] = self.env["ROS_DOMAIN_ID"]
        rclpy.init(context=ctx)
        node = rclpy.create_node("xen_e2e_probe", context=ctx)
        try:
            t_end = time.monotonic() + timeout
            while time.monotonic() < t_end:
                ok = (node.count_subscribers("/camera/image_raw") >= 1 and node.count_subscribers("/tracks") >= 2
                      and all(node.count_subscribers(t) >= 2 for t in self.TOPICS[3:6])  # fusion + recorder
                      and node.count_subscribers("/anomaly_score") >= 1)
                if ok:
                    return
                if self.run.poll() is not None:
                    break
                time.sleep(0.2)
            raise AssertionError(f"graph not ready:\n{self.text()}")
        finally:
            node.destroy_node()
            rclpy.shutdown(context=ctx)

    def text(self) -> str:
        if not self.log.closed:
            self.log.flush()
        return (self.tmp / "run.log").read_text() + "\n--- record ---\n" + (self.tmp / "record.log").read_text()

    def pid_of(self, name: str) -> int:
        pids = re.findall(rf"started {name} \(pid (\d+)\)", (self.tmp / "run.log").read_text())
        return int(pids[-1])

    def stop(self) -> None:
        for p in (self.rec, self.run):
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in (self.rec, self.run):
            try:
                p.wait(timeout=60)  # > xen run's --shutdown-timeout
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.log.close()
        self.rec_log.close()


def _spin(node, ctx) -> None:
    from rclpy.executors import SingleThreadedExecutor

    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    ex.spin_once(timeout_sec=0.05)
    ex.remove_node(node)


def play(bag: Path, env: dict, speed: float = 1.0) -> None:
    _xen("bag", "play", bag, "--clock", "--rate", speed, "--wait-for-subscribers", 10, "--delay", 1.0,
         "--no-progress", env=env, timeout=600)


def _wait_fused(env: dict, n: int, start, timeout: float) -> int:
    """Run ``start()`` then count /xen/fusion/state messages until ``n`` arrived (or ``timeout``)."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node("xen_e2e_counter", context=ctx)
    seen = []
    node.create_subscription(DiagnosticArray, "/xen/fusion/state", seen.append,
                             QoSProfile(depth=500, reliability=ReliabilityPolicy.RELIABLE))
    try:
        proc = start()
        t_end = time.monotonic() + timeout
        while len(seen) < n and time.monotonic() < t_end:
            _spin(node, ctx)
        if proc is not None:
            assert proc.wait(timeout=120) == 0
        return len(seen)
    finally:
        node.destroy_node()
        rclpy.shutdown(context=ctx)


def run_graph_on_bag(tmp: Path, env: dict, params: Path, bag: Path, settle: float = 3.0, during=None,
                     speed: float = 1.0, n: int | None = None, lockstep: bool = False,
                     executor_threads: int | None = None):
    g = Graph(tmp, env, params, executor_threads)
    try:
        g.wait_ready()
        if lockstep:  # full speed: each frame once the previous one is fused (xen bag play --lockstep)
            _xen("bag", "play", bag, "--clock", "--lockstep", "--wait-for-subscribers", 10, "--delay", 0.5,
                 "--no-progress", env=env, timeout=900)
        elif during is None and n is not None:  # slow experts: wait for every fused frame, then settle
            _wait_fused(env, n, lambda: subprocess.Popen(
                [sys.executable, "-m", "xen_ros.cli", "bag", "play", str(bag), "--clock", "--rate", str(speed),
                 "--wait-for-subscribers", "10", "--delay", "1", "--no-progress"], env=env,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL), timeout=300)
        elif during is None:
            play(bag, env, speed)
        else:
            during(g)
        time.sleep(settle)  # the last frames (bounded wait) and the recorder's queue
    finally:
        g.stop()
    assert g.run.returncode == 0, g.text()
    return g


def compare(tmp: Path, env: dict, bag: Path, offline_frames, offline_score, n: int) -> None:
    from xen_ros.tools.bag import read_outputs

    _xen("bag", "to-csv", tmp / "out_bag", "--like", bag, "-o", tmp / "online_scores.csv",
         "--fused", tmp / "online_fused.csv", env=env)
    on = read_fused_csv(tmp / "online_fused.csv")
    _, states, anomaly = read_outputs(tmp / "out_bag")
    assert len(on) == n and len(anomaly) == n, f"online {len(on)} fused rows, {len(anomaly)} /anomaly_score, want {n}"
    np.testing.assert_array_equal(on.frames, offline_frames)
    # /anomaly_score is Float32: the same value as the stamped state, frame by frame, and as offline
    np.testing.assert_array_equal(np.float32(anomaly), np.float32([s["score"] for _, s in states]))
    # float32 rounding of the networks' raw scores in another process (~1e-6), times 1/σ of the normalisation
    np.testing.assert_allclose(np.float32(anomaly), np.float32(offline_score), rtol=1e-5, atol=1e-5)


# ----------------------------------------------------------------------------------------------- fakes
#: How the graph runs: one process per node (``xen run``), or one process on two executor threads.
GRAPH_MODES = pytest.mark.parametrize("executor_threads", [None, 2], ids=["processes", "single-2"])


@GRAPH_MODES
def test_e2e_fake_scorers_match_offline(tmp_path, executor_threads):
    from xen_core.inputs.video import read_clip

    n = 30
    env, frames, tracks, bag, params = fake_graph_on_clip(tmp_path, n, 60 + os.getpid() % 30, max_wait=3.0,
                                                          stale_after=5.0)
    # deterministic on a loaded machine
    run_graph_on_bag(tmp_path, env, params, bag, lockstep=True, executor_threads=executor_threads)
    # offline: the same fakes over the same frames and tracks
    from xen_core.inputs.tracks import read_tracks

    clip = read_clip(frames, FPS, None)
    tb = next(iter(read_tracks(tracks, "csv", (W, H), FPS).values())).boxes
    px = [{t: [b[0] * W, b[1] * H, b[2] * W, b[3] * H] for t, b in tb.get(f.index, {}).items()} for f in clip]
    expect, _ = offline_fused([f.image for f in clip], px, W, H)
    compare(tmp_path, env, bag, np.arange(1, n + 1), [e.score for e in expect], n)


@GRAPH_MODES
def test_e2e_multi_rate_fake_scorers_match_offline(tmp_path, executor_threads):
    """Slow experts (scene every 2nd frame, behavior every 3rd; the scene fake advances its state on
    the others through the ``score=False`` hook, the behavior fake has none) replayed in lockstep: every fused
    frame equals ``score_frames`` with the same periods + ``fuse_clip``, frame by frame; the slow experts
    contribute on their frames only, and the fusion state says they stay fresh in between."""
    from xen_core.experts import FUSED_COLUMNS as EXPERTS
    from xen_core.experts.offline import score_frames
    from xen_core.fusion.kalman import XenFusion, fuse_clip
    from xen_core.inputs.frame import Frame
    from xen_core.inputs.tracks import read_tracks
    from xen_core.inputs.video import read_clip
    from xen_ros.tools.bag import read_outputs

    n, periods = 30, {"scene": 2, "behavior": 3}
    env, frames, tracks, bag, params = fake_graph_on_clip(tmp_path, n, 60 + (os.getpid() + 7) % 30, max_wait=3.0,
                                                          stale_after=5.0, periods=periods)
    run_graph_on_bag(tmp_path, env, params, bag, lockstep=True, executor_threads=executor_threads)
    clip = read_clip(frames, FPS, None)
    tb = next(iter(read_tracks(tracks, "csv", (W, H), FPS).values())).boxes
    # the boxes as the nodes get them: pixels (the bag), normalised again (as offline_fused does)
    px = [{t: [b[0] * W, b[1] * H, b[2] * W, b[3] * H] for t, b in tb.get(f.index, {}).items()} for f in clip]
    nb = [{t: [b[0] / W, b[1] / H, b[2] / W, b[3] / H] for t, b in p.items()} for p in px]
    raw = score_frames({"scene": FakeScene(), "interaction": FakeInteraction(), "behavior": FakeBehavior()},
                       [Frame(k / FPS, f.image, nb[k], f.index) for k, f in enumerate(clip)], periods=periods)
    assert np.isnan(raw.columns["beh"][4]) and np.isfinite(raw.columns["beh"][3])  # the schedule ran offline
    cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
    off = fuse_clip(XenFusion(cal, EXPERTS), raw)
    compare(tmp_path, env, bag, np.arange(1, n + 1), off.columns["score"], n)
    _, states, _ = read_outputs(tmp_path / "out_bag")
    for k, (_, st) in enumerate(states):
        have = {c for c in EXPERTS if np.isfinite(raw.columns[c][k])}
        assert set(st["contributed"]) == have, f"frame {k + 1}: online {st['contributed']} offline {have}"
    assert all(set(st["fresh"]) == set(EXPERTS) for _, st in states[6:]), [st["fresh"] for _, st in states]
    assert states[-1][1]["fresh_for_beh"] == pytest.approx(0.3) and states[-1][1]["fresh_for_int"] == pytest.approx(0.1)
    assert all(st["health"] == "ok" for _, st in states[6:])


# ----------------------------------------------------------------------------------------------- real experts
def _train_real(tmp: Path, env: dict, frames: Path, tracks: Path) -> dict[str, Path]:
    """Tiny checkpoints for the real graph: a scene checkpoint trained here (a failed training fails the test with
    its output), the shipped box checkpoints."""
    ck = {"scene": tmp / "scene.pt", "interaction": tmp / "interaction.pt", "behavior": tmp / "behavior.pt"}
    runs = {
        "scene": ["train", "scene", "--frames", f"{frames}@{FPS:g}", "--profile", "edge", "--size", 64, 64,
                  "--max-steps", 2, "--quiet", "-o", ck["scene"]],
    }
    # The box trainers refuse a checkpoint that does not beat its trivial reference on held-out boxes (the
    # standard; constant velocity for the behavior expert), which 3 steps on 30 synthetic frames never do, and
    # their calibrations must share the shipped low-pass settings to merge: the shipped box checkpoints stand in.
    from xen_core.checkpoint import default_checkpoint_path

    for name in ("interaction", "behavior"):
        ck[name] = default_checkpoint_path(name)
    for args in runs.values():
        _xen(*args, env=env, timeout=600)
    return ck


def test_e2e_real_experts_match_offline(tmp_path):
    from xen_core.scores.io import ClipScores, read_scores_csv, write_scores_csv

    n = 30
    env = _env(tmp_path, 30 + os.getpid() % 30)
    frames, tracks = make_clip(tmp_path, n)
    ck = _train_real(tmp_path, env, frames, tracks)
    # offline: xen score x3 -> one scores CSV -> xen fuse
    _xen("score", "scene", "--frames", f"{frames}@{FPS:g}", "--checkpoint", ck["scene"], "--quiet",
         "-o", tmp_path / "s_scene.csv", env=env, timeout=600)
    for e in ("interaction", "behavior"):
        _xen("score", e, "--tracks", tracks, "--format", "csv", "--image-size", f"{W}x{H}", "--fps", FPS,
             "--checkpoint", ck[e], "--no-progress", "-o", tmp_path / f"s_{e}.csv", env=env, timeout=600)
    parts = [next(iter(read_scores_csv(tmp_path / f"s_{e}.csv").values()))
             for e in ("scene", "interaction", "behavior")]
    frames_idx = parts[0].frames
    cols = {}
    for p in parts:
        idx = {int(f): i for i, f in enumerate(p.frames)}
        for c, v in p.columns.items():
            cols[c] = np.array([v[idx[int(f)]] if int(f) in idx else np.nan for f in frames_idx])
    write_scores_csv(tmp_path / "offline_scores.csv", {"clip": ClipScores(frames_idx, cols)})
    _xen("calibration", "show", ck["scene"], ck["interaction"], ck["behavior"], "-o", tmp_path / "cal.json",
         env=env)
    _xen("fuse", tmp_path / "offline_scores.csv", "--calibration", tmp_path / "cal.json", "--columns", "SIB",
         "-o", tmp_path / "offline_fused.csv", env=env)
    off = read_fused_csv(tmp_path / "offline_fused.csv")
    # online
    bag = tmp_path / "bag"
    _xen("bag", "from-video", frames, "--fps", FPS, "--tracks", tracks, "-o", bag, env=env)
    box = {"image_width": W, "image_height": H}
    params = write_params(tmp_path / "params.yaml", {
        "scene_expert": {"checkpoint": str(ck["scene"])},
        "interaction_expert": {"checkpoint": str(ck["interaction"]), **box},
        "behavior_expert": {"checkpoint": str(ck["behavior"]), **box},
        "fusion": {"calibration_file": str(tmp_path / "cal.json"), "max_wait": 120.0, "stale_after": 120.0}})
    # Lockstep replay at full speed: every expert scores every frame before the next is published.
    run_graph_on_bag(tmp_path, env, params, bag, settle=3.0, lockstep=True)
    compare(tmp_path, env, bag, off.frames, off.columns["score"], len(off))
    # the per-expert raw scores are the offline ones too
    on_s = next(iter(read_scores_csv(tmp_path / "online_scores.csv").values()))
    for c in ("ffp", "str", "int", "beh"):
        np.testing.assert_allclose(on_s.columns[c], cols[c], rtol=1e-6, atol=1e-7, equal_nan=True)


def test_e2e_lockstep_real_dad_clip_equals_offline(tmp_path, shared_data):
    """A real crash clip with its tracker boxes, through the four real nodes (shipped checkpoints, default
    runtime), replayed in lockstep at full speed: every fused frame equals the offline scoring of the clip
    (``xen evaluate``'s, :func:`score_clip`) + ``xen fuse``, and
    every expert contributes to every frame on which it has a score offline (all four once warmed up)."""
    from xen_core.scores.io import read_scores_csv

    clip = shared_data / "dad" / "000493"
    env = _env(tmp_path, 10 + os.getpid() % 20)
    raw, off, bag = offline_reference(tmp_path, clip, clip / "tracks.csv", ("scene", "interaction", "behavior"),
                                      "SIB", env)
    frames_idx, cols = raw.frames, dict(raw.columns)
    box = {"image_width": 640, "image_height": 360}
    # The fusion takes the calibrations the experts publish (no calibration_file); max_wait is the default:
    # in lockstep no frame waits for it.
    params = write_params(tmp_path / "params.yaml", {"interaction_expert": box, "behavior_expert": box})
    run_graph_on_bag(tmp_path, env, params, bag, settle=3.0, lockstep=True)
    compare(tmp_path, env, bag, off.frames, off.columns["score"], len(off))
    from xen_ros.tools.bag import read_outputs

    _, states, _ = read_outputs(tmp_path / "out_bag")
    expected = offline_contributed(raw, tmp_path / "cal.json", ("ffp", "str", "int", "beh"))
    for k, (_, st) in enumerate(states):
        have = expected[k]
        assert set(st["contributed"]) == have, f"frame {frames_idx[k]}: online {st['contributed']} offline {have}"
    # every expert contributes on many frames (the sets equal the offline ones frame by frame, checked above;
    # int and beh count once their temporal novelty has 1 s of history, and near the crash the behavior expert
    # loses its objects: 19 of 50 frames)
    assert sum(len(st["contributed"]) == 4 for _, st in states) >= len(states) // 3
    # once every expert has scored (their warm-up over), a missing score is an expert that found nothing to
    # score (no pair, no track long enough): named, and health ok; on this clip it happens to int and beh. A
    # score whose temporal novelty has less than 1 s of history yet is not ready: degraded, as offline says
    warm = next(k for k in range(len(states)) if all(np.isfinite(cols[c][k]) for c in ("ffp", "str", "int", "beh")))
    nothing = []
    for k, (_, st) in enumerate(states[warm:], start=warm):
        gone = {c for c in ("ffp", "str", "int", "beh") if not np.isfinite(cols[c][k])}
        ready = all(c in expected[k] or c in gone for c in ("ffp", "str", "int", "beh"))
        assert st["health"] == ("ok" if ready else "degraded"), (frames_idx[k], st)
        assert set(st["nothing_to_score"]) == gone, (frames_idx[k], st)
        nothing += sorted(gone)
    assert sum(st["health"] == "ok" for _, st in states[warm:]) >= (len(states) - warm) // 2
    assert {"int", "beh"} <= set(nothing), nothing
    assert all(st["health"] == "degraded" for _, st in states[:warm])  # not ready: the experts' warm-up
    on_s = next(iter(read_scores_csv(tmp_path / "online_scores.csv").values()))
    for c in ("ffp", "str", "int", "beh"):
        # float32 rounding of the networks in another process, other thread counts (the fused score is checked above)
        np.testing.assert_allclose(on_s.columns[c], cols[c], rtol=5e-5, atol=1e-5, equal_nan=True)


# ----------------------------------------------------------------------------------------------- fault
def test_fault_kill_interaction_expert(tmp_path):
    """Kill the interaction expert mid-replay; the launcher restarts it; the bag is replayed again (a loop).

    The first replay is fused completely without ``int`` after the kill; the second one, after the restarted
    expert is up (its /diagnostics is the signal: the restart takes 10-30 s on a loaded machine, longer than
    the rest of a replay), has ``int`` again: the fusion takes the restarted expert's scores.
    """
    from xen_ros.tools.bag import open_reader, read_outputs

    n = 100
    env, frames, tracks, bag, params = fake_graph_on_clip(tmp_path, n, 90 + os.getpid() % 9, max_wait=0.3,
                                                          stale_after=0.6)

    def player():  # each replay is a new player: it waits for both box experts' /tracks readers (interaction and
        # behavior), since the graph it has discovered may still show only the first one matched, and a reliable
        # message published before the second match is lost to it (beh missing on a run of frames)
        return subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "play", str(bag), "--clock",
                                 "--wait-for-subscribers", "10", "--subscribers", "tracks=2", "--delay", "1",
                                 "--no-progress"], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def during(g: Graph) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        ctx = rclpy.Context()
        rclpy.init(context=ctx)
        node = rclpy.create_node("xen_fault_probe", context=ctx)
        seen, alive = [], []
        node.create_subscription(DiagnosticArray, "/xen/fusion/state", seen.append,
                                 QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE))
        node.create_subscription(DiagnosticArray, "/diagnostics", lambda m: alive.extend(
            time.monotonic() for s in m.status if s.name == "xen: interaction_expert"), 50)
        try:
            first = player()
            t_end = time.monotonic() + 120
            while len(seen) < 30 and time.monotonic() < t_end:  # about a third of the replay
                _spin(node, ctx)
            assert len(seen) >= 30, "replay did not start"
            os.kill(g.pid_of("interaction_expert"), signal.SIGKILL)
            t_kill = time.monotonic()
            assert first.wait(timeout=120) == 0
            t_end = time.monotonic() + 240
            while not (len(re.findall(r"started interaction_expert", g.text())) >= 2
                       and any(t > t_kill + 2.0 for t in alive)):
                assert time.monotonic() < t_end, f"interaction expert not back:\n{g.text()}"
                _spin(node, ctx)
            assert player().wait(timeout=120) == 0
        finally:
            node.destroy_node()
            rclpy.shutdown(context=ctx)

    g = run_graph_on_bag(tmp_path, env, params, bag, settle=3.0, during=during)
    log = g.text()
    assert "interaction_expert" in log and "exited with status -9; restarting" in log, log
    assert len(re.findall(r"started interaction_expert", log)) >= 2
    _, states, anomaly = read_outputs(tmp_path / "out_bag")
    stamps = [s for s, _ in states]
    assert stamps == [round(k * 1e8) for k in range(n)] * 2, "fusion must publish every frame of both replays"
    assert len(anomaly) == 2 * n
    assert states[n][1]["reset"] and not any(st["reset"] for _, st in states[1:n] + states[n + 1:])
    contrib = ["int" in st["contributed"] for _, st in states]
    # the kill opens a gap in the first replay (how long depends on how fast the machine restarts the node)
    first_gap = contrib.index(False, 5)
    assert first_gap < n, "int missing after the kill"
    assert all(contrib[n + 5:]), f"int contributes again after the restart: {contrib[n:]}"
    # (the fakes are not ready on the first frames after a reset.) The other experts are never dropped for the
    # kill; a frame whose score came later than max_wait (0.3 s) is published without it, which a loaded
    # 2-core machine can cause while the restarted node imports torch: at most a few such frames.
    short = [i for i, (_, st) in enumerate(states)
             if (5 <= i < n or i >= n + 5) and not set(st["contributed"]) >= {"ffp", "str", "beh"}]
    assert len(short) <= 3, f"other experts lost on frames {short}: {[states[i][1]['contributed'] for i in short]}"
    # /diagnostics names the stale expert, then clears it
    r = open_reader(tmp_path / "out_bag")
    msgs = []
    try:
        for c, _, raw in r.messages():
            if c.topic == "/diagnostics":
                for s in r.deserialize(raw, c.msgtype).status:
                    if s.name == "xen: fusion":
                        msgs.append(s.message)
    finally:
        r.close()
    stale = [i for i, m in enumerate(msgs) if "stale: interaction" in m]
    assert stale, msgs
    assert any("stale" not in m for m in msgs[stale[-1] + 1:]), "the stale flag clears after the restart"
