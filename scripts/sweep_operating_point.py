#!/usr/bin/env python3
"""The trade-off of the fused alarm's settings: low-pass cut-off of int/beh and the fused threshold's α.

For each setting the calibration is re-fitted on the raw scores stored in the shipped checkpoints (normal
driving only, as ``scripts/recalibrate_shipped.py`` does), the fused threshold on the same clips
(``scripts/fit_operating_point.py``), and the raw scores of an evaluation set (``scores.csv`` of ``xen
evaluate``) are fused and measured (:mod:`xen_core.eval.events`), next to the warm-up check (mean normalised
score over the first 3 s against the rest, on the normal clips). Nothing is fitted on the evaluation set: it
only measures each setting.

    PYTHONPATH=. python scripts/sweep_operating_point.py --scores out/eval-mixed/scores.csv \\
        --dataset out/mixed --fps 20 -o out/sweep.md
"""
from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

from fit_operating_point import joined_scores  # noqa: E402

from xen_core.experts import DEFAULT_SUPPORT

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint  # noqa: E402
from xen_core.config import CUTOFFS_HZ  # noqa: E402
from xen_core.eval.datasets import load_clips  # noqa: E402
from xen_core.eval.events import event_metrics  # noqa: E402
from xen_core.experts import fused_experts  # noqa: E402
from xen_core.fusion.kalman import VARIANTS, XenFusion, fit_fused_threshold, fuse_clip  # noqa: E402
from xen_core.scores.calibration import Calibration, calibrate_clips  # noqa: E402
from xen_core.scores.io import read_scores_csv  # noqa: E402
from xen_core.scores.io import scores_from_meta  # noqa: E402


def warmup(fused, labels, columns, fps, first_s=3.0) -> dict[str, float]:
    """Pooled over the normal clips: mean normalised score over the first ``first_s`` s minus the mean over the
    rest, per column (the ramp a zero-state filter or a warm-up bias gives; the target is |Δ| <= 0.5σ,
    docs/evaluation.md)."""
    out = {}
    for e in columns:
        a, b = [], []
        for c, f in fused.items():
            if labels[c].labels.any():
                continue
            z = f.columns[f"z_{e}"]
            t = (f.frames - f.frames[0]) / fps
            a.append(z[t < first_s])
            b.append(z[t >= first_s])
        a, b = np.concatenate(a) if a else np.array([]), np.concatenate(b) if b else np.array([])
        out[e] = float(np.nanmean(a) - np.nanmean(b)) if np.isfinite(a).any() and np.isfinite(b).any() else np.nan
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scores", type=Path, required=True, help="scores.csv of xen evaluate on the evaluation set")
    ap.add_argument("--dataset", type=Path, required=True, help="the evaluation set (clips layout, for the labels)")
    ap.add_argument("--fps", type=float, default=20.0, help="frame rate of the evaluation clips")
    ap.add_argument("--cutoffs-hz", default=",".join(f"{c:g}" for c in CUTOFFS_HZ), help="low-pass cut-offs in Hz")
    ap.add_argument("--alphas", default="0.95,0.99,0.995,0.999", help="confidence levels of the fused threshold")
    ap.add_argument("--variant", default="SIB")
    ap.add_argument("--start", default="immediate")
    ap.add_argument("--weights", type=Path, default=WEIGHTS_DIR)
    ap.add_argument("-o", "--output", type=Path, default=None, help="Markdown table to write")
    args = ap.parse_args(argv)
    columns = VARIANTS[args.variant]
    raw = read_scores_csv(args.scores)
    labels = {c.name: c.labels for c in load_clips(args.dataset, args.fps)}
    calib_clips, _ = joined_scores(args.weights)
    stored = {}
    for spec in fused_experts():
        ck = load_checkpoint(args.weights / spec.checkpoint, spec.name)
        stored[spec.name] = (scores_from_meta(ck.meta["calibration_scores"]), list(spec.columns), ck.calibration)
    rows = ["| cut-off (Hz) | α fused | τ fused | τ paper | crashes detected | normal clips alarmed | "
            "clip AUC | time to alarm (s) | warm-up Δz, first 3 s - rest (" + ", ".join(columns) + ") |",
            "|---|---|---|---|---|---|---|---|---|"]
    for cutoff_hz, alpha in itertools.product([float(c) for c in args.cutoffs_hz.split(",")],
                                           [float(a) for a in args.alphas.split(",")]):
        cal = Calibration()
        for name, (sc, cols, old) in stored.items():
            cal = cal.merged(calibrate_clips(sc, support=DEFAULT_SUPPORT, alpha=old.alpha,
                                             model_rate_hz=old.model_rate_hz, columns=cols, cutoff_hz=cutoff_hz,
                                             order=old.lowpass_order, start=old.lowpass_start,
                                             lowpass=old.lowpass_columns))
        paper = XenFusion(cal, columns, args.start)
        tau = fit_fused_threshold(paper, calib_clips, alpha)
        fusion = XenFusion(cal, columns, args.start, tau)
        fused = {c: fuse_clip(fusion, s, normalized=True) for c, s in raw.items()}
        m = event_metrics(fused, labels, "score", tau, args.fps)
        w = warmup(fused, labels, columns, args.fps)
        tta = m["time_to_alarm_s"]["median"]
        rows.append(f"| {cutoff_hz:g} | {alpha:g} | {tau:.3f} | {paper.threshold:.3f} | {m['crashes_detected']}/"
                    f"{m['n_crash']} | {m['normal_clips_alarmed']}/{m['n_normal']} | {m['clip_auc']:.3f} | "
                    f"{'-' if tta is None else f'{tta:.2f}'} | " + ", ".join(f"{w[e]:+.2f}" for e in columns) + " |")
        print(rows[-1], flush=True)
    text = "\n".join(rows) + "\n"
    if args.output:
        args.output.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
