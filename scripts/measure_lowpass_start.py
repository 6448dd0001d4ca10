#!/usr/bin/env python3
"""Measure the low-pass start (zero vs steady state) on normal clips: normalised int/beh, first 2 s vs the rest.

For each start mode the calibration is fitted on the same normal scores with that mode (as ``xen calibrate`` would),
then every clip's low-passed, normalised score is averaged over its first ``--head`` seconds and over the rest.
On normal data both should be near 0; a start transient shows as a head mean far from the rest.
Never give it DAD clips (they are the evaluation set).

    PYTHONPATH=. python scripts/measure_lowpass_start.py int_scores.csv beh_scores.csv [--head 2]
"""
from __future__ import annotations

import argparse

import numpy as np

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.experts import LOWPASS_COLUMNS
from xen_core.scores.calibration import calibrate_clips
from xen_core.scores.io import read_scores_csv
from xen_core.scores.lowpass import LOWPASS_STARTS, smooth_clip


def measure(clips, column: str, head_s: float = 2.0,
            model_rate_hz: float = MODEL_RATE_HZ) -> dict[str, dict[str, float]]:
    """``{start: {"head": mean over the first head_s, "rest": mean after, "head_std", "rest_std", "frames"}}``."""
    clips = {k: c for k, c in clips.items() if column in c.columns}
    n_head = int(round(head_s * model_rate_hz))
    out = {}
    for start in LOWPASS_STARTS:
        cal = calibrate_clips(clips, support=DEFAULT_SUPPORT, model_rate_hz=model_rate_hz, columns=[column], start=start,
                              lowpass=[column])[column]
        heads, rests = [], []
        for c in clips.values():
            z = cal.normalize(smooth_clip(c.columns[column], model_rate_hz, start=start))
            heads.append(z[:n_head])
            rests.append(z[n_head:])
        h, r = np.concatenate(heads), np.concatenate(rests)
        h, r = h[np.isfinite(h)], r[np.isfinite(r)]
        out[start] = {"head": float(h.mean()), "rest": float(r.mean()), "head_std": float(h.std()),
                      "rest_std": float(r.std()), "frames": int(len(h) + len(r)),
                      "threshold_normalised": cal.normalized_threshold}
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scores", nargs="+", help="scores CSVs of normal clips with int and/or beh columns")
    p.add_argument("--head", type=float, default=2.0, help="seconds at the start of each clip")
    args = p.parse_args()
    clips = {}
    for f in args.scores:
        for k, c in read_scores_csv(f).items():
            if k in clips:
                clips[k].columns.update(c.columns)
            else:
                clips[k] = c
    for column in LOWPASS_COLUMNS:
        if not any(column in c.columns for c in clips.values()):
            continue
        for start, m in measure(clips, column, args.head).items():
            print(f"{column} start={start}: mean normalised first {args.head:g} s {m['head']:+.3f} "
                  f"(std {m['head_std']:.2f}), rest {m['rest']:+.3f} (std {m['rest_std']:.2f}); "
                  f"{len(clips)} clips, {m['frames']} frames")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
