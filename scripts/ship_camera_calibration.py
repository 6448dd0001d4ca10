#!/usr/bin/env python3
"""Ship the calibration of the alarm's experts and the fused operating point, fitted on the camera benchmark.

The camera benchmark (``scripts/camera_benchmark.py``) measures a *recipe* by leaving one camera out: the
box experts' calibration (temporal novelty, KDE) fitted on the front-end tracks of normal driving, the
low-pass cut-off chosen by the crashes it detects, and τ set for a false-alarm budget. This script applies the
same recipe to every clip of the benchmark (:func:`xen_core.eval.crossval.fit`) and writes what the fusion
node runs:

* the front-end tracks of the benchmark's normal clips into ``xen_core/data/tracks/camera_set/`` (the
  calibration data, box-only entries of ``meta["calibration_data"]``);
* the new calibration of each box expert of the alarm into its checkpoint (weights unchanged), with the raw
  scores it is fitted on (re-scored here from those tracks, and checked equal to the benchmark's);
* ``xen_core/weights/operating_point.json``: τ of every ensemble at the budget on the same normal clips,
  under the shipped calibrations (the scene expert keeps its own).

    python scripts/camera_benchmark.py -o out/camera
    PYTHONPATH=. python scripts/ship_camera_calibration.py --benchmark out/camera
"""
from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint  # noqa: E402
from xen_core.eval.crossval import CVConfig, Row, budget_threshold, default_rows, fit, row_scores  # noqa: E402
from xen_core.eval.datasets import load_clips  # noqa: E402
from xen_core.eval.recalibrate import recalibrate_checkpoint, score_calibration_data  # noqa: E402
from xen_core.experts import ALARM_COLUMNS, expert_of_column, fused_experts  # noqa: E402
from xen_core.fusion.operating_point import DEFAULT_PATH, OperatingPoint, key, normalization_of  # noqa: E402
from xen_core.scores.calibration import fraction_above  # noqa: E402
from xen_core.scores.io import read_scores_csv, scores_to_meta  # noqa: E402

TRACKS = ROOT / "xen_core" / "data" / "tracks" / "camera_set"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--benchmark", type=Path, required=True, help="the output folder of scripts/camera_benchmark.py")
    ap.add_argument("--budget", type=float, default=CVConfig().budget_per_hour, help="false alarms per hour")
    args = ap.parse_args(argv)
    clips = {c.name: c for c in load_clips(args.benchmark / "set")}
    raw = read_scores_csv(args.benchmark / "scores.csv")
    labels = {c: clips[c].labels for c in raw}
    fps = {c: clips[c].fps for c in raw}
    config = CVConfig(budget_per_hour=args.budget)
    rows = default_rows(set.intersection(*(set(s.columns) for s in raw.values())))
    fitted = fit(raw, labels, fps, list(raw), config, rows)
    print(f"cut-off {fitted.cutoff_hz:g} Hz (training detection per cut-off: {fitted.selection}); "
          f"{len(fitted.normal_clips)} normal clips")

    TRACKS.mkdir(parents=True, exist_ok=True)
    data = []
    for c in fitted.normal_clips:
        shutil.copyfile(args.benchmark / "tracks" / f"{c}.tracks.csv", TRACKS / f"{c}.tracks.csv")
        size = list(_image_size(clips[c].frames))
        data.append({"tracks": f"repo:xen_core/data/tracks/camera_set/{c}.tracks.csv", "image_size": size,
                     "fps": fps[c], "n_frames": len(list(clips[c].frames.glob("*.jpg")))})
    alarm_experts = list(dict.fromkeys(expert_of_column(c).name for c in ALARM_COLUMNS))
    cal = None
    for name in alarm_experts:
        spec = expert_of_column(next(c for c in ALARM_COLUMNS if expert_of_column(c).name == name))
        path = WEIGHTS_DIR / spec.checkpoint
        ck = load_checkpoint(path, name)
        scores = score_calibration_data(ck, data, progress=False)
        by_clip = dict(zip(fitted.normal_clips, scores.values()))
        for c, s in by_clip.items():
            for col in spec.columns:
                np.testing.assert_allclose(s.columns[col], raw[c].columns[col], rtol=1e-5, atol=1e-7,
                                           err_msg=f"{name} {c} {col}: re-scored tracks differ from the benchmark")
        new = recalibrate_checkpoint(ck, scores, lowpass_start=config.lowpass_start, cutoff_hz=fitted.cutoff_hz)
        for col in spec.columns:
            assert np.isclose(new[col].mean, fitted.calibration[col].mean) and \
                np.isclose(new[col].std, fitted.calibration[col].std), col
        ck.calibration = new
        ck.meta.update(calibration_data=data, calibration_scores=scores_to_meta(scores),
                       calibration_frames=int(sum(np.isfinite(s.columns[spec.columns[0]]).sum()
                                                  for s in scores.values())),
                       calibration_fraction_above=fraction_above(scores, new),
                       calibration_recipe=f"camera benchmark normal clips, front-end tracks; cut-off "
                                          f"{fitted.cutoff_hz:g} Hz chosen by the crashes detected; python "
                                          f"{Path(__file__).name}")
        ck.save(path)
        cal = new if cal is None else cal.merged(new)
        print(f"{path.name}: {', '.join(f'{c} mean {new[c].mean:.4g} std {new[c].std:.4g}' for c in spec.columns)}")

    scene = [s for s in fused_experts() if not s.alarm]
    for s in scene:
        cal = load_checkpoint(WEIGHTS_DIR / s.checkpoint, s.name).calibration.merged(cal)
    normal = {c: raw[c] for c in fitted.normal_clips}
    hours = sum((s.frames[-1] - s.frames[0] + 1) / fps[c] for c, s in normal.items()) / 3600.0
    thresholds = {}
    for r in rows:
        if r.kind != "fused":
            continue
        sc = row_scores(Row(r.name, "fused", r.columns), normal, cal, fps)
        thresholds[key(r.columns)] = budget_threshold(list(sc.values()), hours, args.budget)
    op = OperatingPoint(cal.alpha, "immediate", thresholds, normalization_of(cal, list(dict.fromkeys(
        c for r in rows if r.kind == "fused" for c in r.columns))),
        {"rule": f"false-alarm budget: the lowest τ with at most {args.budget:g} alarm onsets per hour on the "
                 "normal clips", "budget_per_hour": args.budget, "clips": fitted.normal_clips,
         "normal_seconds": hours * 3600, "cutoff_hz": fitted.cutoff_hz,
         "command": f"python scripts/camera_benchmark.py -o OUT && python scripts/{Path(__file__).name} "
                    f"--benchmark OUT --budget {args.budget:g}"})
    op.save(DEFAULT_PATH)
    print(f"{DEFAULT_PATH.name}: " + ", ".join(f"{k}: {v:.3f}" for k, v in thresholds.items()))
    return 0


def _image_size(frames: Path) -> tuple[int, int]:
    import cv2

    first = sorted(frames.glob("*.jpg"))[0]
    h, w = cv2.imread(str(first)).shape[:2]
    return w, h


if __name__ == "__main__":
    sys.exit(main())
