"""JAAD pedestrian tracks (``../shared/data/jaad_tracks``): ground truth of 346 dashcam videos, for the box experts.

Files are ``video_NNNN_<W>x<H>_30fps.tracks.csv`` in the ``tracks.csv`` format (pixels, frames 1-based), and
``split_ids/<split set>/{train,val,test}.txt`` hold the dataset's own video splits. :func:`read_jaad` reads one
split into ``{clip: TrackClip}``; ``phases`` (frame-stride augmentation) adds copies of each video that start
``p`` input frames later, so that at the 10 Hz model rate (every third 30 fps frame) each phase sees a different
third of the frames.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Sequence

from xen_core.errors import XenError
from xen_core.inputs.tracks.readers import read_csv_tracks
from xen_core.inputs.tracks.types import TrackClip

_NAME = re.compile(r"^(video_\d{4})_(\d+)x(\d+)_(\d+(?:\.\d+)?)fps\.tracks\.csv$")
SPLITS = ("train", "val", "test")


def jaad_files(root: str | Path) -> dict[str, tuple[Path, tuple[int, int], float]]:
    """``{video: (path, (W, H), fps)}`` of every tracks file under ``root``."""
    out = {}
    for p in sorted(Path(root).glob("video_*.tracks.csv")):
        m = _NAME.match(p.name)
        if m:
            out[m.group(1)] = (p, (int(m.group(2)), int(m.group(3))), float(m.group(4)))
    return out


def jaad_split(root: str | Path, split: str, split_set: str = "default") -> list[str]:
    """The video names of one of the dataset's splits."""
    if split not in SPLITS:
        raise XenError(f"JAAD split must be one of {','.join(SPLITS)}, got {split!r}")
    path = Path(root) / "split_ids" / split_set / f"{split}.txt"
    if not path.is_file():
        raise XenError(f"{path}: no such JAAD split file")
    return [line.strip() for line in path.read_text().splitlines() if line.strip()]


def shifted(clip: TrackClip, frames: int, name: str) -> TrackClip:
    """``clip`` starting ``frames`` input frames later (earlier boxes dropped), under a new name."""
    start = clip.start + frames
    boxes = {f: b for f, b in clip.boxes.items() if f >= start}
    return TrackClip(name, boxes, clip.image_size, clip.fps, clip.labels, clip.source, first_image=start)


def read_jaad(root: str | Path, split: str, phases: Sequence[int] = (0,), split_set: str = "default",
              limit: int | None = None) -> dict[str, TrackClip]:
    """``{clip: TrackClip}`` of a JAAD split; phase ``p > 0`` clips are named ``<video>@p``.

    Raises:
        XenError: A split video without its tracks file, or no video at all.
    """
    files = jaad_files(root)
    names = jaad_split(root, split, split_set)[:limit]
    missing = [n for n in names if n not in files]
    if missing:
        raise XenError(f"{root}: no tracks file for {len(missing)} {split} video(s), e.g. {missing[0]}")
    out: dict[str, TrackClip] = {}
    for n in names:
        path, size, fps = files[n]
        clip = read_csv_tracks(path, size)
        if not clip.boxes:
            continue  # a video without any pedestrian box
        clip.name, clip.fps = n, fps
        for p in phases:
            c = clip if p == 0 else shifted(clip, p, f"{n}@{p}")
            if c.boxes:
                out[c.name] = c
    if not out:
        raise XenError(f"{root}: no JAAD tracks in split {split!r}")
    return out
