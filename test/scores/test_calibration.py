import json
import math

import numpy as np
import pytest
from scipy import stats

from xen_core.experts import DEFAULT_SUPPORT
from xen_core.scores.calibration import (Calibration, ExpertCalibration, calibrate_clips,
                                        fit_expert, fitted_smoothed, fraction_above)
from xen_core.errors import XenError
from xen_core.scores.lowpass import smooth_clip
from xen_core.scores.io import ClipScores


def test_real_support_moments_match_kde_closed_form(rng):
    s = rng.normal(-25.0, 2.0, size=400)  # like -PSNR scores
    cal = fit_expert(s, "real", 0.95, "kde")
    kde = stats.gaussian_kde(s)
    h2 = kde.covariance[0, 0]
    # A Gaussian KDE's mean is the sample mean; its variance is the sample variance plus h^2.
    assert cal.mean == pytest.approx(s.mean(), abs=1e-6)
    assert cal.std == pytest.approx(math.sqrt(s.var() + h2), rel=1e-5)
    assert cal.bandwidth == pytest.approx(math.sqrt(h2))
    # The threshold is the alpha-quantile of the KDE.
    assert kde.integrate_box_1d(-np.inf, cal.threshold) == pytest.approx(0.95, abs=1e-4)
    assert cal.support == "real" and cal.floor is None


def test_positive_support_uses_log_transform(rng):
    s = rng.lognormal(0.5, 0.4, size=300)
    cal = fit_expert(s, "positive", 0.9, "kde")
    u = np.log(s)
    kde = stats.gaussian_kde(u)
    h2 = kde.covariance[0, 0]
    # Each log-space kernel maps to a log-normal with mean exp(u_i + h^2/2).
    mean = np.mean(np.exp(u)) * math.exp(h2 / 2)
    second = np.mean(np.exp(2 * u)) * math.exp(2 * h2)
    assert cal.mean == pytest.approx(mean, rel=1e-5)
    assert cal.std == pytest.approx(math.sqrt(second - mean**2), rel=1e-4)
    assert kde.integrate_box_1d(-np.inf, math.log(cal.threshold)) == pytest.approx(0.9, abs=1e-4)
    assert cal.threshold > 0


def test_mixture_point_mass_and_log_kde_hand_computed(rng):
    # Known mixture: exactly 30 % zeros (and a few low-pass undershoots below 0, also the point mass)
    # plus a log-normal part.
    pos = rng.lognormal(0.5, 0.4, size=7000)
    s = np.concatenate([np.zeros(2900), -1e-4 * np.ones(100), pos])
    cal = fit_expert(s, "positive", 0.95, "kde")
    assert cal.p_zero == pytest.approx(3000 / 10000)  # hand-computed P(0)
    assert cal.n == 10000 and cal.floor is None
    u = np.log(pos)
    kde = stats.gaussian_kde(u)
    h2 = kde.covariance[0, 0]
    # Mixture moments: (1 - p0) times the log-normal kernels' moments.
    m1 = 0.7 * np.mean(np.exp(u)) * math.exp(h2 / 2)
    m2 = 0.7 * np.mean(np.exp(2 * u)) * math.exp(2 * h2)
    assert cal.mean == pytest.approx(m1, rel=1e-4)
    assert cal.std == pytest.approx(math.sqrt(m2 - m1**2), rel=1e-3)
    # The mixture's CDF at tau is alpha: P(0) + (1 - P(0)) F_+(tau).
    assert 0.3 + 0.7 * kde.integrate_box_1d(-np.inf, math.log(cal.threshold)) == pytest.approx(0.95, abs=1e-4)
    # ... which is close to the true mixture quantile (scipy) and to the empirical one (numpy).
    true_q = stats.lognorm(s=0.4, scale=math.exp(0.5)).ppf((0.95 - 0.3) / 0.7)
    assert cal.threshold == pytest.approx(true_q, rel=0.03)
    assert cal.threshold == pytest.approx(np.quantile(s, 0.95), rel=0.03)
    assert abs(np.mean(s > cal.threshold) - 0.05) < 0.01


def test_mixture_reflected_kde_nonnegative(rng):
    pos = np.abs(rng.normal(0.0, 2.0, size=4000))  # half-normal: density maximal at the boundary 0
    s = np.concatenate([np.zeros(1000), pos])
    cal = fit_expert(s, "nonnegative", 0.9, "kde")
    assert cal.p_zero == pytest.approx(0.2)
    kde = stats.gaussian_kde(pos)
    # Reflected at 0: F_+(t) = int_0^t k(s) + k(-s) ds = K(t) - K(-t).
    assert 0.2 + 0.8 * kde.integrate_box_1d(-cal.threshold, cal.threshold) == pytest.approx(0.9, abs=1e-3)
    true_q = stats.halfnorm(scale=2.0).ppf((0.9 - 0.2) / 0.8)
    assert cal.threshold == pytest.approx(true_q, rel=0.03)
    assert abs(np.mean(s > cal.threshold) - 0.1) < 0.01
    # Moments of the mixture against the sample ones (the kernel adds ~h^2 to the variance).
    assert cal.mean == pytest.approx(s.mean(), rel=0.02)
    assert cal.std == pytest.approx(math.sqrt(s.var() + 0.8 * kde.covariance[0, 0]), rel=0.02)


def test_mixture_threshold_is_zero_when_alpha_below_p_zero(rng):
    s = np.concatenate([np.zeros(96), rng.random(4) + 0.5])
    cal = fit_expert(s, "nonnegative", 0.95)
    assert cal.p_zero == pytest.approx(0.96) and cal.threshold == 0.0
    assert cal.mean == pytest.approx(0.04 * np.mean(s[s > 0]), rel=0.05)


def test_zero_spike_no_longer_inflates_the_threshold(rng):
    # 21 % exact zeros (a shape real scores have): a floor + log would put the threshold far above the 95th
    # percentile; the mixture keeps 5 % above it.
    s = np.concatenate([np.zeros(2100), rng.gamma(4.0, 0.6, size=7900)])
    for support in ("positive", "nonnegative"):
        for method in ("kde", "empirical"):
            cal = fit_expert(s, support, threshold_method=method)
            assert abs(np.mean(s > cal.threshold) - 0.05) < 0.01, (support, method)


def test_empirical_threshold_is_the_mixture_quantile(rng):
    pos = rng.gamma(4.0, 0.6, size=790)
    s = np.concatenate([np.zeros(210), pos])
    cal = fit_expert(s, "nonnegative", 0.95)  # default: empirical
    assert cal.threshold_method == "empirical"
    # Hand-computed: P(0) = 0.21, then the (0.95 - 0.21) / 0.79 quantile of the positive scores (numpy).
    assert cal.threshold == pytest.approx(np.quantile(pos, (0.95 - 0.21) / 0.79))
    assert cal.threshold == pytest.approx(np.quantile(s, 0.95), rel=0.02)
    # Mean and std still come from the KDE mixture.
    assert cal.mean == pytest.approx(fit_expert(s, "nonnegative", 0.95, "kde").mean)
    real = rng.normal(size=500)
    assert fit_expert(real, "real").threshold == pytest.approx(np.quantile(real, 0.95))


def test_short_tailed_small_sample_kde_threshold_overshoots(rng):
    # 87 frames of a short-tailed score (like FOL on solidWhiteRight): the KDE tail passes the sample
    # maximum, so its quantile leaves too few frames above; the empirical one keeps 5 % +- 1 pp.
    s = rng.uniform(0.004, 0.0065, size=87)
    kde = fit_expert(s, "positive", 0.95, "kde")
    emp = fit_expert(s, "positive", 0.95, "empirical")
    assert np.mean(s > kde.threshold) < 0.04
    assert abs(np.mean(s > emp.threshold) - 0.05) <= 0.01
    with pytest.raises(XenError):
        fit_expert(s, "positive", 0.95, "median")


def test_legacy_floor_calibration_still_loads():
    d = {"mean": 1.0, "std": 0.5, "threshold": 2.0, "support": "positive", "floor": 1e-3}
    cal = ExpertCalibration.from_dict(d)
    assert cal.floor == 1e-3 and cal.p_zero is None


def test_normalisation_and_ensemble_threshold():
    a = ExpertCalibration(mean=1.0, std=2.0, threshold=5.0, support="real")
    b = ExpertCalibration(mean=0.0, std=1.0, threshold=1.0, support="positive")
    assert a.normalize(3.0) == 1.0
    assert a.normalized_threshold == 2.0
    cal = Calibration({"ffp": a, "str": b})
    assert cal.ensemble_threshold(("ffp", "str")) == 1.5


def test_json_roundtrip(tmp_path, rng):
    cal = Calibration({"ffp": fit_expert(rng.normal(size=50)), "str": fit_expert(rng.random(50) + 0.1, "positive")})
    path = tmp_path / "cal.json"
    cal.save(path)
    d = json.loads(path.read_text())
    assert d["alpha"] == 0.95 and set(d["columns"]) == {"ffp", "str"}
    assert d["columns"]["str"]["support"] == "positive"
    back = Calibration.load(path)
    assert back.columns["ffp"].mean == cal.columns["ffp"].mean


def test_a_file_with_the_older_key_names_loads_to_the_same_calibration(rng):
    """Older files named the score columns ``experts`` (top level, low-pass and novelty blocks): they load
    through :func:`xen_core.config.current_keys` to what the current names give; writers write ``columns`` only."""
    cal = Calibration({"int": fit_expert(rng.random(80) + 0.1, "nonnegative"), "ffp": fit_expert(rng.normal(size=50))},
                      cutoff_hz=1.0, lowpass_start="steady", lowpass_columns=("int",), novelty_columns=("int",))
    new = cal.to_dict()
    assert "experts" not in new and "experts" not in new["lowpass"] and "experts" not in new["novelty"]
    old = {("experts" if k == "columns" else k): v for k, v in new.items()}
    for block in ("lowpass", "novelty"):
        old[block] = {("experts" if k == "columns" else k): v for k, v in new[block].items()}
    assert "columns" not in json.dumps(old)
    assert Calibration.from_dict(old) == Calibration.from_dict(new)
    assert Calibration.from_dict(new) == Calibration.from_dict(json.loads(json.dumps(old)))
    assert Calibration.from_dict(old).to_dict() == new


@pytest.mark.parametrize("payload", ["{", '{"columns": {"zzz": {}}}', '{"columns": {"ffp": {"mean": 1}}}',
                                     '{"columns": {"ffp": {"mean": 0, "std": 0, "threshold": 1, "support": "real"}}}'])
def test_bad_calibration_files_raise(tmp_path, payload):
    p = tmp_path / "c.json"
    p.write_text(payload)
    with pytest.raises(XenError):
        Calibration.load(p)


def test_missing_file_and_degenerate_scores_raise(tmp_path):
    with pytest.raises(XenError):
        Calibration.load(tmp_path / "nope.json")
    with pytest.raises(XenError):
        fit_expert(np.ones(10))
    with pytest.raises(XenError):
        fit_expert(np.zeros(10), "positive")


def test_calibrate_clips_lowpasses_int_per_clip(rng):
    clips = {f"c{i}": ClipScores(np.arange(40), {"int": rng.random(40), "ffp": rng.normal(size=40)})
             for i in range(3)}
    cal = calibrate_clips(clips, support=DEFAULT_SUPPORT, lowpass=("int", "beh"))
    pooled = np.concatenate([smooth_clip(c.columns["int"]) for c in clips.values()])
    ref = fit_expert(pooled, DEFAULT_SUPPORT["int"])
    assert cal["int"].mean == pytest.approx(ref.mean)
    assert cal["int"].threshold == pytest.approx(ref.threshold)
    raw = fit_expert(np.concatenate([c.columns["ffp"] for c in clips.values()]), "real")
    assert cal["ffp"].mean == pytest.approx(raw.mean)
    # the low-passed columns are the caller's (the registry's), recorded in the calibration and its JSON
    assert cal.lowpass_columns == ("int",)
    assert Calibration.from_dict(cal.to_dict()).lowpass_columns == ("int",)
    unfiltered = calibrate_clips(clips, support=DEFAULT_SUPPORT)
    assert unfiltered.lowpass_columns == ()
    assert unfiltered["int"].mean == pytest.approx(fit_expert(np.concatenate([c.columns["int"] for c in clips.values()]),
                                                              DEFAULT_SUPPORT["int"]).mean)
    # fraction_above / fitted_smoothed rebuild the fitted smoothed score from the calibration alone
    assert np.array_equal(fitted_smoothed(clips, "int", cal), pooled[np.isfinite(pooled)])
    assert fraction_above(clips, cal)["int"] == pytest.approx(np.mean(pooled > cal["int"].threshold))


def test_calibration_json_model_rate_under_its_one_name_and_the_old_key_still_read():
    e = {"mean": 0.0, "std": 1.0, "threshold": 1.0, "support": "real"}
    d = Calibration({"ffp": ExpertCalibration.from_dict(e)}, model_rate_hz=20.0).to_dict()
    assert list(d)[:2] == ["alpha", "model_rate_hz"] and d["model_rate_hz"] == 20.0 and "fs" not in d
    old = {"alpha": 0.9, "fs": 20.0, "experts": {"ffp": e}}  # a calibration file written before the rename
    assert Calibration.from_dict(old).model_rate_hz == 20.0
    assert Calibration.from_dict(old).to_dict() == {**d, "alpha": 0.9}


def test_calibration_known_columns_and_unknown_support(rng):
    d = {"columns": {"xyz": {"mean": 0.0, "std": 1.0, "threshold": 1.0, "support": "real"}}}
    assert set(Calibration.from_dict(d).columns) == {"xyz"}
    with pytest.raises(XenError, match="unknown score.*xyz.*expected any of ffp,str"):
        Calibration.from_dict(d, known=["ffp", "str"])
    with pytest.raises(XenError, match="'xyz' has no KDE support"):
        calibrate_clips({"c": ClipScores(np.arange(5), {"xyz": rng.random(5)})}, support=DEFAULT_SUPPORT)


def test_calibrate_clips_steady_start_is_stored_and_used(rng, tmp_path):
    clips = {f"c{i}": ClipScores(np.arange(40), {"beh": rng.random(40) + 1.0}) for i in range(3)}
    cal = calibrate_clips(clips, support=DEFAULT_SUPPORT, start="steady", lowpass=("beh",))
    pooled = np.concatenate([smooth_clip(c.columns["beh"], start="steady") for c in clips.values()])
    assert cal["beh"].mean == pytest.approx(fit_expert(pooled, DEFAULT_SUPPORT["beh"]).mean)
    assert cal["beh"].mean != pytest.approx(calibrate_clips(clips, support=DEFAULT_SUPPORT, lowpass=("beh",))["beh"].mean)
    cal.save(tmp_path / "c.json")
    back = Calibration.load(tmp_path / "c.json")
    assert back.lowpass_start == "steady"
    assert json.loads((tmp_path / "c.json").read_text())["lowpass"]["start"] == "steady"
    with pytest.raises(XenError):
        back.merged(calibrate_clips(clips, support=DEFAULT_SUPPORT, lowpass=("beh",)))  # zero vs steady low-pass: not one filter
    with pytest.raises(XenError):
        calibrate_clips(clips, support=DEFAULT_SUPPORT, start="warm")


def test_merge_checks_the_lowpass_only_between_lowpassed_sides():
    """A scene calibration (no low-passed column, the trainer's default cut-off) merges with box calibrations of
    another cut-off and the merged filter is theirs; two low-passed sides must agree; the rates always must."""
    e = ExpertCalibration(0.0, 1.0, 2.0, "real", 0.95, 100, 0.1, None)
    scene = Calibration({"ffp": e, "str": e}, cutoff_hz=0.2)
    box = Calibration({"int": e}, cutoff_hz=1.0, lowpass_start="steady", lowpass_columns=("int",))
    for m in (scene.merged(box), box.merged(scene)):
        assert set(m.columns) == {"ffp", "str", "int"}
        assert (m.cutoff_hz, m.lowpass_start, m.lowpass_columns) == (1.0, "steady", ("int",))
    with pytest.raises(XenError, match="cutoff_hz"):
        box.merged(Calibration({"beh": e}, cutoff_hz=0.2, lowpass_columns=("beh",)))
    with pytest.raises(XenError, match="model_rate_hz"):
        scene.merged(Calibration({"int": e}, model_rate_hz=20.0, lowpass_columns=("int",)))
