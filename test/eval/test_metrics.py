import numpy as np
import pytest

from xen_core.eval.classify import classify_clip, top_mean
from xen_core.errors import XenError
from xen_core.eval.metrics import best_f1, evaluate, f1_at, minmax, roc_auc
from xen_core.scores.io import ClipLabels, ClipScores

sklearn_metrics = pytest.importorskip("sklearn.metrics", reason="scikit-learn is the test reference")


def paper_example():
    """Sec. 6.1: two videos with labels (0,0,1,1,1)."""
    y = np.array([0, 0, 1, 1, 1])
    scores = {"A": ClipScores(np.arange(5), {"score": np.array([0.3, 0.5, 0.6, 0.7, 0.6])}),
              "B": ClipScores(np.arange(5), {"score": np.array([1.2, 1.0, 1.6, 2.0, 1.8])})}
    labels = {c: ClipLabels(np.arange(5), y) for c in scores}
    return scores, labels


def test_paper_two_video_example():
    scores, labels = paper_example()
    assert evaluate(scores, labels, protocol="realistic")["auc"] == pytest.approx(0.75)
    assert evaluate(scores, labels, protocol="minmax")["auc"] == pytest.approx(1.0)


@pytest.mark.parametrize("seed", range(5))
def test_auc_and_f1_match_sklearn(seed):
    rng = np.random.default_rng(seed)
    y = rng.random(300) < 0.3
    s = np.round(rng.normal(size=300) + y, 1)  # rounding creates ties
    assert roc_auc(y, s) == pytest.approx(sklearn_metrics.roc_auc_score(y, s))
    t = 0.4
    r = f1_at(y, s, t)
    assert r["f1"] == pytest.approx(sklearn_metrics.f1_score(y, s > t))
    assert r["precision"] == pytest.approx(sklearn_metrics.precision_score(y, s > t))
    assert r["recall"] == pytest.approx(sklearn_metrics.recall_score(y, s > t))
    brute = max(sklearn_metrics.f1_score(y, s > c) for c in np.r_[np.unique(s) - 1e-9, s.max()])
    b = best_f1(y, s)
    assert b["f1"] == pytest.approx(brute)
    assert sklearn_metrics.f1_score(y, s > b["threshold"]) == pytest.approx(b["f1"])


def test_minmax_and_edge_cases():
    np.testing.assert_allclose(minmax(np.array([2.0, 4.0, 3.0])), [0, 1, 0.5])
    np.testing.assert_array_equal(minmax(np.array([1.0, 1.0])), [0, 0])
    assert np.isnan(roc_auc(np.zeros(4), np.arange(4)))
    assert f1_at(np.zeros(3), np.zeros(3), 1.0)["f1"] == 0.0


def test_breakdowns_by_category_and_ego():
    rng = np.random.default_rng(1)
    scores, labels = {}, {}
    for i, cat in enumerate(["ST", "ST-N", "VO", "VO-N"]):
        y = (np.arange(20) >= 12).astype(int)
        scores[f"c{i}"] = ClipScores(np.arange(20), {"score": rng.normal(size=20) + y})
        labels[f"c{i}"] = ClipLabels(np.arange(20), y, cat)
    out = evaluate(scores, labels, threshold=0.5)
    assert set(out["by_category"]) == {"ST", "ST-N", "VO", "VO-N"}
    ego = evaluate({k: scores[k] for k in ("c0", "c2")}, {k: labels[k] for k in ("c0", "c2")}, threshold=0.5)
    assert out["by_ego"]["ego"]["auc"] == pytest.approx(ego["auc"])
    assert out["by_ego"]["ego"]["n_frames"] == 40 and out["threshold"] == 0.5


def test_join_fills_unscored_frames_and_rejects_unlabelled():
    scores = {"a": ClipScores(np.arange(4), {"ffp": np.array([np.nan, np.nan, 1.0, 3.0])})}
    labels = {"a": ClipLabels(np.arange(6), np.array([0, 0, 0, 1, 1, 1]))}
    out = evaluate(scores, labels, column="ffp")
    assert out["n_filled"] == 2 and out["n_frames"] == 4
    assert out["auc"] == pytest.approx(1.0)
    with pytest.raises(XenError):
        evaluate({"a": ClipScores(np.arange(8), {"ffp": np.ones(8)})}, labels, column="ffp")
    with pytest.raises(XenError):
        evaluate({"b": scores["a"]}, labels, column="ffp")


def test_classifier_by_hand():
    T = 20
    x = {"x_ffp": np.zeros(T), "x_str": np.zeros(T), "x_int": np.zeros(T), "x_beh": np.zeros(T)}
    x["x_ffp"][:2] = [4.0, 2.0]  # top 10% of 20 frames = 2 values -> m_ffp = 3
    x["x_int"][5] = 5.0  # m_int = (5 + 0) / 2 = 2.5
    r = classify_clip(x)
    assert r["m_ffp"] == 3.0 and r["m_int"] == 2.5 and r["class"] == "ego"
    x["x_beh"][:] = 0.6  # m_beh = 0.6 -> 3 <= 3.1
    assert classify_clip(x)["class"] == "non-ego"
    assert top_mean(np.array([1.0, 5.0, 3.0])) == 5.0
    with pytest.raises(XenError):
        classify_clip({"x_ffp": np.zeros(3)})
