#!/usr/bin/env python3
"""Fit the fused alarm's operating point (``xen_core/weights/operating_point.json``) on normal driving.

For each Xen variant (S, SI, SIB) the fused score is computed on the normal calibration clips that every
expert of the variant has raw scores for (the scores stored in the shipped checkpoints' meta,
``calibration_scores``: the scene expert's training clips, and the track front-end's boxes of the same clips
for the box experts), and τ is the upper ``alpha``-quantile of its KDE
(:func:`xen_core.fusion.kalman.fit_fused_threshold`). No DAD clip and no clip of the mixed evaluation set is
used. Run after every recalibration of a fused expert::

    PYTHONPATH=. python scripts/fit_operating_point.py --alpha 0.995
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint  # noqa: E402
from xen_core.experts import expert_of_column, fused_experts  # noqa: E402
from xen_core.fusion.kalman import VARIANTS, XenFusion, fit_fused_threshold  # noqa: E402
from xen_core.fusion.operating_point import DEFAULT_PATH, OperatingPoint, key, normalization_of  # noqa: E402
from xen_core.scores.calibration import Calibration  # noqa: E402
from xen_core.scores.io import ClipScores  # noqa: E402
from xen_core.scores.io import scores_from_meta  # noqa: E402


def clip_key(name: str) -> str:
    return name[:-len(".tracks")] if name.endswith(".tracks") else name


def joined_scores(weights: Path) -> tuple[dict[str, ClipScores], Calibration]:
    """Raw scores of every fused expert on the clips they share, and the merged calibration."""
    per: dict[str, dict[str, ClipScores]] = {}
    cal = Calibration()
    for spec in fused_experts():
        ck = load_checkpoint(weights / spec.checkpoint, spec.name)
        if "calibration_scores" not in ck.meta:
            raise SystemExit(f"error: {spec.checkpoint} has no calibration_scores; run scripts/recalibrate_shipped.py")
        per[spec.name] = {clip_key(k): v for k, v in scores_from_meta(ck.meta["calibration_scores"]).items()}
        cal = cal.merged(ck.calibration)
    shared = sorted(set.intersection(*(set(v) for v in per.values())))
    out = {}
    for c in shared:
        # the model-rate frames every expert scored (a video's grid and its tracks' grid may differ at the end)
        frames = per[fused_experts()[0].name][c].frames
        for spec in fused_experts():
            frames = np.intersect1d(frames, per[spec.name][c].frames)
        cols = {}
        for spec in fused_experts():
            s = per[spec.name][c]
            idx = np.searchsorted(s.frames, frames)
            cols.update({k: v[idx] for k, v in s.columns.items()})
        out[c] = ClipScores(frames, cols)
    return out, cal


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--alpha", type=float, default=0.995, help="confidence level of the fused thresholds")
    ap.add_argument("--start", default="immediate", choices=("immediate", "all"), help="Kalman start mode")
    ap.add_argument("--weights", type=Path, default=WEIGHTS_DIR, help="folder of the checkpoints")
    ap.add_argument("-o", "--output", type=Path, default=DEFAULT_PATH)
    args = ap.parse_args(argv)
    clips, cal = joined_scores(args.weights)
    if not clips:
        raise SystemExit("error: the fused experts share no calibration clip")
    thresholds, frames = {}, {}
    for v, columns in VARIANTS.items():
        fusion = XenFusion(cal, columns, args.start)
        tau = fit_fused_threshold(fusion, clips, args.alpha)
        thresholds[key(columns)] = tau
        frames[key(columns)] = int(sum(len(c) for c in clips.values()))
        print(f"Xen-{v}: tau = {tau:.4f} (paper rule {fusion.threshold:.4f}) on {frames[key(columns)]} frames of "
              f"{len(clips)} clips")
    columns = sorted({e for ex in VARIANTS.values() for e in ex}, key=lambda e: VARIANTS["SIB"].index(e))
    op = OperatingPoint(args.alpha, args.start, thresholds, normalization_of(cal, columns),
                        {"clips": sorted(clips), "frames": frames,
                         "checkpoints": {e: expert_of_column(e).checkpoint for e in columns},
                         "command": "python scripts/fit_operating_point.py " + " ".join(argv or sys.argv[1:])})
    op.save(args.output)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
