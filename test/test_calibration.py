import json
import math

import numpy as np
import pytest
from scipy import stats

from xen_core.scores.calibration import Calibration, ExpertCalibration, calibrate_clips, fit_expert
from xen_core.errors import XenError
from xen_core.scores.lowpass import smooth_clip
from xen_core.scores.io import ClipScores


def test_real_support_moments_match_kde_closed_form(rng):
    s = rng.normal(-25.0, 2.0, size=400)  # like -PSNR scores
    cal = fit_expert(s, "real", 0.95)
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
    cal = fit_expert(s, "positive", 0.9)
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


def test_positive_support_clips_zeros_at_floor():
    s = np.array([0.0, 0.0, 1.0, 2.0, 3.0, -0.01])
    cal = fit_expert(s, "positive")
    assert cal.floor == pytest.approx(1e-3 * 2.0)
    assert cal.n == 6 and cal.mean > 0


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
    assert d["alpha"] == 0.95 and set(d["experts"]) == {"ffp", "str"}
    assert d["experts"]["str"]["support"] == "positive"
    back = Calibration.load(path)
    assert back.experts["ffp"].mean == cal.experts["ffp"].mean


@pytest.mark.parametrize("payload", ["{", '{"experts": {"zzz": {}}}', '{"experts": {"ffp": {"mean": 1}}}',
                                     '{"experts": {"ffp": {"mean": 0, "std": 0, "threshold": 1, "support": "real"}}}'])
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
    cal = calibrate_clips(clips)
    pooled = np.concatenate([smooth_clip(c.columns["int"]) for c in clips.values()])
    ref = fit_expert(pooled, "positive")
    assert cal["int"].mean == pytest.approx(ref.mean)
    assert cal["int"].threshold == pytest.approx(ref.threshold)
    raw = fit_expert(np.concatenate([c.columns["ffp"] for c in clips.values()]), "real")
    assert cal["ffp"].mean == pytest.approx(raw.mean)
