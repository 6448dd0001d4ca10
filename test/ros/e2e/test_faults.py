"""The fault suite: for every fault, what a *planner* sees.

Each case asserts the planner-facing outputs: ``/anomaly_score``, ``/anomaly_alarm``, the ``health`` of
``xen/fusion/state`` and the ``/diagnostics`` level of the node concerned. ``docs/reliability.md`` has the
table of cases and how to run them.

* In-process graphs (the four nodes with the fake scorers of ``harness`` in one executor, a test publisher:
  ``ros_harness.Graph``) for every case that a message can cause: fast and deterministic, no sleeps.
* The fusion node alone on a simulated ``/clock`` (``ros_harness.FusionHarness``) for "all inputs stop", so
  that "within ``stale_after`` + 1 frame" is counted in clock steps, not measured.
* Subprocesses (``xen run``, the expert-node module) only for kill / SIGSTOP / restart / exit status. They
  follow ``ROS_DOMAIN_ID`` of the environment (``XEN_TEST_DOMAIN_ID`` pins it, as in ``test_ros_e2e``) and
  poll for conditions with generous timeouts (a loaded 2-core machine).
"""
from __future__ import annotations

import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import (fake_calibration as harness_cal, FakeBehavior, FakeInteraction, FakeScene, make_clip,  # noqa: E402
                     offline_fused)
from ros_harness import (closing, FRAME, FusionHarness, Graph, LEVEL, level_name as _level, ros_context,  # noqa: E402
                         ros_env, write_params)

from xen_core.errors import XenError  # noqa: E402

pytestmark = pytest.mark.ros

W, H = 32, 18
COLUMNS = ("ffp", "str", "int", "beh")


# ----------------------------------------------------------------------------------------------- helpers
class PlannerGraph(Graph):
    """:class:`ros_harness.Graph` plus the alarm topic, and the planner's view of every fused frame."""

    def __init__(self, overrides=None, cal=None, interaction=None):
        super().__init__(overrides, cal, interaction)
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import Bool

        self.alarms: list[bool] = []
        self.io.create_subscription(Bool, "anomaly_alarm", lambda m: self.alarms.append(m.data), QoSProfile(
            depth=50, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))

    def run(self, frames, boxes, first: int = 0, stamp=None, image=None, cloud=None, extra=None) -> None:
        """Publish frames ``first..`` and wait until each one is fused (one fused state per frame)."""
        for k, (rgb, fb) in enumerate(zip(frames, boxes), start=first):
            n0 = len(self.fused())
            if extra is not None:
                extra(self, k)
            s = k * FRAME if stamp is None else stamp(k)
            self.publish(k, rgb, fb, stamp_ns=s, image=None if image is None else image(k, rgb, s),
                         cloud=None if cloud is None else cloud(k, fb, s))
            assert self.spin_until(lambda: len(self.fused()) > n0, 20.0), f"frame {k} not fused"

    def fused(self) -> list[tuple[int, dict]]:
        from xen_ros.messages.diagnostics import msg_to_fusion_state

        return [s for s in map(msg_to_fusion_state, self.states) if s[1]["fused"]]

    def diag(self, node: str) -> tuple[int, str, dict]:
        """The latest ``/diagnostics`` status of ``node`` (published now)."""
        n0 = len(self.diags)
        getattr(self, {"fusion": "fusion", "scene": "scene", "interaction": "inter", "behavior": "beh"}[node]
                )._publish_diagnostics()
        name = "xen: fusion" if node == "fusion" else f"xen: {node}_expert"
        assert self.spin_until(lambda: any(s.name == name for m in self.diags[n0:] for s in m.status), 10.0)
        s = [s for m in self.diags[n0:] for s in m.status if s.name == name][-1]
        return int.from_bytes(s.level, "little") if isinstance(s.level, bytes) else int(s.level), s.message, \
            {kv.key: kv.value for kv in s.values}


def _health(fused: list[dict]) -> str:
    return str([(st["health"], st["stale"], st["contributed"]) for st in fused])


def planner_ok(g: PlannerGraph, n: int, warm: int = 3) -> list[dict]:
    """The planner's view is sound: ``n`` fused frames, one score and one alarm each, finite scores, health
    ok after the fakes' warm-up (``warm`` frames), every expert in the fused frames after it."""
    fused = [st for _, st in g.fused()]
    assert len(fused) == n and len(g.scores) == n
    assert len(g.alarms) >= 1 and all(isinstance(a, bool) for a in g.alarms)
    assert all(math.isfinite(s) for s in g.scores), g.scores
    assert all(st["health"] == "ok" for st in fused[warm:]), _health(fused)
    assert all(set(st["contributed"]) == set(COLUMNS) for st in fused[warm:]), [st["contributed"] for st in fused]
    return fused


@pytest.fixture()
def pgraph():
    g = PlannerGraph()
    yield g
    g.close()


# ----------------------------------------------------------------------------------------------- stamps
def test_stray_old_stamp_on_one_expert(pgraph):
    """One image stamped 5 s in the past reaches the scene expert only: nothing lost for the other experts, and
    the scene expert itself drops it as stray (counted, WARN) without resetting its stream."""
    from xen_ros.messages.images import rgb_to_image

    n = 12
    frames, boxes = make_clip(n)
    expect, _ = offline_fused(frames, boxes, W, H)

    def stray(g, k):
        if k == 6:
            g.img_pub.publish(rgb_to_image(frames[0], k * FRAME))  # 5 s before frame k

    pgraph.run(frames, boxes, stamp=lambda k: 5_000_000_000 + k * FRAME, extra=stray)
    fused = [st for _, st in pgraph.fused()]
    assert len(fused) == n and not any(st["reset"] for st in fused[1:])
    assert all({"int", "beh"} <= set(st["contributed"]) for st in fused[3:])
    # every expert exactly as without the stray stamp: the scene expert held it and dropped it as stray
    for st, e in zip(fused, expect):
        for c in COLUMNS:
            assert st[f"x_{c}"] == pytest.approx(e.states[c], rel=1e-12, abs=1e-12), c
    assert pgraph.fusion.resets == 0 and pgraph.inter.resets == 0 and pgraph.beh.resets == 0
    assert pgraph.scene.resets == 0 and pgraph.scene.stray == 1
    assert fused[-1]["health"] == "ok"
    level, msg, values = pgraph.diag("scene")
    assert values["bad_stray"] == "1" and LEVEL[level] == "WARN", msg  # counted, recent -> WARN, not ERROR


def test_bag_loop_resets_then_normal(pgraph):
    """A bag loop (stamps jump back 1.3 s): one reset on the first frame of the loop, then the same outputs."""
    n = 14
    frames, boxes = make_clip(n)
    pgraph.run(frames, boxes, stamp=lambda k: 5_000_000_000 + k * FRAME)
    pgraph.run(frames, boxes, first=n, stamp=lambda k: 5_000_000_000 + (k - n) * FRAME)
    fused = [st for _, st in pgraph.fused()]
    assert [st["reset"] for st in fused] == [True] + [False] * (n - 1) + [True] + [False] * (n - 1)
    assert pgraph.scores[n:] == pgraph.scores[:n]
    assert all(st["health"] == "ok" for st in fused[n + 3:])
    assert pgraph.fusion.resets == 1
    level, msg, _ = pgraph.diag("fusion")
    assert LEVEL[level] == "OK", msg


def test_time_jump_forward(pgraph):
    """The stamps jump 30 s forward (a gap, a clock step): every frame fused, no reset, health ok again."""
    n = 16
    frames, boxes = make_clip(n)
    expect, _ = offline_fused(frames, boxes, W, H)
    pgraph.run(frames, boxes, stamp=lambda k: k * FRAME + (30_000_000_000 if k >= 8 else 0))
    fused = planner_ok(pgraph, n)
    assert not any(st["reset"] for st in fused[1:])
    assert [st["score"] for st in fused] == pytest.approx([e.score for e in expect], rel=1e-12, abs=1e-12)
    assert pgraph.fusion.resets == pgraph.scene.resets == pgraph.inter.resets == 0
    level, msg, _ = pgraph.diag("fusion")
    assert LEVEL[level] == "OK", msg


def test_duplicate_stamps(pgraph):
    """Every frame published twice: one fused frame per stamp, the copies counted, the scores unchanged."""
    n = 10
    frames, boxes = make_clip(n)
    expect, _ = offline_fused(frames, boxes, W, H)

    def twice(g, k):
        g.publish(k, frames[k], boxes[k])

    pgraph.run(frames, boxes, extra=twice)
    pgraph.spin_until(lambda: pgraph.inter.bad_counts["duplicate_stamp"] >= n - 1, 10.0)
    fused = planner_ok(pgraph, n)
    assert [s for s, _ in pgraph.fused()] == [k * FRAME for k in range(n)]
    assert [st["score"] for st in fused] == pytest.approx([e.score for e in expect], rel=1e-12, abs=1e-12)
    for node in ("scene", "interaction", "behavior"):
        level, msg, values = pgraph.diag(node)
        assert LEVEL[level] == "WARN" and int(values["bad_duplicate_stamp"]) >= n - 1, (node, msg)


# ----------------------------------------------------------------------------------------------- inputs
@pytest.mark.parametrize("encoding", ["bgra8", "rgba8", "mono8", "yuv422"])
def test_image_encodings(pgraph, encoding):
    """bgra8/rgba8 (alpha dropped) and mono8 are converted; yuv422 (no conversion) is a counted error and the
    frames are fused without the scene expert."""
    from xen_ros.messages.images import rgb_to_image

    n = 8
    frames, boxes = make_clip(n)

    def image(k, rgb, s):
        if encoding == "mono8":
            return rgb_to_image(rgb, s, encoding="mono8")
        msg = rgb_to_image(rgb, s)
        a = np.full(rgb.shape[:2] + (1,), 200, np.uint8)
        px = {"bgra8": np.concatenate([rgb[:, :, ::-1], a], 2), "rgba8": np.concatenate([rgb, a], 2),
              "yuv422": np.zeros(rgb.shape[:2] + (2,), np.uint8)}[encoding]
        msg.encoding, msg.step, msg.data = encoding, px.shape[1] * px.shape[2], px.tobytes()
        return msg

    pgraph.run(frames, boxes, image=image)
    fused = [st for _, st in pgraph.fused()]
    assert len(fused) == n == len(pgraph.scores) and all(math.isfinite(s) for s in pgraph.scores)
    level, msg, values = pgraph.diag("scene")
    if encoding == "yuv422":
        assert pgraph.scene.bad_counts["encoding"] == n
        assert LEVEL[level] == "WARN" and values["bad_encoding"] == str(n), msg
        assert all(set(st["contributed"]) == {"int", "beh"} for st in fused[3:])
        assert all(st["health"] == "degraded" for st in fused[3:]), _health(fused)
        level, msg, _ = pgraph.diag("fusion")
        assert LEVEL[level] == "WARN" and "no score for ffp, str" in msg, msg
    else:
        assert pgraph.scene.bad_counts["encoding"] == 0 and LEVEL[level] == "OK", msg
        planner_ok(pgraph, n)
        if encoding != "mono8":  # the same pixels: the same scores as rgb8
            expect, _ = offline_fused(frames, boxes, W, H)
            assert [st["score"] for st in fused] == pytest.approx([e.score for e in expect], rel=1e-12)


def _cloud(rows, s):
    from xen_ros.messages.boxes import Boxes, boxes_to_cloud

    return boxes_to_cloud(Boxes.from_pixels(rows), s)


@pytest.mark.parametrize("case", ["1000_boxes", "nan_boxes", "huge_boxes"])
def test_box_faults(pgraph, case):
    """1000 boxes are cut to ``max_boxes`` (counted); NaN and huge boxes are dropped (counted); every frame
    is fused from every expert and the score stays finite."""
    n = 8
    frames, boxes = make_clip(n)
    bad = {"1000_boxes": [(100 + i, 16, 9, 1, 1, 0.5) for i in range(1000)],
           "nan_boxes": [(100, math.nan, 5, 2, 2), (101, 5, 5, math.nan, math.inf)],
           "huge_boxes": [(100, 16, 9, 1e30, 1e30), (101, 3e38, 9, 2, 2), (102, 16, 9, 1e9, 2)]}[case]

    def cloud(k, fb, s):
        rows = [(t, *b) for t, b in fb.items()]
        return _cloud(rows + (bad if k % 2 else []), s)

    pgraph.run(frames, boxes, cloud=cloud)
    fused = planner_ok(pgraph, n)
    for node, expert in (("interaction", pgraph.inter), ("behavior", pgraph.beh)):
        level, msg, values = pgraph.diag(node)
        assert LEVEL[level] == "WARN", (node, msg)
        if case == "1000_boxes":
            assert expert.bad_counts["too_many_boxes"] == n // 2
        else:
            assert int(values["bad_boxes"]) == n // 2 * len(bad), values
    if case != "1000_boxes":  # the bad boxes never reach the model: the scores are those without them
        expect, _ = offline_fused(frames, boxes, W, H)
        assert [st["score"] for st in fused] == pytest.approx([e.score for e in expect], rel=1e-12, abs=1e-12)


class PairInteraction(FakeInteraction):
    """The interaction fake with the real expert's "nothing to score": a frame without a pair of boxes has no
    score, and the scorer says why (``nothing_to_score``)."""

    def _int(self, boxes):
        v = super()._int(boxes)
        self.nothing_to_score = v is not None and len(self.prev) < 2
        return None if self.nothing_to_score else v


def test_nothing_to_score_is_not_a_fault():
    """Frames with one box: the interaction expert reports "nothing to score". The planner sees ``ok`` with
    the expert named in ``nothing_to_score`` (fusion state and /diagnostics, level OK), the score fused
    without it as offline; its warm-up before (not ready) is still ``degraded``."""
    n = 12
    frames, boxes = make_clip(n)
    alone = range(5, 9)
    boxes = [{1: b[1]} if k in alone else b for k, b in enumerate(boxes)]
    g = PlannerGraph(interaction=PairInteraction())
    try:
        g.run(frames, boxes)
        fused = planner_ok_but(g, n, "int", alone)
        expect, _ = offline_fused(frames, boxes, W, H, interaction=PairInteraction())
        assert [st["score"] for st in fused] == pytest.approx([e.score for e in expect], rel=1e-12, abs=1e-12)
        assert fused[0]["health"] == fused[1]["health"] == "degraded"  # the fakes' warm-up: not ready
        assert fused[0]["nothing_to_score"] == fused[1]["nothing_to_score"] == ()
        g.run(frames[5:6], boxes[5:6], first=n)  # the last fused frame had nothing to score: /diagnostics
        level, msg, values = g.diag("fusion")
        assert LEVEL[level] == "OK" and values["health"] == "ok" and values["nothing_to_score"] == "int", msg
        level, msg, values = g.diag("interaction")
        assert LEVEL[level] == "OK" and int(values["frames_nothing_to_score"]) == len(alone) + 1, values
        assert int(values["frames_not_ready"]) == 2, values
    finally:
        g.close()


def planner_ok_but(g: PlannerGraph, n: int, column: str, frames) -> list[dict]:
    """:func:`planner_ok`, except that ``column`` is out of the fused ``frames``, named in their
    ``nothing_to_score``, with health ``ok``."""
    fused = [st for _, st in g.fused()]
    assert len(fused) == n and len(g.scores) == n and all(math.isfinite(s) for s in g.scores)
    for k, st in enumerate(fused[3:], start=3):
        gone = k in frames
        assert st["health"] == "ok", _health(fused)
        assert (column not in st["contributed"]) == gone and st["nothing_to_score"] == ((column,) if gone else ())
    return fused


# ----------------------------------------------------------------------------------------------- blind
@pytest.fixture()
def harness():
    yield from closing(FusionHarness)


@pytest.mark.parametrize("policy", ["raise", "hold", "clear"])
def test_all_inputs_stop(harness, policy):
    """Every input stops: within ``stale_after`` + 1 frame of node clock the planner sees ``blind``, ERROR and
    the ``alarm_when_blind`` policy (hold = the last fused alarm, here on), and no made-up score."""
    stale = 0.5
    # thresholds far below the scores: the alarm is on while fused, so that hold and clear differ
    h = harness(calibration=harness_cal(shift=-5.0), sim_time=True,
                overrides={"stale_after": stale, "max_wait": 0.3, "alarm_when_blind": policy})
    t0 = 100.0
    for k in range(5):
        h.set_clock(t0 + 0.1 * k)
        h.frame(k, int(round((t0 + 0.1 * k) * 1e9)))
        assert h.spin_until(lambda: len(h.fused()) == k + 1)
    assert h.spin_until(lambda: len(h.alarms) >= 1 and len(h.scores) == 5) and h.alarms[-1] is True
    last, n_states, n_scores, n_beats = t0 + 0.4, len(h.states), len(h.scores), h.fusion.heartbeats
    h.set_clock(last + stale - 0.1)
    h.fusion.on_watchdog()  # the tick at this clock, run now (deterministic, no wait)
    assert h.fusion.heartbeats == n_beats and h.fusion.health != "blind", "blind before stale_after"
    h.set_clock(last + stale + 0.1)  # stale_after + 1 frame
    assert h.spin_until(lambda: len(h.states) > n_states), "not blind within stale_after + 1 frame"
    want = {"raise": True, "hold": True, "clear": False}[policy]
    stamp, st = h.state(-1)
    assert st["health"] == "blind" and not st["fused"] and st["alarm"] is want and np.isnan(st["score"])
    assert h.spin_until(lambda: h.alarms[-1] is want)
    assert h.spin_until(lambda: any(_level(lv) == "ERROR" and m.startswith("blind") for lv, m, _ in h.fusion_diag()))
    assert len(h.scores) == n_scores, "no /anomaly_score while blind"
    # and it keeps saying so at the model rate
    h.set_clock(last + stale + 0.2)
    assert h.spin_until(lambda: h.state(-1)[0] == int(round((last + stale + 0.2) * 1e9)))
    assert h.state(-1)[1]["health"] == "blind" and h.alarms[-1] is want


# ----------------------------------------------------------------------------------------------- calibration
def test_corrupt_calibration_file_is_one_clear_line(tmp_path):
    from xen_ros.nodes.fusion_node import FusionNode

    bad = {"not_json.json": "{ffp: 1,", "not_cal.json": '{"experts": 3}', "missing.json": None}
    with ros_context() as ctx:
        for name, text in bad.items():
            p = tmp_path / name
            if text is not None:
                p.write_text(text)
            from rclpy.parameter import Parameter

            with pytest.raises(XenError) as e:
                FusionNode(context=ctx, parameter_overrides=[Parameter("calibration_file", value=str(p))])
            assert "\n" not in str(e.value) and name in str(e.value), str(e.value)


def test_corrupt_calibration_message(harness):
    """A calibration message that is not JSON, or lacks a column: counted, the fusion stays blind (ERROR,
    'waiting for calibration'), nothing is fused with it; the good one then fuses normally."""
    from std_msgs.msg import String

    from xen_ros.messages.calibration import calibration_to_msg

    h = harness(calibration=None, overrides={"stale_after": 0.3, "diagnostics_period": 0.1})
    h.cal_pubs["scene"].publish(String(data="{not json"))
    h.cal_pubs["interaction"].publish(calibration_to_msg(harness_cal(), ("beh",)))  # lacks int
    h.cal_pubs["behavior"].publish(String(data='{"experts": {"beh": {"mean": "x"}}}'))
    assert h.spin_until(lambda: h.fusion.bad_counts["calibration"] >= 3), h.fusion.bad_counts
    h.frame(0)
    assert h.spin_until(lambda: any(_level(lv) == "ERROR" and "waiting for calibration of ffp,str,int,beh" in m
                                    for lv, m, _ in h.fusion_diag())), h.fusion_diag()[-1:]
    assert h.fusion.fusion is None and not h.fused() and not h.scores
    assert h.spin_until(lambda: h.alarms and h.alarms[-1] is True), "blind: alarm raised"
    h.publish_calibrations(harness_cal())
    assert h.spin_until(lambda: len(h.fused()) == 1), "the buffered frame is fused once calibrated"
    # then it fuses normally: health ok once every expert is live (stale_after is 0.3 s here, so on a loaded
    # machine the first frame after the wait may still find an expert lagging; a few more frames are allowed)
    for k in range(1, 6):
        h.frame(k)
        assert h.spin_until(lambda: len(h.fused()) == k + 1 and len(h.scores) == k + 1)
        if h.fused()[-1][1]["health"] == "ok":
            break
    assert h.fused()[-1][1]["health"] == "ok", [f[1]["health"] for f in h.fused()]


# ----------------------------------------------------------------------------------------------- parameters
def test_wrong_parameter_type(harness):
    """An int for a float is taken; a string for a number is one clear line (start-up) or a refused set."""
    from rclpy.parameter import Parameter

    h = harness(calibration=harness_cal(), overrides={"max_wait": 1, "stale_after": 2})
    assert h.fusion.aligner.max_wait == 1.0 and isinstance(h.fusion.aligner.max_wait, float)
    (r,) = h.fusion.set_parameters([Parameter("max_wait", value="soon")])
    assert not r.successful and "max_wait" in r.reason and "\n" not in r.reason, r.reason
    (r,) = h.fusion.set_parameters([Parameter("stale_after", value=3)])
    assert r.successful and h.fusion.aligner.stale_after == 3.0
    with pytest.raises(XenError) as e:
        harness(calibration=harness_cal(), overrides={"max_wait": "soon"})
    assert "max_wait" in str(e.value) and "\n" not in str(e.value), str(e.value)
    # an expert node: a string for an int
    from xen_ros.nodes.expert_node import GenericExpertNode

    with ros_context() as ctx:
        with pytest.raises(XenError) as e:
            GenericExpertNode("interaction", scorer=FakeInteraction(), context=ctx,
                              parameter_overrides=[Parameter("max_boxes", value="many")])
        assert "max_boxes" in str(e.value) and "\n" not in str(e.value), str(e.value)
        node = GenericExpertNode("interaction", scorer=FakeInteraction(), context=ctx,
                                 parameter_overrides=[Parameter("image_width", value=32),
                                                      Parameter("pair_timeout", value=1)])
        node.destroy_node()


# ----------------------------------------------------------------------------------------------- processes
def _env(tmp: Path) -> dict:
    """The children's environment (:func:`ros_harness.ros_env`), one torch thread each."""
    return ros_env(tmp, OMP_NUM_THREADS="1")


def test_corrupt_checkpoint_and_bad_parameter_exit_2_not_restarted(tmp_path):
    """A corrupt checkpoint (scene) and a string for a number (fusion ``max_wait``): each node says one line
    and exits 2, ``xen run`` never restarts them and exits 2 once both are down."""
    (tmp_path / "scene.pt").write_bytes(b"PK\x03\x04 not a checkpoint")
    params = write_params(tmp_path / "params.yaml", {"scene_expert": {"checkpoint": str(tmp_path / "scene.pt")},
                                                "fusion": {"max_wait": "soon"}})
    r = subprocess.run([sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params), "--experts", "scene",
                        "--restart-delay", "0.1"], env=_env(tmp_path), capture_output=True, text=True, timeout=300)
    log = r.stdout + r.stderr
    assert r.returncode == 2, log
    for node, words in (("scene_expert", "corrupt or unreadable checkpoint"), ("fusion", "max_wait")):
        assert len(re.findall(rf"started {node} \(pid", log)) == 1, log  # not restarted
        errors = [ln for ln in log.splitlines() if ln.startswith(f"{node}: error:")]
        assert len(errors) == 1 and words in errors[0], log  # one clear line
        assert re.search(rf"{node}.*configuration error, not restarting", log), log


class LiveGraph:
    """``xen run`` (fake scorers, wall clock) fed at 10 Hz by a test node that also records what a planner sees."""

    MAX_WAIT, STALE_AFTER = 5.0, 1.0
    #: the deadline and lease the planner's alarm watch requests (>= the fusion's offered 0.3 s and 1 s)
    WATCH_DEADLINE, WATCH_LEASE = 1.0, 2.0

    def __init__(self, tmp: Path) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import Image, PointCloud2
        from std_msgs.msg import Bool, Float32

        self.tmp, self.env = tmp, _env(tmp)
        cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
        cal.save(tmp / "cal.json")
        box = {"image_width": W, "image_height": H}
        params = write_params(tmp / "params.yaml", {
            "scene_expert": {"scorer_class": "harness:FakeScene"},
            "interaction_expert": {"scorer_class": "harness:FakeInteraction", **box},
            "behavior_expert": {"scorer_class": "harness:FakeBehavior", **box},
            "fusion": {"calibration_file": str(tmp / "cal.json"), "max_wait": self.MAX_WAIT,
                       "stale_after": self.STALE_AFTER}})
        self.log = open(tmp / "run.log", "w+")
        self.proc = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params),
                                      "--fusion-experts", ",".join(COLUMNS),  # all four, not only the alarm's
                                      "--restart-delay", "0.5", "--shutdown-timeout", "30"], env=self.env,
                                     stdout=self.log, stderr=subprocess.STDOUT, text=True)
        os.environ["ROS_DOMAIN_ID"] = self.env["ROS_DOMAIN_ID"]
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx)
        self.node = rclpy.create_node("xen_fault_planner", context=self.ctx)
        from rclpy.executors import SingleThreadedExecutor

        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        rel = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
        self.img_pub = self.node.create_publisher(Image, "/camera/image_raw", QoSProfile(depth=10))
        self.box_pub = self.node.create_publisher(PointCloud2, "/tracks", QoSProfile(depth=10))
        self.fused: list[tuple[float, int, dict]] = []  # (arrival, stamp, state) of fused frames
        self.heartbeats: list[tuple[float, dict]] = []
        self.alarms: list[bool] = []
        self.scores: list[float] = []
        self.expert_scores: dict[str, list[tuple[float, int]]] = {e: [] for e in ("scene", "interaction", "behavior")}
        self.diag: dict[str, list[tuple[float, str, str]]] = {}
        self.node.create_subscription(DiagnosticArray, "/xen/fusion/state", self._on_state, rel)
        self.node.create_subscription(Float32, "/anomaly_score", lambda m: self.scores.append(m.data), rel)
        self.node.create_subscription(Bool, "/anomaly_alarm", lambda m: self.alarms.append(m.data), QoSProfile(
            depth=200, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, rel)
        self._watch_alarm()
        for e in self.expert_scores:
            self.node.create_subscription(DiagnosticArray, f"/xen/{e}/scores", self._on_scores(e), rel)
        self.frames, self.boxes = make_clip(40)
        self.k = 0
        self.sent: dict[int, float] = {}
        self.t0 = time.monotonic()

    def _watch_alarm(self) -> None:
        """A planner's alarm subscription that requests deadline and liveliness (docs/ros.md): its messages and
        its middleware events, with their arrival times."""
        from rclpy.duration import Duration
        from rclpy.event_handler import SubscriptionEventCallbacks
        from rclpy.qos import DurabilityPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import Bool

        self.watch_alarms: list[float] = []
        self.deadline_missed: list[tuple[float, int]] = []  # (arrival, total_count)
        self.liveliness: list[tuple[float, int, int]] = []  # (arrival, alive_count, not_alive_count_change)
        qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         deadline=Duration(seconds=self.WATCH_DEADLINE), liveliness=LivelinessPolicy.AUTOMATIC,
                         liveliness_lease_duration=Duration(seconds=self.WATCH_LEASE))
        events = SubscriptionEventCallbacks(
            deadline=lambda i: self.deadline_missed.append((time.monotonic(), int(i.total_count))),
            liveliness=lambda i: self.liveliness.append((time.monotonic(), int(i.alive_count),
                                                         int(i.not_alive_count_change))))
        self.node.create_subscription(Bool, "/anomaly_alarm", lambda m: self.watch_alarms.append(time.monotonic()),
                                      qos, event_callbacks=events)

    # -- recording
    def _on_state(self, msg) -> None:
        from xen_ros.messages.diagnostics import msg_to_fusion_state

        stamp, st = msg_to_fusion_state(msg)
        if st["fused"]:
            self.fused.append((time.monotonic(), stamp, st))
        else:
            self.heartbeats.append((time.monotonic(), st))

    def _on_scores(self, expert):
        from xen_ros.messages.diagnostics import diagnostic_to_scores

        return lambda m: self.expert_scores[expert].append((time.monotonic(), diagnostic_to_scores(m)[0]))

    def _on_diag(self, msg) -> None:
        for s in msg.status:
            self.diag.setdefault(s.name, []).append((time.monotonic(), _level(s.level), s.message))

    # -- driving
    def pump(self, cond, timeout: float, what: str = "") -> None:
        """Publish a frame every 0.1 s (stamps on the 10 Hz grid) and spin until ``cond()``."""
        from xen_ros.messages.boxes import Boxes, boxes_to_cloud
        from xen_ros.messages.images import rgb_to_image

        t_end = time.monotonic() + timeout
        while not cond():
            if time.monotonic() > t_end:
                raise AssertionError(f"timed out ({timeout:g} s) waiting for {what}:\n{self.text()[-4000:]}")
            now = time.monotonic()
            if now >= self.t0 + 0.1 * self.k:
                i = self.k % len(self.frames)
                stamp = 1000 * 10**9 + self.k * FRAME
                self.img_pub.publish(rgb_to_image(self.frames[i], stamp))
                self.box_pub.publish(boxes_to_cloud(Boxes.from_pixels(
                    [(t, *b) for t, b in self.boxes[i].items()]), stamp))
                self.sent[stamp] = now
                self.k += 1
                if now > self.t0 + 0.1 * self.k + 1.0:  # far behind (a loaded machine): keep 10 Hz from here
                    self.t0 = now - 0.1 * self.k
            self.ex.spin_once(timeout_sec=0.01)

    def text(self) -> str:
        self.log.flush()
        return (self.tmp / "run.log").read_text()

    def pid_of(self, node: str) -> int:
        return int(re.findall(rf"started {node} \(pid (\d+)\)", self.text())[-1])

    def starts(self, node: str) -> int:
        return len(re.findall(rf"started {node} \(pid", self.text()))

    def all_in(self, since: int = 0) -> bool:
        """The last fused frame (stamped after ``since``) has every expert and health ok."""
        return bool(self.fused) and self.fused[-1][1] > since and self.fused[-1][2]["health"] == "ok" \
            and set(self.fused[-1][2]["contributed"]) == set(COLUMNS)

    def assert_never_blind(self, since: float, faulty: str) -> None:
        """No blind heartbeat after ``since``: the experts other than ``faulty`` are alive. Excused only where
        the machine itself stalled (load): a gap of ``stale_after`` in the test's sends, or in the scores of
        every other expert, just before the heartbeat."""
        def gaps_of(times):
            times = sorted(t for t in times if t > since - 2 * self.STALE_AFTER)
            return [(a, b) for a, b in zip(times, times[1:]) if b - a > 0.8 * self.STALE_AFTER]

        others = [t for e, v in self.expert_scores.items() if e != faulty for t, _ in v]
        gaps = gaps_of(self.sent.values()) + gaps_of(others)
        bad = [t for t, _ in self.heartbeats if t > since and not any(a <= t <= b + 0.5 for a, b in gaps)]
        fused = sorted(t for t, _, _ in self.fused)
        assert not bad, (f"blind while the other experts are alive: heartbeats at {[round(t - since, 2) for t in bad]}"
                         f" s; send gaps {[(round(a - since, 2), round(b - since, 2)) for a, b in gaps]}; fused "
                         f"arrivals near: {[round(t - since, 2) for t in fused if bad[0] - 2 < t < bad[-1] + 1]}")

    def fusion_level(self, since: float) -> list[tuple[str, str]]:
        return [(lv, m) for t, lv, m in self.diag.get("xen: fusion", []) if t >= since]

    def close(self) -> None:
        try:
            if self.proc.poll() is None:
                self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=90)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        finally:
            self.log.close()
            self.ex.shutdown()
            self.node.destroy_node()
            rclpy.shutdown(context=self.ctx)


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    g = LiveGraph(tmp_path_factory.mktemp("live"))
    try:
        g.pump(g.all_in, 240.0, "the graph to fuse every expert")
        yield g
    finally:
        g.close()
    assert g.proc.returncode == 0, g.text()[-4000:]


EXPERT_COLUMNS = {"scene": ("ffp", "str"), "interaction": ("int",), "behavior": ("beh",)}


@pytest.mark.slow
def test_sigstop_expert_3s_frames_fuse_without_it(live):
    """SIGSTOP (slow, not dead) the interaction expert for 3 s: once it is stale (``stale_after``) the frames
    fuse without it at once -- not each after ``max_wait`` (5 s here: a stall would fuse none in the 3 s) --
    the planner sees ``degraded`` and /diagnostics STALE naming it; after SIGCONT it is back, health ok."""
    live.pump(live.all_in, 60.0, "every expert")
    pid = live.pid_of("interaction_expert")
    last_sent = max(live.sent)
    os.kill(pid, signal.SIGSTOP)
    t_stop = time.monotonic()
    try:
        live.pump(lambda: time.monotonic() >= t_stop + 3.0, 30.0, "3 s")
    finally:
        os.kill(pid, signal.SIGCONT)
    t_cont = time.monotonic()
    during = [(t, s, st) for t, s, st in live.fused if s > last_sent and t <= t_cont]
    without = [(t, s, st) for t, s, st in during if "int" not in st["contributed"]]
    sent_in_window = [s for s, t in live.sent.items() if s > last_sent and t <= t_cont - 1.5 * live.STALE_AFTER]
    # every frame sent up to stale_after + margin before SIGCONT is fused before it, without int
    assert len(without) >= len(sent_in_window) >= 5, (len(without), len(sent_in_window), len(during))
    lat = sorted(t - live.sent[s] for t, s, _ in without)
    print(f"SIGSTOP 3 s: {len(without)} frames fused without int before SIGCONT; latency median "
          f"{lat[len(lat) // 2]:.3f} s, max {lat[-1]:.3f} s (max_wait {live.MAX_WAIT:g} s)")
    assert lat[len(lat) // 2] < live.MAX_WAIT / 2
    assert any(st["health"] == "degraded" for _, _, st in without)
    assert any(lv == "STALE" and "interaction" in m for lv, m in live.fusion_level(t_stop)), live.fusion_level(t_stop)
    live.assert_never_blind(t_stop, "interaction")
    s_cont = max(live.sent)
    live.pump(lambda: live.all_in(s_cont), 60.0, "interaction back after SIGCONT")
    print(f"SIGCONT -> every expert fused, health ok: {time.monotonic() - t_cont:.2f} s")


@pytest.mark.slow
@pytest.mark.parametrize("expert", ["scene", "interaction", "behavior"])
def test_kill_expert_then_restart(live, expert):
    """SIGKILL an expert: the frames fuse without it (degraded, /diagnostics STALE naming it, never blind);
    ``xen run`` restarts it; it is back in the fused frames within 2 s (of stamps) of its first score."""
    node = f"{expert}_expert"
    cols = set(EXPERT_COLUMNS[expert])
    live.pump(live.all_in, 60.0, "every expert")
    n_start, pid = live.starts(node), live.pid_of(node)
    n_scores = len(live.expert_scores[expert])
    os.kill(pid, signal.SIGKILL)
    t_kill = time.monotonic()
    live.pump(lambda: any(t > t_kill and not cols & set(st["contributed"]) and st["health"] == "degraded"
                          for t, _, st in live.fused), 60.0, f"frames fused without {expert}")
    live.pump(lambda: any(lv == "STALE" and expert in m for lv, m in live.fusion_level(t_kill)), 60.0,
              f"/diagnostics STALE: {expert}")
    live.pump(lambda: live.starts(node) > n_start, 60.0, f"{node} restarted")
    t_restart = time.monotonic()
    # a score after the restart (restart_delay after the kill) comes from the restarted process
    live.pump(lambda: any(t > t_restart for t, _ in live.expert_scores[expert][n_scores:]), 180.0,
              f"a score of the restarted {node}")
    t_first, s_first = next((t, s) for t, s in live.expert_scores[expert][n_scores:] if t > t_restart)
    live.pump(lambda: any(s >= s_first and cols <= set(st["contributed"]) for _, s, st in live.fused), 60.0,
              f"{expert} back in the fused frames")
    t_back, s_back, _ = next((t, s, st) for t, s, st in live.fused if s >= s_first and cols <= set(st["contributed"]))
    print(f"kill {expert}: restart seen {t_restart - t_kill:.1f} s after the kill, first score "
          f"{t_first - t_restart:.1f} s after that; back in fusion {(s_back - s_first) * 1e-9:.1f} s of stamps "
          f"({t_back - t_first:.2f} s wall) after its first score")
    assert (s_back - s_first) * 1e-9 <= 2.0
    live.pump(lambda: live.all_in(s_back), 60.0, "health ok")
    live.assert_never_blind(t_kill, expert)
    assert all(math.isfinite(x) for x in live.scores)


@pytest.mark.slow
def test_kill_fusion_planner_notices_then_restart(live):
    """SIGKILL the fusion: the alarm is latched, but a planner subscription that requests deadline and
    liveliness (docs/ros.md) gets a deadline-missed event within its deadline of the last alarm, and a
    liveliness change (the writer not alive); ``xen run`` restarts the fusion, the alarm comes back to that
    subscription and the fused frames come back with every expert and health ok."""
    live.pump(live.all_in, 60.0, "every expert")
    live.pump(lambda: bool(live.watch_alarms), 60.0, "the alarm watch to hear the alarm")
    n_start, pid = live.starts("fusion"), live.pid_of("fusion")
    os.kill(pid, signal.SIGKILL)
    t_kill = time.monotonic()
    live.pump(lambda: any(t > t_kill for t, _ in live.deadline_missed), 60.0, "a deadline-missed event")
    t_missed = next(t for t, _ in live.deadline_missed if t > t_kill)
    last_alarm = max(t for t in live.watch_alarms if t <= t_missed)
    live.pump(lambda: any(t > t_kill and lost > 0 for t, _, lost in live.liveliness), 60.0,
              "a liveliness change: the alarm's writer not alive")
    t_lost = next(t for t, _, lost in live.liveliness if t > t_kill and lost > 0)
    print(f"kill fusion: deadline missed {t_missed - last_alarm:.2f} s after the last alarm (requested "
          f"{live.WATCH_DEADLINE:g} s), liveliness lost {t_lost - t_kill:.2f} s after the kill (lease "
          f"{live.WATCH_LEASE:g} s requested, 1 s offered)")
    # the middleware times the deadline; a loaded machine may deliver the event late (a wide margin)
    assert t_missed - last_alarm <= live.WATCH_DEADLINE + 5.0
    live.pump(lambda: live.starts("fusion") > n_start, 60.0, "fusion restarted")
    t_restart = time.monotonic()
    s_restart = max(live.sent)
    live.pump(lambda: any(t > t_restart for t in live.watch_alarms), 180.0, "the alarm from the restarted fusion")
    live.pump(lambda: live.all_in(s_restart), 120.0, "fused frames with every expert and health ok")
    assert any(t > t_restart and alive >= 1 for t, alive, _ in live.liveliness), live.liveliness
    assert all(math.isfinite(x) for x in live.scores)
