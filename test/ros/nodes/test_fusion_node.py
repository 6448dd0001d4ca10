"""The fusion node alone, fed by a test publisher of score and calibration messages (one executor).

Blind detection runs on the node clock: those tests drive a simulated ``/clock`` so that "within
``stale_after`` + 1 frame" is checked in clock steps, never with a timed assertion.
"""
from __future__ import annotations

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import fake_calibration as cal, REPO  # noqa: E402
from ros_harness import closing, FRAME, FusionHarness, param as _p, ros_context, row, SOURCES, spin_until  # noqa: E402
from xen_core.errors import XenError  # noqa: E402
from xen_core.fusion.kalman import XenFusion  # noqa: E402
from xen_core.scores.calibration import Calibration  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture()
def harness():
    yield from closing(FusionHarness)


def offline(n: int, c: Calibration):
    f = XenFusion(c, ("ffp", "str", "int", "beh"))  # the harness fuses all four
    return [f.update(row(k)) for k in range(n)]


# ----------------------------------------------------------------------------------------------- calibration
def test_calibration_intake_merges_in_registry_order_with_the_override_on_top():
    from xen_ros.messages.common import ConversionError
    from xen_ros.nodes.fusion_calibration import CALIBRATION_WAIT_BUFFER, CalibrationIntake

    def of(cols, shift=0.0):
        return Calibration({c: cal(shift=shift).columns[c] for c in cols})

    cols = {"scene": ("ffp", "str"), "interaction": ("int",)}
    c = CalibrationIntake(cols, ("ffp", "str", "int"), None)
    assert c.missing() == ["ffp", "str", "int"] and not c.overridden("scene")
    with pytest.raises(ConversionError) as e:  # the interaction calibration must carry int
        c.receive("interaction", of(("ffp",)))
    assert e.value.reason == "calibration" and c.received == {}
    assert c.receive("scene", of(("ffp", "str"))) and not c.receive("scene", of(("ffp", "str")))  # the same again
    assert c.missing() == ["int"] and c.receive("scene", of(("ffp", "str", "int"), 0.1))
    assert c.missing() == [] and c.receive("interaction", of(("int",)))
    assert c.merged().columns["int"] == cal().columns["int"]  # registry order: interaction after scene
    assert c.merged().columns["str"] == cal(shift=0.1).columns["str"]
    o = CalibrationIntake(cols, ("ffp", "str", "int"), of(("int",), 0.5))
    assert o.overridden("interaction") and not o.overridden("scene") and o.missing() == ["ffp", "str"]
    o.receive("interaction", of(("int",)))
    assert o.merged().columns["int"] == cal(shift=0.5).columns["int"]  # the override wins
    n = CALIBRATION_WAIT_BUFFER * 2
    assert not any(c.wait(("scene", k)) for k in range(n)) and c.wait(("scene", n))
    assert c.waited == n + 1 and c.backlog()[0] == ("scene", 1) and c.backlog() == []


def test_scores_wait_for_the_calibration_topics_then_fuse_as_offline(harness):
    h = harness()
    for k in range(4):
        h.frame(k)
    assert h.spin_until(lambda: h.fusion.calibrations.waited == 12)
    assert h.fused() == [] and h.fusion.calibrations.missing() == ["ffp", "str", "int", "beh"]
    h.publish_calibrations(cal(), ("scene", "interaction"))
    assert h.spin_until(lambda: h.fusion.calibrations.missing() == ["beh"])
    assert h.fused() == []
    h.publish_calibrations(cal(), ("behavior",))
    assert h.spin_until(lambda: len(h.fused()) == 4)
    for k in range(4, 8):
        h.frame(k)
    assert h.spin_until(lambda: len(h.fused()) == 8)
    exp = offline(8, cal())
    for k, ((stamp, st), e) in enumerate(zip(h.fused(), exp)):
        assert stamp == k * FRAME and st["score"] == e.score and st["health"] == "ok"
        assert st["threshold"] == pytest.approx(e.threshold)


def test_calibration_file_overrides_the_experts(harness, tmp_path):
    cal(shift=0.3).save(tmp_path / "cal.json")
    h = harness(overrides={"calibration_file": str(tmp_path / "cal.json")})
    h.publish_calibrations(cal())
    h.frame(0)
    assert h.spin_until(lambda: len(h.fused()) == 1)
    assert h.fused()[0][1]["threshold"] == pytest.approx(cal(shift=0.3).ensemble_threshold(("ffp", "str", "int",
                                                                                                 "beh")))
    assert h.fusion.fusion.threshold != pytest.approx(cal().ensemble_threshold(("ffp", "str", "int", "beh")))


# ----------------------------------------------------------------------------------------------- alignment
def test_stray_old_stamp_on_one_expert_loses_nothing(harness):
    """One scene score stamped 5 s in the past; int and beh keep contributing."""
    h = harness(calibration=cal())
    base = 1000 * FRAME
    for k in range(30):
        h.frame(k, base + k * FRAME)
        if k == 10:
            h.publish("scene", base + (k - 50) * FRAME, row(0))
        assert h.spin_until(lambda: len(h.fused()) == k + 1), f"frame {k} not fused"
    got = h.fused()
    assert [s for s, _ in got] == [base + k * FRAME for k in range(30)]
    assert all(set(st["contributed"]) == {"ffp", "str", "int", "beh"} for _, st in got)
    assert [st["score"] for _, st in got] == [e.score for e in offline(30, cal())]
    assert h.fusion.aligner.dropped["stray"] == 1 and h.fusion.aligner.epoch == 0


# ----------------------------------------------------------------------------------------------- watchdog
def test_blind_raises_alarm_and_error_within_stale_after_plus_one_frame(harness):
    h = harness(calibration=cal(), sim_time=True, overrides={"stale_after": 0.5, "max_wait": 0.3})
    t0 = 100.0
    for k in range(5):
        h.set_clock(t0 + 0.1 * k)
        h.frame(k, int(round((t0 + 0.1 * k) * 1e9)))
        assert h.spin_until(lambda: len(h.fused()) == k + 1)
    assert not any(h.alarms), "the fake scores are below tau: no alarm while fused"
    last = t0 + 0.4
    n_states = len(h.states)
    # inputs stop; the node clock goes on in model-rate steps
    h.set_clock(last + 0.4)
    h.spin_until(lambda: False, 0.3)
    assert len(h.states) == n_states, "not blind before stale_after"
    h.set_clock(last + 0.5 + 0.1)  # stale_after + 1 frame
    assert h.spin_until(lambda: len(h.states) > n_states), "no heartbeat once blind"
    stamp, st = h.state(-1)
    assert st["health"] == "blind" and not st["fused"] and st["alarm"] is True
    assert stamp == int(round((last + 0.6) * 1e9)) and np.isnan(st["score"])
    assert h.spin_until(lambda: h.alarms and h.alarms[-1] is True), "alarm_when_blind=raise"
    assert h.spin_until(lambda: any(lv == b"\x02" or lv == 2 for lv, _, _ in h.fusion_diag())), "ERROR when blind"
    lv, msg, vals = [d for d in h.fusion_diag() if d[0] in (2, b"\x02")][-1]
    assert msg.startswith("blind") and vals["health"] == "blind"
    # policy clear, live
    assert h.fusion.set_parameters([_p("alarm_when_blind", "clear")])[0].successful
    h.set_clock(last + 0.7)
    assert h.spin_until(lambda: h.alarms and h.alarms[-1] is False)
    # hold: the last fused alarm (false)
    assert h.fusion.set_parameters([_p("alarm_when_blind", "hold")])[0].successful
    h.set_clock(last + 0.8)
    assert h.spin_until(lambda: h.state(-1)[0] == int(round((last + 0.8) * 1e9)))
    assert h.state(-1)[1]["alarm"] is False
    # inputs come back: fused frames, health ok again
    h.set_clock(last + 0.9)
    h.frame(5, int(round((last + 0.9) * 1e9)))
    assert h.spin_until(lambda: len(h.fused()) == 6)
    assert h.fused()[-1][1]["health"] == "ok"
    assert h.spin_until(lambda: h.fusion_diag() and h.fusion_diag()[-1][2]["health"] == "ok")


def test_stale_expert_is_degraded_and_diagnostics_stale(harness):
    h = harness(calibration=cal(), sim_time=True, overrides={"stale_after": 0.5, "max_wait": 0.3})
    for k in range(12):
        t = 50.0 + 0.1 * k
        h.set_clock(t)
        for s in ("scene", "interaction") if k >= 2 else SOURCES:  # behavior dies after frame 1
            n = h.fusion.aligner.status[s].messages
            h.publish(s, int(round(t * 1e9)), row(k))
            assert h.spin_until(lambda: h.fusion.aligner.status[s].messages > n)
    h.set_clock(50.0 + 1.2)
    assert h.spin_until(lambda: len(h.fused()) == 12)
    last = h.fused()[-1][1]
    assert last["health"] == "degraded" and last["stale"] == ("behavior",) and "int" in last["contributed"]
    assert h.spin_until(lambda: any(lv in (3, b"\x03") for lv, _, _ in h.fusion_diag())), h.fusion_diag()[-3:]
    assert [m for lv, m, _ in h.fusion_diag() if lv in (3, b"\x03")][-1].startswith("stale: behavior")


# ----------------------------------------------------------------------------------------------- parameters
def test_set_parameters_take_effect_or_are_rejected_with_reason(harness):
    h = harness(calibration=cal())
    f = h.fusion
    ok = f.set_parameters([_p("max_wait", 2.5), _p("alarm_mode", "k_of_n"), _p("stale_after", 3),
                           _p("jump_threshold", 2.0), _p("alarm_k", 2)])
    assert all(r.successful for r in ok), [r.reason for r in ok]
    assert f.aligner.max_wait == 2.5 and f.gate.mode == "k_of_n" and f.gate.k == 2
    assert f.aligner.stale_after == 3.0 and isinstance(f.aligner.stale_after, float)
    assert f.aligner.jump_threshold == 2.0
    for p, words in [(_p("max_wait", -1.0), "range"), (_p("max_wait", -1), "minimum"),
                     (_p("alarm_mode", "sometimes"), "not one of"), (_p("alarm_k", 9), "k <= n"),
                     (_p("max_wait", "soon"), "number"), (_p("columns", "S"), "read-only"),
                     (_p("alarm_when_blind", "panic"), "not one of"), (_p("calibration_file", "x.json"),
                                                                       "read-only")]:
        (r,) = f.set_parameters([p])
        assert not r.successful and words in r.reason, (p.name, r.reason)
    assert f.aligner.max_wait == 2.5 and f.gate.k == 2 and f.columns == ("ffp", "str", "int", "beh")
    # the alarm rule in effect: k_of_n with k = 2 of n = 5 over the fused frames
    h.fusion.set_parameters([_p("alarm_n", 3)])
    assert f.gate.n == 3


def test_int_for_float_parameter_and_bad_start_value(harness):
    h = harness(calibration=cal(), overrides={"max_wait": 1, "stale_after": 2})
    assert h.fusion.aligner.max_wait == 1.0 and h.fusion.stale_after == 2.0
    with pytest.raises(XenError, match="max_wait"):
        harness(calibration=cal(), overrides={"max_wait": -3})
    with pytest.raises(XenError, match="alarm"):
        harness(calibration=cal(), overrides={"alarm_mode": "k_of_n", "alarm_k": 7, "alarm_n": 5})
    with pytest.raises(XenError, match="'experts' is called 'columns'"):  # not silently the default columns
        harness(calibration=cal(), overrides={"experts": "ffp,str,int,beh"})


def test_diagnostics_level_reflects_a_recent_window(harness):
    h = harness(calibration=cal(), overrides={"diagnostics_window": 0.5, "diagnostics_period": 0.1})
    h.frame(0)
    assert h.spin_until(lambda: len(h.fused()) == 1)
    h.frame(0)  # duplicates: bad messages
    assert h.spin_until(lambda: any(lv in (1, b"\x01") and "duplicate" in m for lv, m, _ in h.fusion_diag()))
    n = len(h.fusion_diag())
    assert h.spin_until(lambda: any(lv in (0, b"\x00") for lv, _, _ in h.fusion_diag()[n:])), \
        "back to OK once the bad messages left the window"
    assert h.fusion_diag()[-1][2]["bad_duplicate"] == "3"


def test_int_for_float_in_a_yaml_params_file(tmp_path):
    """``max_wait: 1`` (an int for a float parameter) in the YAML starts the node, with 1.0 (no
    InvalidParameterTypeException)."""
    from xen_ros.nodes.fusion_node import FusionNode

    p = tmp_path / "params.yaml"
    p.write_text("fusion:\n  ros__parameters:\n    max_wait: 1\n    stale_after: 2\n    alarm_when_blind: hold\n")
    with ros_context(["--ros-args", "--params-file", str(p)]) as ctx:
        node = FusionNode(calibration=cal(), context=ctx)
        try:
            assert node.aligner.max_wait == 1.0 and node.aligner.stale_after == 2.0
            assert node.alarm_when_blind == "hold"
        finally:
            node.destroy_node()


# ----------------------------------------------------------------------------------------------- multi-rate
def test_slow_expert_never_holds_the_others_back_beyond_its_period(harness):
    """On a simulated clock (no timed assertion): with ``period_wait`` 1 and ``max_wait`` 30 s, a
    frame waits for the scene expert (period 2, said in its score messages) 0.2 s, not 30; its score of the
    last frame is still fresh (health ok); its late score is fused into the next frame while fresh."""
    from xen_ros.messages.diagnostics import scores_to_diagnostic, ScoreValue

    h = harness(calibration=cal(), sim_time=True,
                overrides={"max_wait": 30.0, "period_wait": 1.0, "stale_after": 100.0})
    t0 = 50.0
    base = int(t0 * 1e9)

    def scene(k: int, scored: bool = True) -> None:
        vals = {c: ScoreValue(row(k)[c] if scored else None) for c in SOURCES["scene"]}
        h.score_pubs["scene"].publish(scores_to_diagnostic(base + k * FRAME, "camera", vals, "",
                                                              {"period": 2}))

    def boxes(k: int) -> None:  # received at the current node clock
        n = {s: h.fusion.aligner.status[s].messages for s in ("interaction", "behavior")}
        for s in n:
            h.publish(s, base + k * FRAME, row(k))
        assert h.spin_until(lambda: all(h.fusion.aligner.status[s].messages > n[s] for s in n))

    h.set_clock(t0)
    scene(0)
    boxes(0)
    assert h.spin_until(lambda: len(h.fused()) == 1)
    assert h.fusion.aligner.periods["scene"] == 2 and h.fusion.freshness.fresh_for("ffp") == pytest.approx(0.2)
    assert h.fusion.wait_timer.is_canceled()  # nothing waits: no timer
    # frame 1: the scene is busy (no message); the others are not held beyond its period
    h.set_clock(t0 + 0.1)
    boxes(1)
    # a frame waits: one wake-up at the end of its wait for the scene (0.2 s from its first score), no polling
    assert not h.fusion.wait_timer.is_canceled()
    assert h.fusion.wait_timer.timer_period_ns == pytest.approx(200_000_000, abs=1_000)
    h.set_clock(t0 + 0.25)
    assert not h.spin_until(lambda: len(h.fused()) == 2, 0.5), "waited less than the scene's period (0.2 s)"
    h.set_clock(t0 + 0.31)
    assert h.spin_until(lambda: len(h.fused()) == 2), "held back beyond the scene's period"
    _, st = h.fused()[1]
    assert st["missing"] == ("scene",) and set(st["contributed"]) == {"int", "beh"}
    assert set(st["fresh"]) == {"ffp", "str", "int", "beh"} and st["health"] == "ok"  # scene's frame-0 score
    assert st["fresh_for_ffp"] == pytest.approx(0.2) and st["fresh_for_int"] == pytest.approx(0.1)
    # the scene's score of frame 1 arrives late: still fresh for frame 2, so it is fused there
    scene(1)
    assert h.spin_until(lambda: h.fusion.aligner.carried + h.fusion.aligner.dropped["late"] == 0
                        and h.fusion.aligner.status["scene"].messages == 2)
    h.set_clock(t0 + 0.35)
    boxes(2)
    h.set_clock(t0 + 0.56)
    assert h.spin_until(lambda: len(h.fused()) == 3)
    _, st = h.fused()[2]
    assert set(st["contributed"]) == {"ffp", "str", "int", "beh"} and h.fusion.aligner.carried == 1
    # frame 3, nothing from the scene since frame 1: ffp/str are stale now (1 + 2 <= 3)
    boxes(3)
    h.set_clock(t0 + 0.8)
    assert h.spin_until(lambda: len(h.fused()) == 4)
    _, st = h.fused()[3]
    assert set(st["fresh"]) == {"int", "beh"} and st["health"] == "degraded"


def test_wait_timer_is_armed_only_while_active_and_a_frame_waits(harness):
    """A frame waiting for two experts arms the one-shot at the end of its max_wait; deactivate disarms it (no
    callback of an inactive node), a message after activate arms it again, the frame is fused at its wait."""
    from rclpy.lifecycle import TransitionCallbackReturn

    h = harness(calibration=cal(), overrides={"max_wait": 0.4})
    timer = h.fusion.wait_timer
    assert timer.is_canceled()
    h.publish("scene", 0, row(0))
    assert h.spin_until(lambda: h.fusion.aligner.pending == 1 and not timer.is_canceled())
    assert timer.timer_period_ns <= 400_000_000
    assert h.fusion.trigger_deactivate() == TransitionCallbackReturn.SUCCESS
    assert timer.is_canceled() and h.fusion.aligner.pending == 1
    assert h.fusion.trigger_activate() == TransitionCallbackReturn.SUCCESS
    h.publish("interaction", 0, row(0))
    assert h.spin_until(lambda: h.fusion.aligner.status["interaction"].messages == 1 and not timer.is_canceled())
    assert h.spin_until(lambda: len(h.fused()) == 1), "fused when its wait for behavior ran out"
    _, st = h.fused()[0]
    assert st["missing"] == ("behavior",) and timer.is_canceled()


# ----------------------------------------------------------------------------------------------- planner QoS
def ros_md_example(marker: str) -> str:
    """The python code block of ``docs/ros.md`` that contains ``marker``, as it stands in the doc."""
    import re

    text = (REPO / "docs" / "ros.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", text, re.S) if marker in b]
    assert len(blocks) == 1, f"{len(blocks)} python blocks of docs/ros.md contain {marker!r}"
    return blocks[0]


def test_ros_md_fusion_watch_example():
    """The planner example of docs/ros.md, run as written against a fusion node in another participant: it
    hears the alarm, gets a deadline-missed event when the fusion stops publishing (its executor stalls), hears
    it again when it resumes, and a liveliness change to no publisher when the fusion's participant is gone."""
    from rclpy.executors import SingleThreadedExecutor

    scope = {"__name__": "ros_md_example"}  # not __main__: the example's rclpy.spin does not run
    exec(compile(ros_md_example("class FusionWatch"), "docs/ros.md", "exec"), scope)
    events = {"deadline": [], "liveliness": []}

    class Watch(scope["FusionWatch"]):
        def on_deadline(self, info):
            events["deadline"].append(int(info.total_count_change))
            super().on_deadline(info)

        def on_liveliness(self, info):
            events["liveliness"].append(int(info.alive_count))
            super().on_liveliness(info)

    h = FusionHarness(calibration=cal(), overrides={"stale_after": 0.1})  # blind at once: the alarm every 0.1 s
    rclpy.init()
    watch = Watch()
    ex = SingleThreadedExecutor()
    ex.add_node(watch)

    def both(cond, timeout=20.0):  # spin the fusion (its own executor) and the planner in turn
        return h.spin_until(lambda: ex.spin_once(timeout_sec=0.01) or cond(), timeout)

    try:
        assert both(lambda: watch.alive and watch.alarm), "the planner hears the alarm (raised: blind)"
        assert watch.fall_back()
        assert both(lambda: h.alarms and h.states), "subscribers that request no deadline or liveliness match too"
        n, d = len(events["liveliness"]), len(events["deadline"])
        # the fusion stalls: its executor is not spun any more
        assert spin_until(ex, lambda: len(events["deadline"]) > d and not watch.alive), "no deadline-missed event"
        assert watch.fall_back()
        assert both(lambda: watch.alive), "the alarm again once the fusion runs"
        h.close()  # the fusion's participant leaves
        h = None
        assert spin_until(ex, lambda: events["liveliness"][n:] and events["liveliness"][-1] == 0), events
        assert not watch.alive and watch.fall_back()
    finally:
        ex.shutdown()
        watch.destroy_node()
        rclpy.shutdown()
        if h is not None:
            h.close()
