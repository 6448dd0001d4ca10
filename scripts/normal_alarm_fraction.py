"""Alarm fraction and mean normalised expert scores of Xen-SIB on normal driving, from video alone.

For each normal clip (a video or frame folder), the track front-end makes the boxes (cached beside the output),
every expert scores the clip frame by frame at the model rate (as ``xen evaluate`` does), and the fused
Xen-SIB alarm (``score > tau``) is counted. The normalised expert scores (the fusion's observations, ``z_<e>``)
should sit near 0 and the alarm fraction near (at most) 1 - alpha on normal driving that no expert trained on.

    python scripts/normal_alarm_fraction.py ../shared/data/normal_driving/udacity_extra/night_rural_1080p_30fps.mp4 \
        -o out/normal-alarm
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    from xen_core.errors import XenError
    from xen_core.eval.datasets import EvalClip, add_auto_tracks
    from xen_core.eval.evaluate import score_clip
    from xen_core.experts import fused_experts
    from xen_core.experts.offline import load_scorers
    from xen_core.fusion.kalman import VARIANTS, XenFusion, fuse_clip
    from xen_core.inputs.video import clip_name, parse_source, source_fps
    from xen_core.scores.calibration import Calibration

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("clips", nargs="+", help="normal videos or frame folders (PATH[@FPS])")
    ap.add_argument("--checkpoints", default=None, help="folder of checkpoints (default: the shipped ones)")
    ap.add_argument("-o", "--output", required=True, help="folder for the tracks and report.json")
    args = ap.parse_args(argv)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    try:
        clips = []
        for c in args.clips:
            src = parse_source(c)
            clips.append(EvalClip(clip_name(src.path), src.path, source_fps(src), None))
        add_auto_tracks(clips, out / "tracks")
        scorers = load_scorers([s.name for s in fused_experts()], args.checkpoints, threads=1)
        cal = Calibration()
        for s in scorers.values():
            cal = cal.merged(s.calibration)
        report, alarms = {}, []
        for clip in clips:
            raw = score_clip(clip, scorers)
            fused = fuse_clip(XenFusion(cal, VARIANTS["SIB"]), raw, normalized=True)
            a = np.asarray(fused.columns["alarm"], float)
            alarms.append(a)
            report[clip.name] = {"frames": int(len(a)), "alarm_fraction": float(np.mean(a)),
                                 **{f"mean_z_{e}": float(np.nanmean(fused.columns[f"z_{e}"]))
                                    for e in ("ffp", "str", "int", "beh") if f"z_{e}" in fused.columns}}
            print(f"{clip.name}: {json.dumps(report[clip.name])}")
        allv = np.concatenate(alarms)
        report["all"] = {"frames": int(len(allv)), "alarm_fraction": float(allv.mean())}
        (out / "report.json").write_text(json.dumps(report, indent=2) + "\n")
        print(f"all: {len(allv)} frames, Xen-SIB alarm on {100 * allv.mean():.1f} %")
    except XenError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
