"""Temporal novelty (xen_core.scores.novelty): hand-computed values, prefix invariance, the freeze, and its
place in the calibration and the normaliser."""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.scores.calibration import Calibration, calibrate_clips, clip_smoothed
from xen_core.scores.io import ClipScores
from xen_core.scores.novelty import RunningMedianNovelty, novelty_clip


def test_hand_computed_window_gap_and_min_history():
    f = RunningMedianNovelty(window=4, gap=1, min_history=2)
    xs = [1.0, 3.0, 2.0, None, 10.0, 4.0, 5.0]
    out = [f.update(x) for x in xs]
    # t=0,1: fewer than 2 values at least 1 step old; t=2: median(1, 3) = 2 -> 0
    # t=3: missing; t=4: window t-4..t-1 -> {1, 3, 2} -> 10 - 2 = 8
    # t=5: window 1..4 -> {3, 2, 10} -> 4 - 3 = 1; t=6: window 2..5 -> {2, 10, 4} -> 5 - 4 = 1
    assert out == [None, None, 0.0, None, 8.0, 1.0, 1.0]


def test_against_a_direct_reference_and_prefix_invariance(rng):
    x = rng.standard_normal(80).cumsum()
    x[[5, 17, 40]] = np.nan
    d = novelty_clip(x, model_rate_hz=10.0, window_s=2.0, gap_s=0.5, min_history_s=1.0)
    ref = np.full(len(x), np.nan)
    for t in range(len(x)):
        h = x[max(0, t - 20): max(0, t - 5 + 1)]
        h = h[np.isfinite(h)]
        if len(h) >= 10 and np.isfinite(x[t]):
            ref[t] = x[t] - np.median(h)
    np.testing.assert_allclose(d, ref, equal_nan=True)
    for n in (1, 12, 33, 79):
        np.testing.assert_array_equal(novelty_clip(x[:n], 10.0), d[:n])


def test_a_frozen_value_is_not_its_own_reference():
    f = RunningMedianNovelty(window=10, gap=0, min_history=3)
    for _ in range(3):
        f.update(0.0)
    # an anomaly of +5 for many steps: frozen above 1, the reference stays 0 and the novelty stays 5
    assert [f.update(5.0, freeze_above=1.0) for _ in range(12)] == [5.0] * 12
    g = RunningMedianNovelty(window=10, gap=0, min_history=3)
    for _ in range(3):
        g.update(0.0)
    # not frozen, the anomaly becomes its own reference and fades
    assert [g.update(5.0) for _ in range(12)][-1] == 0.0


def test_bad_settings_are_refused():
    with pytest.raises(XenError, match="gap"):
        RunningMedianNovelty(window=4, gap=4, min_history=1)
    with pytest.raises(XenError):
        Calibration(novelty_columns=("int",), novelty_window_s=0.5, novelty_gap_s=0.5)


def test_calibration_fits_the_novelty_and_round_trips(rng):
    clips = {f"c{k}": ClipScores(np.arange(60), {"x": 5 + k + rng.standard_normal(60)}) for k in range(4)}
    cal = calibrate_clips(clips, support={"x": "real"}, novelty=["x"])
    assert cal.novelty_columns == ("x",)
    # the per-clip offsets (5 + k) cancel: the novelty is centred near 0 with the noise's spread
    assert abs(cal["x"].mean) < 0.3 and cal["x"].std < 2.0
    plain = calibrate_clips(clips, support={"x": "real"})
    assert plain["x"].std > cal["x"].std
    back = Calibration.from_dict(cal.to_dict())
    assert back.to_dict() == cal.to_dict() and back.novelty_settings == cal.novelty_settings
    assert "novelty" not in plain.to_dict()  # a calibration without the novelty writes no novelty key
    np.testing.assert_array_equal(clip_smoothed(clips["c0"].columns["x"], "x", cal),
                                  novelty_clip(clips["c0"].columns["x"], cal.model_rate_hz))


def test_merging_keeps_the_novelty_and_refuses_other_settings():
    a = Calibration(novelty_columns=("int",))
    b = Calibration(novelty_columns=("beh",))
    a.columns["int"] = b.columns["beh"] = calibrate_clips(
        {"c": ClipScores(np.arange(5), {"v": np.arange(5.0)})}, support={"v": "real"})["v"]
    assert a.merged(b).novelty_columns == ("int", "beh")
    c = Calibration(novelty_columns=("beh",), novelty_window_s=3.0)
    c.columns["beh"] = b.columns["beh"]
    with pytest.raises(XenError, match="novelty"):
        a.merged(c)


def test_the_normaliser_steps_the_novelty_and_freezes_above_tau(rng):
    from xen_core.scores.normalizer import ScoreNormalizer

    clips = {f"c{k}": ClipScores(np.arange(60), {"ffp": -25 + rng.standard_normal(60)}) for k in range(3)}
    cal = calibrate_clips(clips, support={"ffp": "real"}, novelty=["ffp"], alpha=0.95)
    n = ScoreNormalizer("ffp", cal, ())
    x = -25 + 0.01 * rng.standard_normal(80)  # below tau until the anomaly
    x[30:] += 50  # a long anomaly: far above tau, frozen, so it does not fade
    sig = [n.update(float(v))[0] for v in x]
    d = clip_smoothed(x, "ffp", cal)  # unfrozen reference
    np.testing.assert_allclose([np.nan if s is None else s for s in sig[:30]], d[:30], equal_nan=True)
    assert min(sig[30:]) > 45 and d[-1] < 45


def test_a_calibration_naming_lowpass_columns_it_lacks_merges_with_any_filter():
    """A baseline's calibration listing int/beh as low-passed (it holds neither) says nothing about the filter."""
    ec = calibrate_clips({"c": ClipScores(np.arange(5), {"v": np.arange(5.0)})}, support={"v": "real"})["v"]
    baseline = Calibration({"fol": ec}, cutoff_hz=1.0, lowpass_columns=("int", "beh"))
    box = Calibration({"int": ec}, cutoff_hz=0.2, lowpass_columns=("int",))
    for m in (baseline.merged(box), box.merged(baseline)):
        assert m.cutoff_hz == 0.2 and set(m.columns) == {"fol", "int"}
    other = Calibration({"beh": ec}, cutoff_hz=1.0, lowpass_columns=("beh",))
    with pytest.raises(XenError, match="cutoff_hz"):
        box.merged(other)
