"""StampAligner: hand-written sequences and randomised (numpy-seeded) property checks.

The reference for "no loss" is XenFusion stepped over the same rows of scores, as ``xen fuse`` does offline.
"""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.fusion.align import StampAligner
from xen_core.fusion.kalman import XenFusion
from xen_core.scores.calibration import Calibration, ExpertCalibration

SOURCES = {"scene": ("ffp", "str"), "interaction": ("int",), "behavior": ("beh",)}
COLS = {c: s for s, cs in SOURCES.items() for c in cs}
MS = 1_000_000
FRAME = 100 * MS  # 10 Hz


def cal() -> Calibration:
    t = {"ffp": (-0.5, 0.2, -0.2, "real"), "str": (0.3, 0.1, 0.5, "positive"),
         "int": (0.5, 0.2, 0.8, "positive"), "beh": (0.2, 0.1, 0.35, "positive")}
    return Calibration({n: ExpertCalibration(*v) for n, v in t.items()})


def row(k: int) -> dict[str, float]:
    """Deterministic raw scores of frame k."""
    return {"ffp": -0.5 + 0.1 * np.sin(k), "str": 0.3 + 0.05 * np.cos(0.7 * k), "int": 0.5 + 0.02 * k,
            "beh": 0.2 + 0.01 * (k % 3)}


def part(src: str, k: int) -> dict[str, float]:
    return {c: row(k)[c] for c in SOURCES[src]}


def aligner(**kw) -> StampAligner:
    return StampAligner(SOURCES, **{"max_wait": 0.5, "stale_after": 1.0, "jump_threshold": 1.0, **kw})


def feed(al: StampAligner, events):
    """events: (now, source, stamp_ns, scores); poll after each; returns every emitted cell (then flush)."""
    out = []
    for now, src, stamp, sc in sorted(events, key=lambda e: e[0]):
        al.add(src, stamp, sc, now)
        out += al.poll(now)
    return out


# ----------------------------------------------------------------------------------------------- hand-written
def test_complete_cell_emitted_at_once_in_order():
    al = aligner()
    assert al.add("interaction", 0, part("interaction", 0), 0.01) == "ok"
    assert al.add("scene", 0, part("scene", 0), 0.02) == "ok"
    assert al.poll(0.02) == []  # behavior still expected, max_wait not over
    assert al.add("behavior", 0, part("behavior", 0), 0.03) == "ok"
    (c,) = al.poll(0.03)
    assert c.stamp == 0 and c.cell == 0 and c.reset and c.missing == ()
    assert c.contributed == ("scene", "interaction", "behavior")
    assert c.scores == row(0)


def test_max_wait_then_missing_source():
    al = aligner(max_wait=0.5)
    al.add("scene", 0, part("scene", 0), 10.0)
    al.add("interaction", 0, part("interaction", 0), 10.1)
    assert al.poll(10.49) == []
    (c,) = al.poll(10.5)
    assert c.missing == ("behavior",) and "beh" not in c.scores


def test_stale_source_is_not_waited_for_and_recovers():
    al = aligner(max_wait=5.0, stale_after=1.0)
    al.add("behavior", 0, part("behavior", 0), 0.0)
    for k in range(1, 25):  # behavior dies after frame 0
        now = k * 0.1
        al.add("scene", k * FRAME, part("scene", k), now)
        al.add("interaction", k * FRAME, part("interaction", k), now)
        al.poll(now)
    assert al.status["behavior"].stale and al.status["behavior"].stale_events == 1
    al.add("scene", 25 * FRAME, part("scene", 25), 2.5)
    al.add("interaction", 25 * FRAME, part("interaction", 25), 2.5)
    (c,) = al.poll(2.5)  # not waited for although max_wait is 5 s
    assert c.stamp == 25 * FRAME and c.missing == ("behavior",)
    al.add("behavior", 26 * FRAME, part("behavior", 26), 2.6)
    al.poll(2.6)
    assert not al.status["behavior"].stale


def test_never_seen_source_becomes_stale_after_stale_after():
    al = aligner(max_wait=100.0, stale_after=1.0)
    al.poll(0.0)
    al.add("scene", 0, part("scene", 0), 50.5)  # a sim clock jumped from 0 to 50: not stale yet
    al.add("interaction", 0, part("interaction", 0), 50.5)
    assert al.poll(51.4) == []
    (c,) = al.poll(51.51)
    assert c.missing == ("behavior",)


def test_off_grid_stamp_lands_in_the_same_cell():
    al = aligner()
    al.add("interaction", 5 * FRAME, part("interaction", 5), 0.0)
    al.add("behavior", 5 * FRAME, part("behavior", 5), 0.0)
    al.add("scene", 5 * FRAME + 33 * MS, part("scene", 5), 0.0)  # lost the on-grid image, scored the next
    (c,) = al.poll(0.0)
    assert c.stamp == 5 * FRAME and c.missing == () and c.scores == row(5)


def test_exact_stamps_with_rate_zero():
    al = aligner(model_rate_hz=0.0)
    al.add("interaction", 5 * FRAME, part("interaction", 5), 0.0)
    al.add("scene", 5 * FRAME + 33 * MS, part("scene", 5), 0.0)
    out = al.poll(1.0)
    assert [c.stamp for c in out] == [5 * FRAME, 5 * FRAME + 33 * MS]


def test_late_duplicate_out_of_order_are_dropped_and_counted():
    al = aligner()
    for s in SOURCES:
        al.add(s, 0, part(s, 0), 0.0)
    assert len(al.poll(0.0)) == 1
    assert al.add("scene", FRAME, part("scene", 1), 0.1) == "ok"
    assert al.add("scene", FRAME, part("scene", 1), 0.1) == "duplicate"
    assert al.add("scene", FRAME // 2, part("scene", 1), 0.1) == "out_of_order"
    for s in ("interaction", "behavior"):
        al.add(s, FRAME, part(s, 1), 0.1)
    assert [c.stamp for c in al.poll(0.1)] == [FRAME]
    # a new (restarted) source stream whose first stamp is an emitted cell: late
    al2 = aligner()
    for s in ("scene", "interaction"):
        al2.add(s, 0, part(s, 0), 0.0)
        al2.add(s, FRAME, part(s, 1), 0.1)
    assert len(al2.poll(0.7)) == 2
    assert al2.add("behavior", 0, part("behavior", 0), 0.7) == "late"
    assert dict(al.dropped) == {"duplicate": 1, "out_of_order": 1} and al2.dropped["late"] == 1


def test_one_stray_past_stamp_removes_nothing():
    """A single scene score stamped 5 s in the past must not drop int/beh afterwards."""
    al = aligner()
    ev = []
    for k in range(100, 140):
        now = k * 0.1
        for s in SOURCES:
            ev.append((now, s, k * FRAME, part(s, k)))
        if k == 110:
            ev.append((now + 0.01, "scene", (k - 50) * FRAME, part("scene", 0)))
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [k * FRAME for k in range(100, 140)]
    assert all(c.missing == () for c in out)
    assert al.dropped == {"stray": 1} and al.epoch == 0 and not any(c.reset for c in out[1:])


def test_one_stray_future_stamp_removes_nothing():
    al = aligner()
    ev = [(k * 0.1, s, k * FRAME, part(s, k)) for k in range(100, 140) for s in SOURCES]
    ev.append((110 * 0.1 + 0.01, "interaction", 170 * FRAME, part("interaction", 0)))
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [k * FRAME for k in range(100, 140)]
    assert all(c.missing == () for c in out) and al.dropped == {"stray": 1}


def test_bag_loop_resets_once_for_all_sources():
    al = aligner()
    ev = []
    n = 14  # 1.3 s: the loop jumps back more than jump_threshold
    for loop in range(2):
        for k in range(n):
            now = loop * 2.0 + k * 0.1
            for i, s in enumerate(SOURCES):
                ev.append((now + 0.01 * i, s, 5_000 * MS + k * FRAME, part(s, k)))
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [5_000 * MS + k * FRAME for k in range(n)] * 2
    assert [c.reset for c in out] == [True] + [False] * (n - 1) + [True] + [False] * (n - 1)
    assert [c.epoch for c in out] == [0] * n + [1] * n
    assert all(c.missing == () for c in out) and al.time_jumps == 1 and not al.dropped


def test_loop_of_a_single_source_is_confirmed_by_its_next_stamp():
    al = StampAligner({"scene": ("ffp", "str")}, max_wait=0.5)
    ev = [(loop * 2 + k * 0.1, "scene", k * FRAME, part("scene", k)) for loop in range(2) for k in range(15)]
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [k * FRAME for k in range(15)] * 2
    assert al.time_jumps == 1 and out[15].reset


def test_lagging_source_after_loop_joins_with_its_own_jump():
    """behavior is 3 frames behind: its last frames of loop 1 still count, then it joins loop 2."""
    al = aligner(max_wait=10.0)
    ev = []
    n = 20
    for loop in range(2):
        for k in range(n):
            now = loop * 2.0 + k * 0.1
            ev.append((now, "scene", k * FRAME, part("scene", k)))
            ev.append((now, "interaction", k * FRAME, part("interaction", k)))
            ev.append((now + 0.35, "behavior", k * FRAME, part("behavior", k)))
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [k * FRAME for k in range(n)] * 2
    assert all(c.missing == () for c in out), [(c.stamp, c.missing) for c in out if c.missing]


def test_restarted_source_after_a_gap_is_accepted_at_once():
    al = aligner()
    ev = []
    for k in range(60):
        for s in SOURCES:
            if s == "interaction" and 20 <= k < 40:  # killed, restarted 2 s later
                continue
            ev.append((k * 0.1, s, k * FRAME, part(s, k)))
    out = feed(al, ev) + al.flush(100.0)
    assert [c.stamp for c in out] == [k * FRAME for k in range(60)]
    assert all("interaction" in c.contributed for c in out[40:]) and not al.dropped


def test_clock_going_back_does_not_block():
    al = aligner()
    al.add("scene", 0, part("scene", 0), 50.0)
    al.poll(50.0)
    assert al.poll(1.0) == []  # sim clock looped: arrival times clamp to the new now
    assert len(al.poll(1.5)) == 1


def test_reset_forgets_everything():
    al = aligner()
    for s in SOURCES:
        al.add(s, 7 * FRAME, part(s, 7), 0.0)
    al.poll(0.0)
    al.reset()
    for s in SOURCES:
        assert al.add(s, 0, part(s, 0), 0.0) == "ok"
    (c,) = al.poll(0.0)
    assert c.reset and c.stamp == 0


def test_bad_settings():
    with pytest.raises(XenError):
        StampAligner({}, 10.0)
    with pytest.raises(XenError):
        StampAligner(SOURCES, stale_after=0.0)


# ----------------------------------------------------------------------------------------------- randomised
def offline(frames) -> list:
    f = XenFusion(cal())
    return [f.update(row(k)) for k in frames]


def online(cells) -> list:
    f = XenFusion(cal())
    out = []
    for c in cells:
        if c.reset:
            f.reset()
        out.append(f.update(c.scores))
    return out


@pytest.mark.parametrize("seed", range(20))
def test_no_loss_equals_offline_fusion(seed):
    """Interleaved sources with random latencies (< max_wait), per-source order kept: == xen fuse."""
    rng = np.random.default_rng(seed)
    n = 80
    lat = {s: rng.uniform(0.0, 0.3, n) for s in SOURCES}
    ev = [(k * 0.1 + lat[s][k], s, k * FRAME + int(rng.integers(0, 30)) * MS * (s == "scene"), part(s, k))
          for s in SOURCES for k in range(n)]
    for s in SOURCES:  # keep each source's own order (a stream is FIFO)
        mine = sorted([e for e in ev if e[1] == s], key=lambda e: e[2])
        times = sorted(e[0] for e in mine)
        ev = [e for e in ev if e[1] != s] + [(t, *e[1:]) for t, e in zip(times, mine)]
    al = aligner(max_wait=0.5)
    cells = feed(al, ev) + al.flush(1e3)
    assert [c.cell for c in cells] == list(range(n)) and all(c.missing == () for c in cells)
    for a, b in zip(online(cells), offline(range(n))):
        assert a.score == b.score and a.states == b.states


@pytest.mark.parametrize("seed", range(30))
def test_invariants_under_shuffles_drops_duplicates_jumps(seed):
    rng = np.random.default_rng(100 + seed)
    n = 60
    loops = int(rng.integers(1, 3))
    ev = []
    stray_src = str(rng.choice(list(SOURCES)))
    stray_at = int(rng.integers(10, n - 10))
    for loop in range(loops):
        t0 = loop * (n * 0.1 + 3.0)
        for s in SOURCES:
            for k in range(n):
                if rng.random() < 0.1:  # drop
                    continue
                now = t0 + k * 0.1 + rng.uniform(0, 0.6)  # up to 0.6 s latency: shuffles within a source too
                ev.append((now, s, k * FRAME, part(s, k)))
                if rng.random() < 0.05:  # duplicate
                    ev.append((now + rng.uniform(0, 0.2), s, k * FRAME, part(s, k)))
    off = int(rng.choice([-1, 1])) * int(rng.integers(20, 40)) * FRAME
    stray = (stray_at * 0.1 + 0.05, stray_src, stray_at * FRAME + off, part(stray_src, 0))

    def run(events):
        al = aligner(max_wait=0.4, stale_after=1.0)
        return al, feed(al, events) + al.flush(1e4)

    al, cells = run(ev + [stray])
    seen = set()
    for c in cells:
        assert (c.epoch, c.stamp) not in seen, "a stamp fused twice"
        seen.add((c.epoch, c.stamp))
    for e in range(al.epoch + 1):
        st = [c.stamp for c in cells if c.epoch == e]
        assert st == sorted(st) and len(set(st)) == len(st), "stamps must increase within an epoch"
    assert al.epoch == loops - 1 and al.time_jumps == loops - 1
    assert [c.reset for c in cells].count(True) == loops
    # the stray never removed another source: their contributions are those of the run without it
    _, ref = run(ev)
    others = [s for s in SOURCES if s != stray_src]

    def contrib(cs):
        return {(c.epoch, c.cell, s) for c in cs for s in others if s in c.contributed}

    assert contrib(cells) == contrib(ref)
    assert al.dropped["stray"] == 1


@pytest.mark.parametrize("seed", range(10))
def test_a_stray_stamp_on_one_source_never_removes_others(seed):
    """No loss except one stray message: every other source contributes to every cell."""
    rng = np.random.default_rng(200 + seed)
    n = 50
    stray_src = str(rng.choice(list(SOURCES)))
    ev = [(k * 0.1 + rng.uniform(0, 0.05), s, 1_000 * FRAME + k * FRAME, part(s, k))
          for s in SOURCES for k in range(n)]
    at = int(rng.integers(5, n - 5))
    off = int(rng.choice([-1, 1])) * int(rng.integers(11, 500)) * FRAME
    ev.append((at * 0.1 + 0.06, stray_src, 1_000 * FRAME + at * FRAME + off, part(stray_src, 0)))
    al = aligner()
    cells = feed(al, ev) + al.flush(1e4)
    assert [c.cell for c in cells] == [1_000 + k for k in range(n)]
    assert all(c.missing == () for c in cells) and al.dropped == {"stray": 1} and al.epoch == 0
    for a, b in zip(online(cells), offline(range(n))):
        assert a.score == b.score


def test_after_a_global_silence_the_first_source_back_does_not_make_the_others_stale():
    al = aligner(max_wait=0.5, stale_after=1.0)
    ev = [(k * 0.1, s, k * FRAME, part(s, k)) for k in range(10) for s in SOURCES]
    ev += [(5.0 + (k - 10) * 0.1 + 0.02 * i, s, k * FRAME, part(s, k)) for k in range(10, 20)
           for i, s in enumerate(SOURCES)]  # every source silent for 4 s (the camera stopped), then back
    out = feed(al, ev) + al.flush(100.0)
    assert [c.cell for c in out] == list(range(20)) and all(c.missing == () for c in out)


def test_source_dead_through_a_silence_becomes_stale_after_stale_after_of_activity():
    al = aligner(max_wait=0.3, stale_after=1.0)
    ev = [(k * 0.1, s, k * FRAME, part(s, k)) for k in range(10) for s in SOURCES]
    ev += [(5.0 + (k - 10) * 0.1, s, k * FRAME, part(s, k)) for k in range(10, 40) for s in ("scene", "interaction")]
    out = feed(al, ev)
    assert al.status["behavior"].stale
    late = [c for c in out if c.cell >= 25]
    assert late and all(c.missing == ("behavior",) for c in late)


def test_forward_gap_held_by_several_sources_loses_none():
    """Every source jumps 30 s forward (a clock step): the first source's held stamp is confirmed by the
    second one, and joins at once -- it is not lost as ``late`` after a ``max_wait`` stall."""
    al = aligner(max_wait=5.0)
    gap = 300 * FRAME
    events = [(0.1 * k + 0.01 * i, s, k * FRAME + (gap if k >= 4 else 0), part(s, k))
              for k in range(8) for i, s in enumerate(SOURCES)]
    out = feed(al, events)
    assert [c.stamp for c in out] == [k * FRAME + (gap if k >= 4 else 0) for k in range(8)]
    assert all(c.missing == () for c in out) and not al.dropped and al.time_jumps == 0
    assert [c.scores for c in out] == [row(k) for k in range(8)]


# ----------------------------------------------------------------------------------------------- multi-rate
def test_period_wait_bounds_the_wait_per_source():
    """Rule 6: with period_wait 1, a frame waits for the period-2 scene at most 2 frames (0.2 s), for a
    period-1 source at most 0.1 s, never more than max_wait."""
    al = aligner(max_wait=0.5, periods={"scene": 2}, period_wait=1.0)
    assert al.wait_of("scene") == pytest.approx(0.2) and al.wait_of("behavior") == pytest.approx(0.1)
    al.add("interaction", 0, part("interaction", 0), 10.0)
    al.add("behavior", 0, part("behavior", 0), 10.0)
    assert al.poll(10.19) == []  # scene (period 2) still waited for
    (c,) = al.poll(10.201)
    assert c.missing == ("scene",)
    al.add("scene", FRAME, part("scene", 1), 10.25)
    al.add("interaction", FRAME, part("interaction", 1), 10.25)
    assert al.poll(10.34) == []
    (c,) = al.poll(10.351)  # behavior (period 1) waited for 0.1 s only
    assert c.missing == ("behavior",)
    assert aligner(max_wait=0.15, periods={"scene": 2}, period_wait=1.0).wait_of("scene") == pytest.approx(0.15)
    assert aligner(max_wait=0.5, periods={"scene": 2}).wait_of("scene") == 0.5  # period_wait 0: max_wait only


def test_late_score_of_a_slow_source_is_carried_while_fresh():
    """Rule 6: a late scene score (period 2) is fused into the next cell (still fresh); one of period 1 is
    dropped as late; a carried score that is no longer fresh is dropped as late too."""
    al = aligner(max_wait=0.5, periods={"scene": 2}, period_wait=1.0)
    for src in ("interaction", "behavior"):
        al.add(src, 0, part(src, 0), 0.0)
    (c0,) = al.poll(0.201)
    assert c0.missing == ("scene",)
    assert al.add("scene", 0, part("scene", 0), 0.21) == "carried"
    assert al.add("behavior", 0, part("behavior", 0), 0.21) == "duplicate"
    for src in ("interaction", "behavior"):
        al.add(src, FRAME, part(src, 1), 0.22)
    al.add("scene", FRAME, {"ffp": None, "str": None}, 0.23)  # scene's own message for cell 1 (not scheduled)
    (c1,) = al.poll(0.23)
    # the scene reported cell 1 itself: its carried score of cell 0 is superseded (counted late)
    assert c1.carried == {} and c1.contributed == ("scene", "interaction", "behavior")
    assert al.dropped["late"] == 1 and al.carried == 0
    al.add("interaction", 2 * FRAME, part("interaction", 2), 0.3)
    al.add("behavior", 2 * FRAME, part("behavior", 2), 0.3)
    (c2,) = al.poll(0.5)
    assert c2.missing == ("scene",)
    assert al.add("scene", 2 * FRAME, part("scene", 2), 0.51) == "carried"
    for src in ("interaction", "behavior"):
        al.add(src, 3 * FRAME, part(src, 3), 0.52)
    (c3,) = al.poll(0.721)  # cell 3: the scene score of cell 2 is fresh (2 + period 2 > 3): carried
    assert c3.carried == {"scene": 2} and c3.contributed == ("scene", "interaction", "behavior")
    assert c3.scores["ffp"] == part("scene", 2)["ffp"] and c3.scores["int"] == part("interaction", 3)["int"]
    assert al.carried == 1
    # period 1: late is late
    al2 = aligner(max_wait=0.1)
    al2.add("interaction", 0, part("interaction", 0), 0.0)
    al2.poll(0.2)
    assert al2.add("scene", 0, part("scene", 0), 0.3) == "late"
    # a carried score older than its period is dropped when the next cell comes
    al3 = aligner(max_wait=0.1, periods={"scene": 2})
    al3.add("interaction", 0, part("interaction", 0), 0.0)
    al3.poll(0.2)
    assert al3.add("scene", 0, part("scene", 0), 0.3) == "carried"
    al3.add("interaction", 5 * FRAME, part("interaction", 5), 0.4)
    (c,) = al3.poll(0.6)
    assert c.carried == {} and al3.dropped["late"] == 1


def test_freshness_per_column():
    from xen_core.fusion.freshness import Freshness

    f = Freshness({"ffp": 2, "str": 2, "int": 1}, 10.0)
    assert f.fresh_for("ffp") == pytest.approx(0.2) and f.fresh_for("int") == pytest.approx(0.1)
    assert f.update(0, ["str", "int"]) == ("str", "int")
    assert f.update(1, ["ffp"]) == ("ffp", "str")  # str scored at 0 is fresh at 1; int is not
    assert f.update(2, ["int"]) == ("ffp", "int")
    assert f.update(4, []) == ()
    f.reset()
    assert f.update(5, []) == ()
    f.update(6, ["ffp"])
    assert f.update(8, ["ffp"], {"ffp": 7}) == ("ffp",) and f.fresh(9) == ()  # a carried score: from its own cell
    exact = Freshness({"ffp": 2}, 0.0)
    assert exact.update(100, ["ffp"]) == ("ffp",) and exact.fresh(101) == ()


def test_nothing_to_score_travels_with_its_cell_and_stands_for_a_period():
    from xen_core.fusion.freshness import Freshness

    al = aligner(max_wait=0.5)
    for src, nothing in (("scene", ("ffp",)), ("interaction", ("int",)), ("behavior", ())):
        sc = {**part(src, 0), "int": None} if src == "interaction" else part(src, 0)
        al.add(src, 0, sc, 0.0, nothing_to_score=nothing)
    (c,) = al.poll(0.0)
    # only a column without a score can be "nothing to score"; the scores are untouched
    assert c.nothing_to_score == ("int",) and c.scores == {**row(0), "int": None}
    al.add("scene", FRAME, part("scene", 1), 0.1)
    al.add("interaction", FRAME, {"int": None}, 0.1)
    al.add("behavior", FRAME, {"beh": None}, 0.1, nothing_to_score=("beh",))
    (c,) = al.poll(0.1)
    assert c.nothing_to_score == ("beh",)
    f = Freshness({"ffp": 1, "int": 1, "beh": 3}, 10.0)
    assert f.update(0, ["ffp", "beh"], nothing=["int"]) == ("ffp", "beh") and f.nothing_to_score(0) == ("int",)
    assert f.update(1, ["ffp"]) == ("ffp", "beh") and f.nothing_to_score(1) == ()  # int: not a report of 1
    f.update(3, ["ffp", "int"], nothing=["beh"])
    # beh (period 3): its "nothing" of cell 3 stands on cells 3-5, a newer score replaces it
    assert [f.nothing_to_score(k) for k in (3, 4, 5, 6)] == [("beh",), ("beh",), ("beh",), ()]
    f.update(4, ["beh"])
    assert f.nothing_to_score(4) == () and "beh" in f.fresh(5)
    f.reset()
    assert f.nothing_to_score(4) == ()


# ----------------------------------------------------------------------------------------------- deadlines
def test_next_deadline_is_the_end_of_the_wait_or_the_silence():
    al = aligner(max_wait=0.5, stale_after=1.0)
    assert al.next_deadline(0.0) is None  # nothing pending
    al.add("behavior", 0, part("behavior", 0), 9.8)
    al.poll(9.8)
    al.add("scene", FRAME, part("scene", 1), 10.0)
    al.add("interaction", FRAME, part("interaction", 1), 10.1)
    al.poll(10.1)
    # cell 1 waits for behavior: its max_wait ends at 10.5, its silence makes it stale at 10.8
    assert al.next_deadline(10.1) == pytest.approx(10.5)
    al.max_wait = 5.0
    assert al.next_deadline(10.1) == pytest.approx(10.8)  # stale first: not waited for any more
    assert al.poll(10.79) == [] and len(al.poll(10.81)) == 1
    assert al.next_deadline(10.81) is None


@pytest.mark.parametrize("seed", range(12))
def test_polling_at_the_deadlines_equals_a_periodic_poll(seed):
    """Arrivals plus a poll at each ``next_deadline`` emit the same cells as a 1 ms periodic poll that also
    polls at each arrival before taking it (sources that lag, die and come back, two periods), never later."""
    rng = np.random.default_rng(300 + seed)
    n = 60
    periods = {"scene": int(rng.integers(1, 3)), "interaction": 1, "behavior": 1}
    first_dead = str(rng.choice(list(SOURCES)))  # at least one source dies for a while, then comes back
    dead = {s: (int(rng.integers(10, 30)), int(rng.integers(30, 50))) for s in SOURCES
            if s == first_dead or rng.random() < 0.5}
    ev = []
    for s in SOURCES:
        t = 0.0
        for k in range(n):
            if s in dead and dead[s][0] <= k < dead[s][1]:
                continue
            t = max(t, k * 0.1 + rng.uniform(0.0, 0.35))  # a source's stream is FIFO
            ev.append((round(t, 4), s, k * FRAME, part(s, k)))
    ev.sort(key=lambda e: e[0])
    # max_wait below stale_after: the first frames after a death wait their max_wait out (deadlines)
    kw = {"max_wait": float(rng.uniform(0.1, 0.35)), "stale_after": float(rng.uniform(0.4, 1.0)),
          "periods": periods, "period_wait": float(rng.choice([0.0, 1.0]))}

    def periodic():
        al, out, i = aligner(**kw), [], 0
        for ms in range(int(n * 100 + 3000)):
            now = ms * 1e-3
            while i < len(ev) and ev[i][0] <= now:  # the rule at the arrival time, then with the arrival
                out += [(now, c) for c in al.poll(ev[i][0])]
                al.add(*ev[i][1:], ev[i][0])
                out += [(now, c) for c in al.poll(ev[i][0])]
                i += 1
            out += [(now, c) for c in al.poll(now)]
        return out

    def on_deadlines():
        al, out, i, deadline = aligner(**kw), [], 0, None
        while i < len(ev) or deadline is not None:
            if deadline is not None and (i == len(ev) or deadline < ev[i][0]):
                now = deadline
            else:
                now = ev[i][0]
                al.add(*ev[i][1:], now)
                i += 1
            out += [(now, c) for c in al.poll(now)]
            deadline = al.next_deadline(now)
            if deadline is not None:  # a wait that ends at this very time (rounding): just after it
                deadline = max(deadline, now + 1e-6)
        return out

    a, b = periodic(), on_deadlines()
    key = [(c.cell, c.contributed, c.missing, c.scores) for _, c in a]
    assert key == [(c.cell, c.contributed, c.missing, c.scores) for _, c in b]
    arrivals = {e[0] for e in ev}
    assert any(t not in arrivals for t, _ in b)  # some cells were emitted on a deadline, not on an arrival
    assert all(tb <= ta + 1e-9 for (ta, _), (tb, _) in zip(a, b))
