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
import csv
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"

#: Normal driving reserved for this set (no shipped checkpoint saw it). ``(name, path)``.
RESERVED_NORMAL = (
    ("solidWhiteRight", "udacity/solidWhiteRight.mp4"),
    ("driving_highway", "normal_driving/driving_highway_640x360_24fps.mp4"),
    ("night_rural", "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4"),
)
#: The DAD shape.
FPS, N_FRAMES, SIZE = 20.0, 100, (640, 360)


def read_video(path: Path) -> tuple[list[np.ndarray], float]:
    cap = cv2.VideoCapture(str(path))
    if not cap.isOpened():
        raise SystemExit(f"error: cannot open {path}")
    fps = cap.get(cv2.CAP_PROP_FPS)
    frames = []
    while True:
        ok, im = cap.read()
        if not ok:
            break
        frames.append(im)
    cap.release()
    return frames, float(fps)


def cut_clips(frames: list[np.ndarray], fps: float) -> list[list[np.ndarray]]:
    """Non-overlapping 100-frame clips at 20 fps (nearest source frame at each 1/20 s), resized to 640x360."""
    duration = len(frames) / fps
    per_clip = N_FRAMES / FPS
    out = []
    for k in range(int(duration // per_clip)):
        t = k * per_clip + np.arange(N_FRAMES) / FPS
        idx = np.minimum(np.round(t * fps).astype(int), len(frames) - 1)
        out.append([cv2.resize(frames[i], SIZE, interpolation=cv2.INTER_AREA) for i in idx])
    return out


def write_clip(d: Path, name: str, images: list[np.ndarray]) -> None:
    d.mkdir(parents=True, exist_ok=True)
    for i, im in enumerate(images, 1):
        cv2.imwrite(str(d / f"{i:03d}.jpg"), im, [cv2.IMWRITE_JPEG_QUALITY, 92])
    with open(d / "labels.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["clip", "frame", "label"])
        for i in range(1, len(images) + 1):
            w.writerow([name, i, 0])


def link_dad(src: Path, dst: Path, tracks: bool) -> None:
    dst.mkdir(parents=True, exist_ok=True)
    for p in sorted(src.iterdir()):
        if p.suffix == ".jpg" or p.name == "labels.csv" or (tracks and p.name == "tracks.csv"):
            q = dst / p.name
            if not q.exists():
                q.symlink_to(p.resolve())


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
        link_dad(clip, args.output / clip.name, args.dad_tracks)
        n_crash += 1
    for name, rel in RESERVED_NORMAL:
        frames, fps = read_video(args.data / rel)
        for k, images in enumerate(cut_clips(frames, fps)):
            clip = f"normal_{name}_{k}"
            write_clip(args.output / clip, clip, images)
            n_normal += 1
    print(f"wrote {args.output}: {n_crash} crash clips (DAD) + {n_normal} normal clips "
          f"({N_FRAMES} frames, {FPS:g} fps, {SIZE[0]}x{SIZE[1]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
