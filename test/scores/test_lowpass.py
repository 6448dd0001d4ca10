import numpy as np
import pytest
from scipy import signal

from xen_core.errors import XenError
from xen_core.scores.lowpass import ButterworthLowPass, smooth_clip


@pytest.mark.parametrize("model_rate_hz", [10.0, 30.0])
def test_matches_scipy_lfilter_whole_sequence(model_rate_hz, rng):
    x = rng.normal(size=500).cumsum()
    b, a = signal.butter(2, 0.2, btype="low", fs=model_rate_hz)
    ref = signal.lfilter(b, a, x)  # zero initial state
    got = ButterworthLowPass(model_rate_hz=model_rate_hz).filter_sequence(x)
    np.testing.assert_allclose(got, ref, atol=1e-9, rtol=0)


def test_coefficients_are_second_order_butterworth_at_0p2hz():
    lp = ButterworthLowPass(model_rate_hz=10.0)
    assert len(lp.b) == 3 and len(lp.a) == 3
    w, h = signal.freqz(lp.b, lp.a, worN=[0.2], fs=10.0)
    assert abs(abs(h[0]) - 1 / np.sqrt(2)) < 1e-9  # -3 dB at the cut-off
    assert abs(lp.b.sum() / lp.a.sum() - 1) < 1e-12  # unit DC gain


@pytest.mark.parametrize("model_rate_hz", [10.0, 30.0])
def test_steady_start_matches_scipy_lfilter_with_zi(model_rate_hz, rng):
    x = 3.0 + rng.normal(size=300).cumsum() * 0.1
    b, a = signal.butter(2, 0.2, btype="low", fs=model_rate_hz)
    ref, _ = signal.lfilter(b, a, x, zi=signal.lfilter_zi(b, a) * x[0])
    got = ButterworthLowPass(model_rate_hz=model_rate_hz, start="steady").filter_sequence(x)
    np.testing.assert_allclose(got, ref, atol=1e-9, rtol=0)


def test_steady_start_of_a_constant_is_the_constant():
    # Hand-computed: the steady state of a unit-DC-gain filter holds a constant input exactly.
    got = ButterworthLowPass(start="steady").filter_sequence([2.5] * 30)
    np.testing.assert_allclose(got, 2.5, atol=1e-12)
    zero = ButterworthLowPass().filter_sequence([2.5] * 30)
    assert zero[0] < 0.1 and zero[:10].max() < 1.5  # the zero start needs seconds to rise


@pytest.mark.parametrize("start", ["zero", "steady"])
def test_causal_prefix_unchanged_when_frames_appended(rng, start):
    x = rng.normal(size=200) + 1.0
    full = ButterworthLowPass(start=start).filter_sequence(x)
    prefix = ButterworthLowPass(start=start).filter_sequence(x[:73])
    np.testing.assert_array_equal(prefix, full[:73])
    np.testing.assert_array_equal(smooth_clip(x[:73], start=start), smooth_clip(x, start=start)[:73])


@pytest.mark.parametrize("start", ["zero", "steady"])
def test_reset_restores_start_state(rng, start):
    lp = ButterworthLowPass(start=start)
    x = rng.normal(size=50)
    first = lp.filter_sequence(x)
    for v in rng.normal(size=10):
        lp.update(v)
    lp.reset()
    np.testing.assert_array_equal([lp.update(v) for v in x], first)


def test_smooth_clip_skips_nan_without_advancing():
    x = np.array([np.nan, 1.0, 2.0, np.nan, 3.0])
    got = smooth_clip(x)
    ref = ButterworthLowPass().filter_sequence([1.0, 2.0, 3.0])
    assert np.isnan(got[0]) and np.isnan(got[3])
    np.testing.assert_allclose(got[[1, 2, 4]], ref, atol=1e-12)


def test_smooth_clip_steady_starts_at_first_score():
    got = smooth_clip(np.array([np.nan, 4.0, 4.0, np.nan, 4.0]), start="steady")
    np.testing.assert_allclose(got[[1, 2, 4]], 4.0, atol=1e-12)


def test_fusion_normalizer_uses_the_calibration_start(rng):
    from xen_core.scores.normalizer import ScoreNormalizer
    from xen_core.scores.calibration import Calibration, ExpertCalibration

    x = rng.random(50) + 1.0
    for start in ("zero", "steady"):
        cal = Calibration({"int": ExpertCalibration(1.0, 0.5, 2.0, "nonnegative")}, lowpass_start=start)
        norm = ScoreNormalizer("int", cal, ("int",))
        online = [norm.update(v)[0] for v in x]
        np.testing.assert_allclose(online, smooth_clip(x, start=start), atol=1e-12)


@pytest.mark.parametrize("kw", [{"model_rate_hz": 0}, {"cutoff_hz": 6.0}, {"cutoff_hz": -1}, {"start": "warm"}])
def test_bad_parameters_raise(kw):
    with pytest.raises(XenError):
        ButterworthLowPass(**kw)
