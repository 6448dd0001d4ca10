import numpy as np
import pytest

from xen_core.scores.calibration import Calibration, ExpertCalibration
from xen_core.errors import XenError
from xen_core.fusion.kalman import KalmanFusion, XenFusion, fuse_clip, parse_columns
from xen_core.scores.lowpass import smooth_clip
from xen_core.scores.io import ClipScores


def reference_kf(zs, n, start):
    """Textbook Kalman filter written out from the paper's equations (independent of filterpy)."""
    A = np.eye(n + 1)
    A[n, :] = 0
    A[n, :n] = 1 / n
    H = np.hstack([np.eye(n), np.zeros((n, 1))])
    Q, P0 = 0.1 * np.eye(n + 1), 0.1 * np.eye(n + 1)
    seen = np.zeros(n, bool)
    x, P, filtering, started, out = np.zeros(n + 1), P0.copy(), False, False, []
    for z in zs:
        z = np.array([np.nan if v is None else v for v in z], float)
        seen |= np.isfinite(z)
        obs = z  # not ready yet or missing: not observed
        m = np.isfinite(obs)
        if not filtering:
            if not m.any() and not started:
                out.append(x.copy())  # nothing scored yet: the prior
                continue
            started = True
            x[:n][m] = obs[m]
            x[n] = x[:n].mean()
            P = P0.copy()
            filtering = start == "immediate" or seen.all()
        else:
            x = A @ x
            P = A @ P @ A.T + Q
            if m.any():
                Hm = H[m]
                S = Hm @ P @ Hm.T + np.eye(m.sum())
                K = P @ Hm.T @ np.linalg.inv(S)
                x = x + K @ (obs[m] - Hm @ x)
                P = (np.eye(n + 1) - K @ Hm) @ P
        out.append(x.copy())
    return np.array(out)


def test_first_steps_by_hand():
    k = KalmanFusion(("ffp", "str"), "all")
    np.testing.assert_allclose(k.update([None, None]), [0.0, 0.0, 0.0])  # nothing scored: the prior, not started
    np.testing.assert_allclose(k.update([None, 1.0]), [0.0, 1.0, 0.5])  # ffp not ready: prior 0, still initialising
    np.testing.assert_allclose(k.update([2.0, 1.0]), [2.0, 1.0, 1.5])  # first frame with all: initialise again
    # Predict: P_xx = 0.1 + 0.1 = 0.2 -> gain 0.2 / 1.2 = 1/6 on each observed state.
    x = k.update([1.0, 1.0])
    assert x[0] == pytest.approx(2 - 1 / 6)
    assert x[1] == pytest.approx(1.0)
    # s is predicted as the mean of the previous states (1.5) and corrected through its covariance 0.05.
    assert x[2] == pytest.approx(1.5 + 0.05 / 1.2 * (1 - 2))


@pytest.mark.parametrize("start", ["all", "immediate"])
@pytest.mark.parametrize("n", [2, 3, 4])
def test_matches_textbook_reference_with_late_starts_and_drops(start, n, rng):
    T = 60
    z = rng.normal(size=(T, n)).astype(object)
    for j in range(n):  # staggered readiness, as the experts have
        z[: j + 1, j] = None
    drop = rng.random((T, n)) < 0.15
    drop[: n + 1] = False
    z[drop] = None
    k = KalmanFusion(("ffp", "str", "int", "beh")[:n], start)
    got = np.array([k.update(row) for row in z])
    np.testing.assert_allclose(got, reference_kf(z, n, start), atol=1e-10)


def test_immediate_filters_from_frame_two_and_all_waits():
    z = [[None, 1.0], [None, 1.0], [3.0, 1.0], [3.0, 1.0]]
    imm = KalmanFusion(("ffp", "str"), "immediate")
    out = [imm.update(r) for r in z]
    assert imm.filtering
    # immediate: the not-ready ffp is not observed; its prior 0 has variance p0 + 2q = 0.3 at frame 3, so its
    # first score moves it by the gain 0.3 / 1.3 (not observed as a 0 with a shrinking variance before it)
    assert out[1][0] == 0.0
    assert out[2][0] == pytest.approx(3.0 * 0.3 / 1.3)
    allm = KalmanFusion(("ffp", "str"), "all")
    out2 = [allm.update(r) for r in z]
    assert out2[2][0] == 3.0  # re-initialised at the first frame where all experts have a score


def test_missing_score_skips_update_not_zero():
    k = KalmanFusion(("ffp", "str"), "immediate")
    k.update([5.0, 5.0])
    before = k.state
    x = k.update([None, 5.0])  # ffp dropped: no pull towards 0
    assert x[0] == pytest.approx(before[0])


def test_causal_prefix(rng):
    z = rng.normal(size=(40, 4))
    k = KalmanFusion()
    full = np.array([k.update(r) for r in z])
    k2 = KalmanFusion()
    pref = np.array([k2.update(r) for r in z[:17]])
    np.testing.assert_array_equal(pref, full[:17])


def _cal():
    mk = lambda m, s, t, sup: ExpertCalibration(m, s, t, sup)  # noqa: E731
    return Calibration({"ffp": mk(-20, 2, -17, "real"), "str": mk(1, 0.5, 2, "positive"),
                        "int": mk(0.2, 0.1, 0.4, "positive"), "beh": mk(0.05, 0.02, 0.1, "positive")})


def test_xenfusion_lowpasses_int_beh_then_normalises(rng):
    cal = _cal()
    T = 30
    raw = {"ffp": rng.normal(-20, 2, T), "str": rng.random(T) + 0.5, "int": rng.random(T), "beh": rng.random(T) * 0.1}
    raw["ffp"][:4] = np.nan
    raw["str"][:3] = np.nan
    fusion = XenFusion(cal, ("ffp", "str", "int", "beh"), "all")
    out = fuse_clip(fusion, ClipScores(np.arange(T), raw))
    norm = np.column_stack([
        cal["ffp"].normalize(raw["ffp"]), cal["str"].normalize(raw["str"]),
        cal["int"].normalize(smooth_clip(raw["int"])), cal["beh"].normalize(smooth_clip(raw["beh"]))]).astype(object)
    norm[~np.isfinite(norm.astype(float))] = None
    ref = reference_kf(norm, 4, "all")
    np.testing.assert_allclose(out.columns["score"], ref[:, -1], atol=1e-10)
    np.testing.assert_allclose(out.columns["x_int"], ref[:, 2], atol=1e-10)
    tau = np.mean([(-17 + 20) / 2, (2 - 1) / 0.5, (0.4 - 0.2) / 0.1, (0.1 - 0.05) / 0.02])
    assert out.columns["threshold"][0] == pytest.approx(tau)
    np.testing.assert_array_equal(out.columns["alarm"], (out.columns["score"] > tau).astype(int))


def test_parse_columns_variants_and_errors():
    assert parse_columns("SI") == ("ffp", "str", "int")
    assert parse_columns("beh,ffp") == ("ffp", "beh")
    for bad, says in (("", "unknown score column"), ("xyz", "unknown score column"),
                      ("ffp,ffp", "score column listed twice")):
        with pytest.raises(XenError, match=says):
            parse_columns(bad)
    with pytest.raises(XenError):
        XenFusion(Calibration({"ffp": _cal()["ffp"]}), ("ffp", "str"))
    with pytest.raises(XenError):
        KalmanFusion(start="later")
