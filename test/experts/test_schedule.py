"""The multi-rate schedule: registry ``period``, :class:`ScoreSchedule`, :func:`scheduled_update`,
and :func:`score_frames` running it (what the expert node runs live)."""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.experts import REGISTRY, ExpertSpec
from xen_core.experts.offline import ScoreSchedule, scheduled_update, score_frames, takes_score_flag
from xen_core.inputs.frame import Frame


class Counting:
    """int = number of frames seen so far (its causal state); with or without the ``score`` hook."""

    def __init__(self, hook: bool) -> None:
        self.hook = hook
        self.calls: list[bool] = []
        self.reset()

    def reset(self) -> None:
        self.n = 0

    def _update(self, frame, score=True):
        self.n += 1
        self.calls.append(score)
        return {"int": float(self.n)} if score else {}

    def update(self, *a, **k):  # replaced per instance below
        raise NotImplementedError


def counting(hook: bool) -> Counting:
    c = Counting(hook)
    if hook:
        c.update = c._update
    else:
        c.update = lambda frame: c._update(frame)
    return c


def test_schedule_scores_0_k_2k_and_restarts_on_reset():
    s = ScoreSchedule(3)
    assert [s.due() for _ in range(7)] == [True, False, False, True, False, False, True]
    s.reset()
    assert [s.due() for _ in range(2)] == [True, False]
    assert all(ScoreSchedule(1).due() for _ in range(5))
    with pytest.raises(ValueError):
        ScoreSchedule(0)


def test_registry_period_is_declared_and_checked():
    assert all(isinstance(s.period, int) and s.period >= 1 for s in REGISTRY.values())
    assert REGISTRY["scene"].fresh_s(10.0) == REGISTRY["scene"].period / 10.0
    with pytest.raises(XenError, match="period"):
        ExpertSpec("x", ("x",), ("image",), "m:C", "x.pt", period=0)


@pytest.mark.parametrize("hook", [True, False])
def test_scheduled_update_advances_the_state_on_every_frame(hook):
    sc = counting(hook)
    assert takes_score_flag(sc) == hook
    sched = ScoreSchedule(2)
    out = [scheduled_update(sc, Frame(k / 10, None, {}), sched.due()) for k in range(5)]
    assert out == [{"int": 1.0}, {}, {"int": 3.0}, {}, {"int": 5.0}]  # state = every frame seen
    assert sc.calls == ([True, False, True, False, True] if hook else [True] * 5)


def test_score_frames_runs_the_schedule_and_period_one_is_unchanged():
    frames = [Frame(k / 10, None, {}, k + 1) for k in range(6)]
    full = score_frames({"interaction": counting(True)}, frames)
    assert full.columns["int"].tolist() == [1, 2, 3, 4, 5, 6]
    slow = score_frames({"interaction": counting(True)}, frames, periods={"interaction": 3})
    np.testing.assert_array_equal(slow.columns["int"], [1, np.nan, np.nan, 4, np.nan, np.nan])
    assert slow.frames.tolist() == [1, 2, 3, 4, 5, 6]
