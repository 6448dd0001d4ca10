import numpy as np
import pytest
from scipy import signal

from xen_core.errors import XenError
from xen_core.scores.lowpass import ButterworthLowPass, smooth_clip


@pytest.mark.parametrize("fs", [10.0, 30.0])
def test_matches_scipy_lfilter_whole_sequence(fs, rng):
    x = rng.normal(size=500).cumsum()
    b, a = signal.butter(2, 0.2, btype="low", fs=fs)
    ref = signal.lfilter(b, a, x)  # zero initial state
    got = ButterworthLowPass(fs=fs).filter_sequence(x)
    np.testing.assert_allclose(got, ref, atol=1e-9, rtol=0)


def test_coefficients_are_second_order_butterworth_at_0p2hz():
    lp = ButterworthLowPass(fs=10.0)
    assert len(lp.b) == 3 and len(lp.a) == 3
    w, h = signal.freqz(lp.b, lp.a, worN=[0.2], fs=10.0)
    assert abs(abs(h[0]) - 1 / np.sqrt(2)) < 1e-9  # -3 dB at the cut-off
    assert abs(lp.b.sum() / lp.a.sum() - 1) < 1e-12  # unit DC gain


def test_causal_prefix_unchanged_when_frames_appended(rng):
    x = rng.normal(size=200)
    full = ButterworthLowPass().filter_sequence(x)
    prefix = ButterworthLowPass().filter_sequence(x[:73])
    np.testing.assert_array_equal(prefix, full[:73])


def test_reset_restores_zero_state(rng):
    lp = ButterworthLowPass()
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


@pytest.mark.parametrize("kw", [{"fs": 0}, {"cutoff": 6.0}, {"cutoff": -1}])
def test_bad_parameters_raise(kw):
    with pytest.raises(XenError):
        ButterworthLowPass(**kw)
