"""Readers of the three user track formats (csv, kitti, dota) into ``{clip: TrackClip}``."""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from xen_core.errors import XenError
from xen_core.inputs.table import dict_reader
from xen_core.inputs.tracks.types import DEFAULT_FPS, DEFAULT_IMAGE_SIZE, FORMATS, TrackClip

# --------------------------------------------------------------------------------------------- readers
def parse_image_size(text: str | Sequence[int] | None) -> tuple[int, int] | None:
    """``"1242x375"`` -> ``(1242, 375)``; None passes through."""
    if text is None:
        return None
    if not isinstance(text, str):
        w, h = text
        return int(w), int(h)
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise XenError(f"image size must be WxH in pixels (e.g. 640x360), got {text!r}") from None
    if w <= 0 or h <= 0:
        raise XenError(f"image size must be positive, got {text!r}")
    return w, h


def _normalise(x1: float, y1: float, x2: float, y2: float, size: tuple[int, int]) -> np.ndarray:
    w, h = size
    return np.array([(x1 + x2) / 2 / w, (y1 + y2) / 2 / h, (x2 - x1) / w, (y2 - y1) / h], dtype=np.float64)


def _num(text: str, where: str) -> float:
    try:
        v = float(str(text).strip())
    except (TypeError, ValueError):
        raise XenError(f"{where}: not a number: {text!r}") from None
    if not math.isfinite(v):
        raise XenError(f"{where}: {text!r} is not a finite coordinate")
    return v


def _int(text, where: str) -> int:
    try:
        v = float(str(text).strip())
    except (TypeError, ValueError):
        raise XenError(f"{where}: not an integer: {text!r}") from None
    if not math.isfinite(v) or v != int(v):
        raise XenError(f"{where}: not an integer: {text!r}")
    return int(v)


def clip_name(path: Path) -> str:
    """The clip name of a tracks file: its stem, or its folder's name for a generic ``tracks.*`` file (DAD layout)."""
    return path.parent.name if path.stem == "tracks" and path.parent.name else path.stem


def _add(boxes: dict, frame: int, tid: int, box: np.ndarray, where: str) -> None:
    fr = boxes.setdefault(frame, {})
    if tid in fr:
        raise XenError(f"{where}: track {tid} appears twice in frame {frame}")
    fr[tid] = box


def read_csv_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """MOT-style ``frame,track_id,label,x1,y1,x2,y2,score`` (pixels); rows with a negative id are skipped."""
    required = ["frame", "track_id", "x1", "y1", "x2", "y2"]
    with path.open(newline="") as f:
        reader = dict_reader(f, path, required, "frame,track_id,label,x1,y1,x2,y2,score")
        boxes: dict[int, dict[int, np.ndarray]] = {}
        labels: dict[int, str] = {}
        for i, row in enumerate(reader, start=2):
            where = f"{path}:{i}"
            tid = _int(row["track_id"], f"{where}: track_id")
            if tid < 0:
                continue
            frame = _int(row["frame"], f"{where}: frame")
            x1, y1, x2, y2 = (_num(row[c], f"{where}: {c}") for c in ("x1", "y1", "x2", "y2"))
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), where)
            if row.get("label"):
                labels.setdefault(tid, row["label"].strip())
    return TrackClip(clip_name(path), boxes, image_size, None, labels, path, first_image=1)


def read_kitti_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """KITTI tracking ``label_02`` file; ``DontCare`` and ``track_id == -1`` rows are skipped."""
    boxes: dict[int, dict[int, np.ndarray]] = {}
    labels: dict[int, str] = {}
    with path.open() as f:
        for i, line in enumerate(f, start=1):
            parts = line.split()
            if not parts:
                continue
            where = f"{path}:{i}"
            if len(parts) < 10:
                raise XenError(f"{where}: a KITTI label line has at least 10 fields "
                               f"(frame track_id type truncated occluded alpha left top right bottom), got {len(parts)}")
            tid = _int(parts[1], f"{where}: track_id")
            if parts[2] == "DontCare" or tid < 0:
                continue
            frame = _int(parts[0], f"{where}: frame")
            x1, y1, x2, y2 = (_num(parts[k], f"{where}: field {k + 1}") for k in (6, 7, 8, 9))
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), where)
            labels.setdefault(tid, parts[2])
    return TrackClip(clip_name(path), boxes, image_size, DEFAULT_FPS["kitti"], labels, path, first_image=0)


def read_dota_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """DoTA per-clip annotation JSON: ``labels[i].frame_id`` and ``objects[j].{obj_track_id, bbox}``."""
    try:
        d = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise XenError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(d, dict) or not isinstance(d.get("labels"), list):
        raise XenError(f"{path}: not a DoTA annotation (no 'labels' list)")
    boxes: dict[int, dict[int, np.ndarray]] = {}
    labels: dict[int, str] = {}
    for n, lab in enumerate(d["labels"]):
        where = f"{path}: labels[{n}]"
        if not isinstance(lab, dict) or "frame_id" not in lab:
            raise XenError(f"{where}: no frame_id")
        frame = _int(lab["frame_id"], f"{where}: frame_id")
        boxes.setdefault(frame, {})  # DoTA lists every frame, also those without objects
        for m, obj in enumerate(lab.get("objects") or []):
            w = f"{where}.objects[{m}]"
            if not isinstance(obj, dict) or "obj_track_id" not in obj or "bbox" not in obj:
                raise XenError(f"{w}: needs obj_track_id and bbox")
            bbox = obj["bbox"]
            if not isinstance(bbox, list) or len(bbox) != 4:
                raise XenError(f"{w}: bbox must be [x1, y1, x2, y2], got {bbox!r}")
            tid = _int(obj["obj_track_id"], f"{w}: obj_track_id")
            if tid < 0:
                continue
            x1, y1, x2, y2 = (_num(v, f"{w}: bbox") for v in bbox)
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), w)
            if obj.get("category"):
                labels.setdefault(tid, str(obj["category"]))
    name = str(d.get("video_name") or path.stem)
    return TrackClip(name, boxes, image_size, DEFAULT_FPS["dota"], labels, path, first_image=0)


def read_tracks(
    paths: str | Path | Sequence[str | Path],
    fmt: str,
    image_size: tuple[int, int] | str | None = None,
    fps: float | None = None,
) -> dict[str, TrackClip]:
    """Read tracks files into ``{clip: TrackClip}``.

    Args:
        paths: One file or several (one clip each).
        fmt: ``kitti``, ``csv`` or ``dota``.
        image_size: ``(W, H)`` or ``"WxH"``; required for ``csv``, overrides the format default otherwise.
        fps: Input frame rate; default 10 for ``kitti``/``dota``, required by the caller for ``csv``
            when it must be resampled.

    Raises:
        XenError: Unknown format, missing file, bad content, an empty clip (no frame
            at all; a DoTA clip whose frames have no object is valid and scores 0), or two
            files with the same clip name.
    """
    if fmt not in FORMATS:
        raise XenError(f"unknown tracks format {fmt!r}; expected one of {','.join(FORMATS)}")
    size = parse_image_size(image_size) or DEFAULT_IMAGE_SIZE.get(fmt)
    if size is None:
        raise XenError("csv tracks are in pixels: give the image size with --image-size WxH")
    if isinstance(paths, (str, Path)):
        paths = [paths]
    if not paths:
        raise XenError("no tracks file given")
    reader = {"csv": read_csv_tracks, "kitti": read_kitti_tracks, "dota": read_dota_tracks}[fmt]
    out: dict[str, TrackClip] = {}
    for p in paths:
        p = Path(p)
        if not p.is_file():
            raise XenError(f"{p}: no such tracks file")
        clip = reader(p, size)
        if not clip.boxes:  # a DoTA clip lists its frames even when none has an object: that one is valid
            raise XenError(f"{p}: empty clip (no frame with an object box)")
        if fps:
            clip.fps = float(fps)
        if clip.name in out:
            raise XenError(f"{p}: clip name {clip.name!r} is also the name of {out[clip.name].source}")
        out[clip.name] = clip
    return out


# --------------------------------------------------------------------------------------------- helpers
def split_clips(names: Sequence[str], val_fraction: float, seed: int) -> tuple[list[str], list[str]]:
    """Seeded clip-level train/validation split (no validation clip when fewer than 3 clips or fraction 0).

    Whole clips go to validation so that overlapping windows of one clip never sit on both sides.
    """
    names = sorted(names)
    if val_fraction <= 0 or len(names) < 3:
        return names, []
    n_val = max(1, int(round(val_fraction * len(names))))
    order = np.random.default_rng(seed).permutation(len(names))
    val = sorted(names[i] for i in order[:n_val])
    return [n for n in names if n not in val], val
