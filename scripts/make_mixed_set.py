#!/usr/bin/env python3
"""Build the mixed evaluation set: the DAD crash clips plus normal clips cut to the same shape.

Every DAD clip ends in its anomaly (frames 90-100 of 100, 20 fps), so on crash clips alone a score that
only rises with time since the clip start wins. The mixed set adds normal clips of the same length, rate
and size (100 frames, 20 fps, 640x360 JPEG, ``labels.csv`` all 0), cut from normal driving that **no
shipped checkpoint trained, validated or calibrated on** (the reserved clips below; the model cards say
so). Layout: the ``clips`` format of ``xen evaluate`` (``ROOT/<clip>/001.jpg ...``, ``labels.csv``).

DAD clips are linked (frames and labels), without their ``tracks.csv`` unless ``--dad-tracks``, so that
``xen evaluate --tracks auto`` runs the project's own track front-end on every clip alike.

    python scripts/make_mixed_set.py -o out/mixed
    xen evaluate --dataset out/mixed --format clips --fps 20 --tracks auto -o out/eval-mixed
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
sys.path.insert(0, str(ROOT))

from xen_core.eval.camera_set import FPS, N_FRAMES, SIZE, cut_clips, link_clip, read_video, write_clip  # noqa: E402,F401

#: Normal driving reserved for this set (no shipped checkpoint saw it). ``(name, path)``.
RESERVED_NORMAL = (
    ("solidWhiteRight", "udacity/solidWhiteRight.mp4"),
    ("driving_highway", "normal_driving/driving_highway_640x360_24fps.mp4"),
    ("night_rural", "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4"),
)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, required=True, help="folder to write (clips layout)")
    ap.add_argument("--data", type=Path, default=DATA, help="the shared data folder (default: ../shared/data)")
    ap.add_argument("--dad-tracks", action="store_true", help="link the DAD clips' own tracks.csv too")
    args = ap.parse_args(argv)
    dad = args.data / "dad"
    if not dad.is_dir():
        print(f"error: no DAD clips in {dad}", file=sys.stderr)
        return 2
    n_crash = n_normal = 0
    for clip in sorted(p for p in dad.iterdir() if p.is_dir()):
        link_clip(clip, args.output / clip.name, args.dad_tracks)
        n_crash += 1
    for name, rel in RESERVED_NORMAL:
        frames, fps = read_video(args.data / rel)  # XenError on an unreadable video
        for k, images in enumerate(cut_clips(frames, fps)):
            clip = f"normal_{name}_{k}"
            write_clip(args.output / clip, clip, images)
            n_normal += 1
    print(f"wrote {args.output}: {n_crash} crash clips (DAD) + {n_normal} normal clips "
          f"({N_FRAMES} frames, {FPS:g} fps, {SIZE[0]}x{SIZE[1]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
