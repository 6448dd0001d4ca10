"""Alarm event metrics and the trivial references, against hand-computed values."""
import numpy as np
import pytest

from xen_core.eval.events import (ConstantVelocityScorer, beats, clip_events, detection_curve, event_metrics,
                                  reference_threshold, time_since_start)
from xen_core.inputs.frame import Frame
from xen_core.scores.io import ClipLabels, ClipScores


def clip(values, anomaly=None, fps=10.0):
    f = np.arange(1, len(values) + 1)
    lab = np.zeros(len(values), int)
    if anomaly is not None:
        lab[anomaly[0] - 1:anomaly[1]] = 1
    return ClipScores(f, {"s": np.array(values, float)}), ClipLabels(f, lab)


def test_clip_events_by_hand():
    sc, lab = clip([0, 0, 2, 0, 0, 0, 0, 3, 3, 0], anomaly=(7, 10))
    e = clip_events("c", sc.columns["s"], sc.frames, lab, 1.0, 10.0, clip_window_s=0.3)
    assert e.crash and e.detected
    assert e.time_to_alarm == pytest.approx(0.1)  # anomaly from frame 7, first alarm at or after it: frame 8
    assert e.onsets == 2  # frame 3, and frames 8-9
    assert e.duration_s == pytest.approx(1.0)
    assert e.clip_score == 3.0  # max over frames 8-10
    sc, lab = clip([2, 2, 0, np.nan, 2], None)
    e = clip_events("n", sc.columns["s"], sc.frames, lab, 1.0, 10.0)
    assert not e.crash and not e.detected and e.onsets == 2  # on at the first frame counts; NaN is no alarm


def test_event_metrics_and_clip_auc():
    data = {"a": clip([0] * 8 + [5, 5], (9, 10)), "b": clip([0] * 10, (9, 10)),
            "n1": clip([0, 4, 0, 0, 0, 0, 0, 0, 0, 1]), "n2": clip([0] * 10)}
    scores = {k: v[0] for k, v in data.items()}
    labels = {k: v[1] for k, v in data.items()}
    m = event_metrics(scores, labels, "s", 2.0, 10.0)
    assert m["crashes_detected"] == 1 and m["detected_clips"] == ["a"]
    assert m["normal_clips_alarmed"] == 1 and m["false_alarms"] == 1
    assert m["normal_hours"] == pytest.approx(2.0 / 3600)
    assert m["false_alarms_per_hour"] == pytest.approx(1800.0)
    # clip scores over the last second (all 10 frames here): a 5, b 0, n1 4, n2 0 -> pairs (a,b)x(n1,n2):
    # a>n1, a>n2, b<n1, b=n2 (tie 0.5) -> 2.5 / 4
    assert m["clip_auc"] == pytest.approx(2.5 / 4)
    curve = detection_curve(scores, labels, "s", 10.0)
    assert curve["detection_rate"][-1] == 0.0 and curve["false_alarms_per_hour"][-1] == 0.0
    assert max(curve["detection_rate"]) == 1.0  # below the lowest score everything alarms, b included


def test_time_reference_is_blind_at_clip_level():
    """A clock wins frame AUC on clips that end in their anomaly, but scores every clip alike."""
    data = {f"c{i}": clip(list(range(10)), (9, 10) if i < 2 else None) for i in range(4)}
    scores = {k: ClipScores(v[0].frames, {"time": time_since_start(v[0], 10.0)}) for k, v in data.items()}
    labels = {k: v[1] for k, v in data.items()}
    np.testing.assert_allclose(scores["c0"].columns["time"], np.arange(10) / 10.0)
    tau = reference_threshold(scores, labels, "time", 0.95)
    assert tau == pytest.approx(np.quantile(np.r_[np.arange(10), np.arange(10)] / 10.0, 0.95))
    for t in (tau, 0.85):
        m = event_metrics(scores, labels, "time", t, 10.0)
        assert m["clip_auc"] == 0.5
        assert m["normal_clips_alarmed"] == m["crashes_detected"] == (2 if t < 0.9 else 0)


def test_constant_velocity_reference_by_hand():
    cv = ConstantVelocityScorer.from_checkpoint(None)
    cv.reset()
    boxes = [{1: [0.1, 0.5, 0.1, 0.2]}, {1: [0.2, 0.5, 0.1, 0.2]}, {1: [0.3, 0.5, 0.1, 0.2], 2: [0.5, 0.5, 0.1, 0.1]},
             {1: [0.5, 0.5, 0.1, 0.2], 2: [0.5, 0.5, 0.1, 0.1]}]
    out = [cv.update(Frame(i / 10, None, b, i))["cv_box"] for i, b in enumerate(boxes)]
    assert out[0] is None and out[1] is None
    assert out[2] == pytest.approx(0.0)  # track 1 moves at constant velocity
    assert out[3] == pytest.approx(0.1 / (4 * 0.2))  # predicted cx 0.4, got 0.5; track 2 has one box before
    # prefix invariance: a reset replays the same values
    cv.reset()
    assert [cv.update(Frame(i / 10, None, b, i))["cv_box"] for i, b in enumerate(boxes)] == out


def test_beats():
    assert beats({"auc": 0.8}, [{"auc": 0.7}, {"auc": 0.75}], "auc") is True
    assert beats({"auc": 0.8}, [{"auc": 0.9}], "auc") is False
    assert beats({"auc": 0.8}, [{"auc": float("nan")}], "auc") is None


def test_detection_curve_equals_event_metrics_at_every_threshold():
    """The all-τ-at-once curve is :func:`event_metrics` at each τ (random clips, NaN gaps, unlabelled frames)."""
    rng = np.random.default_rng(3)
    scores, labels = {}, {}
    for i in range(7):
        n = int(rng.integers(5, 40))
        s = rng.normal(size=n)
        s[rng.random(n) < 0.1] = np.nan
        frames = np.arange(1, n + 1) * 2  # every other source frame, as at 20 fps -> 10 Hz
        lab = np.zeros(n + 1, int)
        if i < 3:
            lab[n - 3:] = 1
        scores[f"c{i}"] = ClipScores(frames, {"s": s})
        labels[f"c{i}"] = ClipLabels(np.arange(1, 2 * n, 2) + 1, lab[:n])
    fps = {c: 20.0 for c in scores}
    curve = detection_curve(scores, labels, "s", fps, n=50)
    assert len(curve["threshold"]) > 10
    for tau, d, fa in zip(curve["threshold"], curve["detection_rate"], curve["false_alarms_per_hour"]):
        m = event_metrics(scores, labels, "s", tau, fps)
        assert d == pytest.approx(m["crashes_detected"] / m["n_crash"])
        assert fa == pytest.approx(m["false_alarms_per_hour"])
