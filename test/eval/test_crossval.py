"""Camera-grouped cross-validation (xen_core.eval.crossval): the budget τ, no leak from the held-out camera,
every clip scored once, bootstrap intervals against sklearn's AUC, and the `xen crossval` command."""
from __future__ import annotations

import json

import numpy as np
import pytest
from sklearn.metrics import roc_auc_score

from xen_core.eval.crossval import (CVConfig, Row, bootstrap, budget_threshold, cross_validate, run_folds,
                                    summarise)
from xen_core.scores.io import ClipLabels, ClipScores


def test_budget_threshold_hand_computed():
    normal = [np.array([0.0, 1.0, 3.0, 0.0]), np.array([2.0, 0.0])]
    # no onset allowed: the maximum
    assert budget_threshold(normal, hours=0.05, budget_per_hour=10) == 3.0
    # one onset allowed (0.1 h x 10/h): tau = 2 gives one onset (the 3), tau = 1 gives two (the 3, the 2)
    assert budget_threshold(normal, hours=0.1, budget_per_hour=10) == 2.0
    # NaN never alarms
    assert budget_threshold([np.array([np.nan, 1.0])], 0.01, 10) == 1.0


def _synthetic(rng, n_cam_normal=4, clips_per_cam=3, n_crash=4, rise=3.0, frames=50):
    """Clips of several cameras; column 'a' rises at the end of crash clips, 'b' is noise; each normal camera
    has its own offset on 'a' and 'b' (what a camera does to a score)."""
    raw, labels, cams, fps = {}, {}, {}, {}
    f = np.arange(1, frames + 1)
    for k in range(n_cam_normal):
        off = rng.normal(0, 0.3)
        for j in range(clips_per_cam):
            c = f"n{k}_{j}"
            raw[c] = ClipScores(f.copy(), {"a": 1 + off + 0.2 * rng.standard_normal(frames),
                                           "b": 1 + off + 0.2 * rng.standard_normal(frames)})
            labels[c] = ClipLabels(f.copy(), np.zeros(frames, np.int64))
            cams[c], fps[c] = f"cam{k}", 10.0
    for k in range(n_crash):
        c = f"crash{k}"
        a = 1 + 0.2 * rng.standard_normal(frames)
        a[-5:] += rise
        raw[c] = ClipScores(f.copy(), {"a": a, "b": 1 + 0.2 * rng.standard_normal(frames)})
        lab = np.zeros(frames, np.int64)
        lab[-5:] = 1
        labels[c] = ClipLabels(f.copy(), lab)
        cams[c], fps[c] = f"crashcam{k}", 10.0
    return raw, labels, cams, fps


ROWS = [Row("time", "reference", ()), Row("a", "expert", ("a",)), Row("b", "expert", ("b",))]


def _support(monkeypatch):
    import xen_core.eval.recalibrate as rc

    monkeypatch.setattr(rc, "DEFAULT_SUPPORT", {"a": "real", "b": "real"})


def test_a_separating_column_detects_every_crash_and_noise_does_not(rng, monkeypatch):
    _support(monkeypatch)
    raw, labels, cams, fps = _synthetic(rng)
    res = cross_validate(raw, labels, cams, fps, CVConfig(cutoffs_hz=(1.0,), n_boot=200), headline="a", rows=ROWS)
    a, b = res["rows"]["a"], res["rows"]["b"]
    assert a["crashes_detected"] == 4 and a["clip_auc"]["value"] == 1.0
    assert b["crashes_detected"] <= 1 and b["clip_auc"]["value"] < 0.8
    assert res["rows"]["time"]["clip_auc"]["value"] == 0.5
    lo, hi = a["clip_auc"]["ci"]
    assert lo <= 1.0 <= hi
    assert a["beats_references"] is True


def test_the_held_out_camera_never_fits_its_own_threshold(rng, monkeypatch):
    _support(monkeypatch)
    raw, labels, cams, fps = _synthetic(rng)
    cfg = CVConfig(cutoffs_hz=(1.0,), n_boot=10)
    _, folds = run_folds(raw, labels, cams, fps, cfg, ROWS)
    # blow up the normal clips of cam0: its own fold must not change, every other fold must
    raw2 = {c: ClipScores(s.frames, {k: (v * 100 + 50 if cams[c] == "cam0" else v) for k, v in s.columns.items()})
            for c, s in raw.items()}
    _, folds2 = run_folds(raw2, labels, cams, fps, cfg, ROWS)
    by = {f.camera: f for f in folds}
    by2 = {f.camera: f for f in folds2}
    assert by["cam0"].thresholds == by2["cam0"].thresholds
    for cam in by:
        if cam != "cam0":
            assert by[cam].thresholds["a"] != by2[cam].thresholds["a"]


def test_every_clip_is_scored_once_by_the_fold_of_its_camera(rng, monkeypatch):
    _support(monkeypatch)
    raw, labels, cams, fps = _synthetic(rng)
    margins, folds = run_folds(raw, labels, cams, fps, CVConfig(cutoffs_hz=(1.0,)), ROWS)
    tested = [c for f in folds for c in f.test_clips]
    assert sorted(tested) == sorted(raw) and len(tested) == len(set(tested))
    for f in folds:
        assert {cams[c] for c in f.test_clips} == {f.camera}
    assert set(margins["a"]) == set(raw)


def test_bootstrap_point_and_interval_of_the_clip_auc_match_sklearn(rng, monkeypatch):
    _support(monkeypatch)
    raw, labels, cams, fps = _synthetic(rng, rise=0.5)
    margins, _ = run_folds(raw, labels, cams, fps, CVConfig(cutoffs_hz=(1.0,)), ROWS)
    per = {n: summarise(m, labels, fps) for n, m in margins.items()}
    boot = bootstrap(per, n_boot=300, seed=1, compare_to=["b"])
    clips = list(per["a"])
    y = [int(per["a"][c].crash) for c in clips]
    s = [per["a"][c].clip_score for c in clips]
    assert boot["a"]["clip_auc"]["value"] == pytest.approx(roc_auc_score(y, s))
    lo, hi = boot["a"]["clip_auc"]["ci"]
    assert lo <= boot["a"]["clip_auc"]["value"] <= hi
    # a row against itself is within noise with a zero difference
    same = bootstrap({"a": per["a"], "a2": per["a"]}, n_boot=50, compare_to=["a2"])
    assert same["a"]["vs"]["a2"]["clip_auc_diff"] == 0 and same["a"]["vs"]["a2"]["within_noise"]


def test_one_camera_is_refused(rng):
    from xen_core.errors import XenError

    raw, labels, cams, fps = _synthetic(rng)
    with pytest.raises(XenError, match="at least two cameras"):
        run_folds(raw, labels, {c: "one" for c in cams}, fps, CVConfig(), ROWS)
    with pytest.raises(XenError, match="camera per clip"):
        run_folds(raw, labels, {}, fps, CVConfig(), ROWS)


def test_xen_crossval_writes_the_report(tmp_path, rng):
    """The command on a clips folder (meta.json cameras) and a scores CSV of registry columns."""
    from xen_core.cli import main
    from xen_core.scores.io import write_scores_csv

    raw, labels, cams, fps = _synthetic(rng)
    data = tmp_path / "set"
    for c in raw:
        d = data / c
        d.mkdir(parents=True)
        for i in range(1, 51):
            (d / f"{i:03d}.jpg").write_bytes(b"")
        (d / "labels.csv").write_text("clip,frame,label\n" + "".join(
            f"{c},{f},{int(v)}\n" for f, v in zip(labels[c].frames, labels[c].labels)))
        (d / "meta.json").write_text(json.dumps({"fps": 10.0, "camera": cams[c]}))
    scores = {c: ClipScores(s.frames, {"int": np.abs(s.columns["a"]), "cv_box": np.abs(s.columns["b"])})
              for c, s in raw.items()}
    write_scores_csv(tmp_path / "scores.csv", scores)
    out = tmp_path / "cv"
    assert main(["crossval", "--dataset", str(data), "--scores", str(tmp_path / "scores.csv"), "--boot", "50",
                 "--headline", "int", "--cutoffs-hz", "1", "-o", str(out)]) == 0
    res = json.loads((out / "crossval.json").read_text())
    assert {"time", "cv_box", "int"} <= set(res["rows"])
    assert res["rows"]["int"]["crashes_detected"] >= 3
    md = (out / "crossval.md").read_text()
    assert "| *cv_box* (reference)" in md and "## Folds" in md
    assert (out / "crossval_detection.png").stat().st_size > 0


def test_the_folds_give_the_same_result_when_pickled_to_workers(rng, monkeypatch):
    """The fold work is what ``xen evaluate --workers`` sends to the Ray actors (``map_fn``): with the job, each
    camera and each result pickled as Ray does, the result equals the one made in turn here."""
    import pickle

    _support(monkeypatch)
    raw, labels, cams, fps = _synthetic(rng)
    cfg = CVConfig(cutoffs_hz=(0.5, 1.0), n_boot=50)
    here = cross_validate(raw, labels, cams, fps, cfg, headline="a", rows=ROWS)

    def remote_map(fn, items):
        return [pickle.loads(pickle.dumps(fn(pickle.loads(pickle.dumps(i))))) for i in items]

    there = cross_validate(raw, labels, cams, fps, cfg, headline="a", rows=ROWS,
                           map_fn=lambda fn, items: remote_map(pickle.loads(pickle.dumps(fn)), items))
    assert json.dumps(here, sort_keys=True) == json.dumps(there, sort_keys=True)
