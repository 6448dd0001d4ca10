#!/usr/bin/env python3
"""Calibration for your camera, measured as a user runs it: calibrate on a video's first part, count false
alarms on the rest.

For every normal video of the camera benchmark with at least two clips, the alarm's recipe (the registry's
novelty columns, the shipped low-pass cut-off, τ at the false-alarm budget: :func:`xen_core.eval.crossval.fit`)
is fitted on its first ``--part`` of clips (what ``xen calibrate`` then ``scripts/fit_operating_point.py`` do
on a user's first minutes of driving) and the alarm is run on its remaining clips. Beside it, the same clips
under the calibration fitted on the *other* cameras (the held-out fold of ``crossval.json``), and under the
shipped calibration (fitted on every benchmark clip, these included: in-sample, an optimistic reference).

    python scripts/per_camera_calibration.py --benchmark out/camera [--part 0.5]
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint  # noqa: E402
from xen_core.eval.crossval import CVConfig, Row, alarm_row_name, fit, row_scores  # noqa: E402
from xen_core.eval.events import alarm_onsets  # noqa: E402
from xen_core.errors import XenError  # noqa: E402
from xen_core.eval.datasets import load_clips  # noqa: E402
from xen_core.experts import ALARM_COLUMNS, LOWPASS_COLUMNS, expert_of_column  # noqa: E402
from xen_core.fusion.operating_point import OperatingPoint  # noqa: E402
from xen_core.scores.io import read_scores_csv  # noqa: E402


def shipped_calibration():
    cal = None
    for name in dict.fromkeys(expert_of_column(c).name for c in ALARM_COLUMNS):
        spec = expert_of_column(next(c for c in ALARM_COLUMNS if expert_of_column(c).name == name))
        c = load_checkpoint(WEIGHTS_DIR / spec.checkpoint, name).calibration
        cal = c if cal is None else cal.merged(c)
    return cal


def shipped_dependence(raw, videos: dict[str, list[str]], cal) -> dict[str, dict[str, float]]:
    """``{video: {column: mean normalised score over its clips}}`` under ``cal`` (what the expert nodes publish)."""
    from xen_core.scores.normalizer import ScoreNormalizer

    out = {}
    for video, names in sorted(videos.items()):
        out[video] = {}
        for col in ALARM_COLUMNS:
            zs = []
            for c in names:
                n = ScoreNormalizer(col, cal, LOWPASS_COLUMNS)
                zs += [z for z in (n.update(float(x))[1] for x in raw[c].columns[col]) if z is not None]
            out[video][col] = float(np.mean(zs)) if zs else float("nan")
    return out


def false_alarms(margins: dict[str, np.ndarray]) -> int:
    return sum(alarm_onsets(np.where(np.isfinite(m), m, -np.inf) > 0) for m in margins.values())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--benchmark", type=Path, required=True, help="output folder of scripts/camera_benchmark.py")
    ap.add_argument("--part", type=float, default=0.5, help="share of each video's clips to calibrate on")
    ap.add_argument("--json", type=Path, default=None, help="also write the table as JSON")
    args = ap.parse_args(argv)
    clips = {c.name: c for c in load_clips(args.benchmark / "set")}
    raw = read_scores_csv(args.benchmark / "scores.csv")
    cv = json.loads((args.benchmark / "crossval.json").read_text())
    labels = {c: clips[c].labels for c in raw}
    fps = {c: clips[c].fps for c in raw}
    shipped = shipped_calibration()
    op = OperatingPoint.load()
    tau_shipped, why = op.threshold_for(ALARM_COLUMNS, "immediate", shipped)
    if tau_shipped is None:
        raise SystemExit(f"error: the shipped operating point does not apply: {why}")
    name = alarm_row_name()
    row = Row(name, "fused", ALARM_COLUMNS)
    config = CVConfig(cutoffs_hz=(shipped.cutoff_hz,), select_on=name)
    videos: dict[str, list[str]] = {}
    for c in raw:
        if not labels[c].labels.any():
            videos.setdefault(clips[c].source, []).append(c)
    out = []
    print(f"| video | clips calibrated / tested | own camera: false alarms (per h) | other cameras (held out) | "
          f"shipped (in-sample) |\n|---|---|---|---|---|")
    for video, names in sorted(videos.items()):
        names = sorted(names, key=lambda c: int(c.rsplit("_", 1)[1]))
        k = max(1, int(math.floor(args.part * len(names))))
        if len(names) < 2:
            continue
        first, rest = names[:k], names[k:]
        try:
            f = fit(raw, labels, fps, first, config, [row])
        except XenError as e:  # what xen calibrate would say on this part of the video
            print(f"| {Path(video).stem} | {len(first)} / {len(rest)} | cannot calibrate: {e} | | |")
            out.append({"video": video, "calibrated": first, "tested": rest, "error": str(e)})
            continue
        own = {c: v - f.thresholds[name] for c, v in row_scores(row, {c: raw[c] for c in rest}, f.calibration,
                                                                  fps).items()}
        held = {c: np.array([np.nan if x is None else x for x in cv["margins"][name][c]]) for c in rest}
        ship = {c: v - tau_shipped for c, v in row_scores(row, {c: raw[c] for c in rest}, shipped, fps).items()}
        hours = sum((raw[c].frames[-1] - raw[c].frames[0] + 1) / fps[c] for c in rest) / 3600.0
        cells = [false_alarms(m) for m in (own, held, ship)]
        out.append({"video": video, "calibrated": first, "tested": rest, "hours": hours,
                    "false_alarms": dict(zip(("own_camera", "other_cameras", "shipped"), cells))})
        print(f"| {Path(video).stem} | {len(first)} / {len(rest)} | " + " | ".join(
            f"{n} ({n / hours:.0f})" for n in cells) + " |")
    done = [r for r in out if "error" not in r]
    tot_h = sum(r["hours"] for r in done)
    tot = {k: sum(r["false_alarms"][k] for r in done) for k in ("own_camera", "other_cameras", "shipped")}
    print(f"| all | | {tot['own_camera']} ({tot['own_camera'] / tot_h:.0f}) | {tot['other_cameras']} "
          f"({tot['other_cameras'] / tot_h:.0f}) | {tot['shipped']} ({tot['shipped'] / tot_h:.0f}) |")
    dep = shipped_dependence(raw, videos, shipped)
    print("\nMean normalised score per normal video under the shipped calibration (σ; target within ±0.5):\n")
    print("| column | " + " | ".join(Path(v).stem for v in dep) + " |\n|---|" + "---|" * len(dep))
    for col in ALARM_COLUMNS:
        print(f"| {col} | " + " | ".join("–" if not np.isfinite(d[col]) else f"{d[col]:+.2f}" for d in dep.values())
              + " |")
    if args.json:
        args.json.write_text(json.dumps({"rows": out, "total": tot, "hours": tot_h,
                                         "shipped_dependence": dep}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
