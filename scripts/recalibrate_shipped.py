#!/usr/bin/env python3
"""Re-fit the calibration stored in every shipped checkpoint (``xen_core/weights/*.pt``), without retraining.

For each checkpoint: stream its own scorer over its calibration data (``meta["calibration_data"]``, which
every shipped checkpoint carries; never a ``dad/`` clip), fit the calibration with the current
method of :mod:`xen_core.scores.calibration` (point mass at 0 + KDE, Sec. 5.1), print the fraction of calibration
frames above each threshold, and write the checkpoint back with the new ``calibration`` and, in ``meta``,
``calibration_data``, ``calibration_scores`` (the raw scores it was fitted on, per clip, so that the fit can be
checked or redone without re-scoring: ``--from-stored``), ``calibration_frames`` and ``calibration_fraction_above``.
Weights and config are untouched.

Run from the repository root after new checkpoints land::

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/recalibrate_shipped.py            # all shipped checkpoints
    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/recalibrate_shipped.py --only interaction,behavior --dry-run
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint
from xen_core.cli import run_script
from xen_core.errors import XenError
from xen_core.experts import REGISTRY
from xen_core.scores.io import write_scores_csv
from xen_core.eval.recalibrate import calibration_data, recalibrate_checkpoint, score_calibration_data
from xen_core.scores.calibration import fraction_above
from xen_core.scores.io import scores_from_meta, scores_to_meta


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--only", default="", help="comma-separated registry names (default: every shipped one)")
    p.add_argument("--weights", default=str(WEIGHTS_DIR), help="folder of the checkpoints")
    p.add_argument("--lowpass-start", choices=("zero", "steady"), default=None,
                   help="low-pass start for int/beh (default: keep the checkpoint's)")
    p.add_argument("--cutoff-hz", type=float, default=None,
                   help="low-pass cut-off in Hz for int/beh (default: keep the checkpoint's); every fused checkpoint "
                        "must carry the same low-pass settings")
    p.add_argument("--dry-run", action="store_true", help="print the new calibrations, write nothing")
    p.add_argument("--from-stored", action="store_true",
                   help="re-fit on meta['calibration_scores'] (written by an earlier run) instead of re-scoring")
    p.add_argument("--save-scores", default=None, help="also write each checkpoint's raw scores CSV into this folder")
    p.add_argument("--threads", type=int, default=1)
    args = p.parse_args(argv)
    torch.set_num_threads(args.threads)
    names = [n.strip() for n in args.only.split(",") if n.strip()] or list(REGISTRY)
    for name in names:
        path = Path(args.weights) / REGISTRY[name].checkpoint
        if not path.is_file():
            print(f"{name}: no checkpoint at {path}, skipped")
            continue
        ck = load_checkpoint(path, name)
        data = calibration_data(ck)
        t0 = time.time()
        if args.from_stored:
            if "calibration_scores" not in ck.meta:
                raise XenError(f"{path}: no calibration_scores in the meta; run without --from-stored first")
            scores = scores_from_meta(ck.meta["calibration_scores"])
        else:
            scores = score_calibration_data(ck, data)
        cal = recalibrate_checkpoint(ck, scores, lowpass_start=args.lowpass_start, cutoff_hz=args.cutoff_hz)
        frac = fraction_above(scores, cal)
        old = fraction_above(scores, ck.calibration)
        if args.save_scores:
            cols = list(REGISTRY[name].columns)
            write_scores_csv(Path(args.save_scores) / f"{name}.csv", scores, cols)
        for col, ec in cal.columns.items():
            oc = ck.calibration.columns.get(col)
            print(f"{name}/{col}: n={ec.n} p0={ec.p_zero if ec.p_zero is not None else '-'} "
                  f"mean {oc.mean if oc else float('nan'):.5g} -> {ec.mean:.5g}, "
                  f"std {oc.std if oc else float('nan'):.5g} -> {ec.std:.5g}, "
                  f"tau {oc.threshold if oc else float('nan'):.5g} -> {ec.threshold:.5g}; frames above tau "
                  f"{100 * old.get(col, float('nan')):.2f}% -> {100 * frac[col]:.2f}% "
                  f"(target {100 * (1 - ec.alpha):.0f}%), {time.time() - t0:.0f} s", flush=True)
        if args.dry_run:
            continue
        ck.calibration = cal
        ck.meta = {**ck.meta, "calibration_data": data, "calibration_scores": scores_to_meta(scores),
                   "calibration_frames": {c: e.n for c, e in cal.columns.items()},
                   "calibration_fraction_above": frac,
                   "calibration_method": "point mass at 0 + Scott KDE (xen_core.scores.calibration), "
                                         "scripts/recalibrate_shipped.py"}
        ck.save(path)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    run_script(main)
