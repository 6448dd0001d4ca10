"""StampGate: hand-computed stamp sequences for the nodes' policy and the aligner's, and a causality check."""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.fusion.stamps import (DUPLICATE, HELD, JUMP_BACK, JUMP_FORWARD, NEW, OUT_OF_ORDER, Held, StampGate,
                                    Verdict)

S = 1_000_000_000  # ns per second
J = 1 * S


def node_gate() -> StampGate:
    """The expert and tracker nodes' gate (no flag)."""
    return StampGate(J)


def aligner_gate() -> StampGate:
    """The gate of one StampAligner source."""
    return StampGate(J, forward_gaps=True, confirm_around=True, keep_held_on_old=True)


def feed(gate: StampGate, *seconds: float) -> list[Verdict]:
    return [gate.update(int(round(t * S)), t) for t in seconds]


def stamps(v: Verdict) -> list[float]:
    return [m.stamp / S for m in v.take]


def test_classes_against_the_last_stamp():
    g = node_gate()
    assert g.peek(5 * S) == NEW
    feed(g, 10)
    assert g.last == 10 * S
    assert [g.peek(int(t * S)) for t in (10, 9.5, 9, 8.9, 11, 11.5, 100)] == \
        [DUPLICATE, OUT_OF_ORDER, OUT_OF_ORDER, JUMP_BACK, NEW, NEW, NEW]
    a = aligner_gate()
    feed(a, 10)
    assert [a.peek(int(t * S)) for t in (9, 8.9, 11, 11.1)] == [OUT_OF_ORDER, JUMP_BACK, NEW, JUMP_FORWARD]
    assert a.near(10 * S, 11 * S) and not a.near(10 * S, 11 * S + 1)
    assert a.jumps_back(8 * S, 9 * S + 1) and not a.jumps_back(8 * S, 9 * S)


def test_a_jump_back_is_held_and_a_continuing_old_stream_makes_it_stray():
    for g in (node_gate(), aligner_gate()):
        v = feed(g, 1, 2, 3, 0.5, 3.1)
        assert [x.kind for x in v] == [NEW, NEW, NEW, HELD, NEW]
        assert v[3].take == () and g.last == 3.1 * S and g.held is None
        assert v[4].stray == Held(int(0.5 * S), 0.5) and v[4].continued and stamps(v[4]) == [3.1]
        assert v[4].jump is None


def test_node_policy_confirms_by_continuation_from_the_held_stamp():
    g = node_gate()
    v = feed(g, 10, 11, 2, 2.1)
    assert v[2].kind == HELD and g.held is None and g.last == 2.1 * S
    assert v[3].kind == NEW and v[3].jump == JUMP_BACK and stamps(v[3]) == [2, 2.1] and v[3].stray is None
    # the same stamp as the held one is a duplicate; the hold goes on
    g = node_gate()
    v = feed(g, 10, 2, 2)
    assert v[2].kind == DUPLICATE and v[2].of_held and v[2].take == () and g.held.stamp == 2 * S
    # a stamp continuing from the held one also confirms it while it is out of order for the old stream
    g = node_gate()
    v = feed(g, 10, 8.5, 9.2)
    assert v[2].kind == NEW and stamps(v[2]) == [8.5, 9.2] and v[2].jump == JUMP_BACK


def test_node_policy_a_held_stamp_that_led_nowhere_is_stray():
    g = node_gate()
    v = feed(g, 10, 2, 5)  # 5 s: not within 1 s after 2 s, and still a jump back from 10 s
    assert v[2].kind == HELD and v[2].stray.stamp == 2 * S and not v[2].continued and g.held.stamp == 5 * S
    g = node_gate()
    v = feed(g, 10, 2, 1.5)  # before the held stamp: not a continuation
    assert v[2].kind == HELD and v[2].stray.stamp == 2 * S and g.held.stamp == int(1.5 * S)
    g = node_gate()
    v = feed(g, 10, 2, 9.5)  # out of order for the old stream: the held one is stray, this one dropped
    assert v[2].kind == OUT_OF_ORDER and v[2].stray.stamp == 2 * S and g.held is None and g.last == 10 * S


def test_aligner_policy_confirms_around_the_held_stamp_in_stamp_order():
    g = aligner_gate()
    v = feed(g, 10, 2, 1.5)
    assert v[2].kind == NEW and v[2].jump == JUMP_BACK and stamps(v[2]) == [1.5, 2] and g.last == 2 * S
    g = aligner_gate()
    v = feed(g, 10, 2, 2.5)
    assert stamps(v[2]) == [2, 2.5] and g.last == 2.5 * S
    # the held stamp again: confirmed, the newer message stands for it
    g = aligner_gate()
    g.update(10 * S, "a")
    g.update(2 * S, "held")
    v = g.update(2 * S, "again")
    assert v.kind == DUPLICATE and v.of_held and v.take == (Held(2 * S, "again"),) and v.jump == JUMP_BACK
    # a forward gap is a jump too
    g = aligner_gate()
    v = feed(g, 10, 20, 20.5)
    assert v[1].kind == HELD and v[2].jump == JUMP_FORWARD and stamps(v[2]) == [20, 20.5]


def test_aligner_policy_keeps_the_held_stamp_over_old_duplicates_and_out_of_order():
    g = aligner_gate()
    v = feed(g, 10, 2, 9.5, 10)
    assert [x.kind for x in v[2:]] == [OUT_OF_ORDER, DUPLICATE]
    assert all(x.stray is None and x.take == () for x in v[2:]) and g.held.stamp == 2 * S and g.last == 10 * S
    v = feed(g, 5)  # far from the held one and a jump: the held one was stray, this one is held
    assert v[0].kind == HELD and v[0].stray.stamp == 2 * S and g.held.stamp == 5 * S


def test_confirm_takes_the_held_stamp():
    for g in (node_gate(), aligner_gate()):
        feed(g, 10, 2)
        v = g.confirm()
        assert v == Verdict(NEW, (Held(2 * S, 2),), JUMP_BACK) and g.last == 2 * S and g.held is None
        with pytest.raises(ValueError):
            g.confirm()
    # jump_ns raised while held: the nodes judge the held stamp again (out of order now: the last stays),
    # the aligner takes it as it is
    g, a = node_gate(), aligner_gate()
    for x in (g, a):
        feed(x, 10, 8.5)
        x.jump_ns = 2 * S
    assert g.confirm().take[0].stamp == int(8.5 * S) and g.last == 10 * S
    assert a.confirm().take[0].stamp == int(8.5 * S) and a.last == int(8.5 * S)


def test_reset_forgets_the_stream():
    g = node_gate()
    feed(g, 10, 2)
    g.reset()
    assert g.last is None and g.held is None and feed(g, 2)[0].kind == NEW


@pytest.mark.parametrize("make", [node_gate, aligner_gate])
def test_verdicts_are_causal_and_reset_restarts(make):
    """The verdicts on a prefix do not change when later stamps are appended; after reset() the same
    stream gives the same verdicts."""
    rng = np.random.default_rng(3)
    steps = rng.choice([1, 1, 1, 2, 0, -1, -3, -15, 15, 40], size=200) * (S // 10)
    seq = [int(x) for x in 100 * S + np.cumsum(steps)]
    g = make()
    full = [g.update(s, i) for i, s in enumerate(seq)]
    assert {v.kind for v in full} >= {NEW, HELD, OUT_OF_ORDER} and any(v.jump for v in full)
    assert any(v.stray is not None for v in full)
    for n in (1, 7, 50, 133):
        p = make()
        assert [p.update(s, i) for i, s in enumerate(seq[:n])] == full[:n]
    g.reset()
    assert [g.update(s, i) for i, s in enumerate(seq)] == full
