"""Evaluation data sets: the DoTA layout and a plain folder of clips.

DoTA (Yao et al., the paper's data set), as laid out in ``../shared/data/dota``::

    ROOT/metadata_{train,val}.json   {clip: {anomaly_start, anomaly_end (exclusive), anomaly_class,
                                             num_frames, subset, ...}}
    ROOT/{train,val}_split.txt       one clip name per line
    ROOT/frames/<clip>/images/000000.jpg ...   (10 fps, 0-based)
    ROOT/annotations/<clip>.json     optional per-clip annotation (boxes of the anomalous participants)
    ROOT/tracks/<clip>.csv           optional tracks of YOUR detector + tracker (frame,track_id,label,x1,y1,x2,y2,score;
                                     frames are the image numbers); DoTA only boxes the anomalous participants

``anomaly_class`` reads ``"ego: turning"`` or ``"other: turning"``; it maps to
the paper's codes (Table 1) with ``-N`` for non-ego.

``clips`` format: ``ROOT/<clip>/`` holding frames (``*.jpg``/``*.png``, the
file number is the frame number) or one video file, an optional
``tracks.csv`` (pixels of the stored frames), and either ``labels.csv``
(``clip,frame,label[,category][,ego]``) or ``meta.json`` with
``{"anomaly_start": A, "anomaly_end": B, "fps": F, "category": "VO", "camera": "dad_000478"}`` (end
exclusive; ``camera`` groups clips for camera-grouped cross-validation, ``xen evaluate --cross-validate``). The DAD clips in ``../shared/data/dad`` follow this format
(20 fps; the accident at frame 90).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np

from xen_core.config import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.scores.io import ClipLabels, read_labels_csv

DOTA_CLASS_CODES = {
    "start_stop_or_stationary": "ST",
    "moving_ahead_or_waiting": "AH",
    "lateral": "LA",
    "oncoming": "OC",
    "turning": "TC",
    "pedestrian": "VP",
    "obstacle": "VO",
    "leave_to_left": "OO",
    "leave_to_right": "OO",
    "unknown": "UK",
}
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png")
VIDEO_SUFFIXES = (".mp4", ".avi", ".mov", ".mkv")
DAD_FPS = 20.0


@dataclass
class EvalClip:
    """One clip to evaluate: where its frames and tracks are, its frame rate and its labels."""

    name: str
    frames: Path
    fps: float
    labels: ClipLabels
    tracks: Path | None = None
    annotation: Path | None = None
    camera: str | None = None
    source: str | None = None


def dota_code(anomaly_class: str) -> str:
    """``"other: turning"`` -> ``"TC-N"``; ``"ego: obstacle"`` -> ``"VO"``."""
    who, _, what = anomaly_class.partition(":")
    code = DOTA_CLASS_CODES.get(what.strip())
    if code is None or who.strip() not in ("ego", "other"):
        raise XenError(f"unknown DoTA anomaly_class {anomaly_class!r}")
    return code + ("-N" if who.strip() == "other" else "")


def window_labels(frames: np.ndarray, start: int, end: int, category: str | None = None) -> ClipLabels:
    """Labels 1 on ``start <= frame < end`` (end exclusive, as DoTA's ``anomaly_end``)."""
    frames = np.asarray(frames, dtype=np.int64)
    ego = None if category is None else int(not category.endswith("-N"))
    return ClipLabels(frames, ((frames >= start) & (frames < end)).astype(np.int64), category, ego)


def read_dota_annotation(path: str | Path) -> dict:
    """A DoTA per-clip annotation JSON (``annotations_sample/`` format) without its per-frame labels.

    Raises:
        XenError: When the file is not valid JSON or lacks the clip fields.
    """
    path = Path(path)
    try:
        d = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise XenError(f"{path}: not a readable DoTA annotation ({e})") from None
    missing = [k for k in ("video_name", "num_frames", "anomaly_start", "anomaly_end", "ego_involve", "labels")
               if k not in d]
    if missing:
        raise XenError(f"{path}: DoTA annotation lacks {','.join(missing)}")
    return {k: v for k, v in d.items() if k != "labels"} | {"n_labels": len(d["labels"])}


def load_dota(root: str | Path, split: str = "val", require_frames: bool = True) -> list[EvalClip]:
    """Clips of a DoTA split, in the split file's order.

    Args:
        root: The DoTA folder.
        split: ``train`` or ``val``.
        require_frames: Raise when a clip's frame folder is missing (otherwise skip it).
    """
    root = Path(root)
    meta_path, split_path = root / f"metadata_{split}.json", root / f"{split}_split.txt"
    for p in (meta_path, split_path):
        if not p.is_file():
            raise XenError(f"{p}: missing (is {root} a DoTA folder?)")
    try:
        meta = json.loads(meta_path.read_text())
    except json.JSONDecodeError as e:
        raise XenError(f"{meta_path}: not valid JSON ({e})") from None
    names = [line.strip() for line in split_path.read_text().splitlines() if line.strip()]
    clips = []
    for name in names:
        if name not in meta:
            raise XenError(f"{split_path}: clip {name!r} is not in {meta_path.name}")
        m = meta[name]
        frames_dir = root / "frames" / name / "images"
        if not frames_dir.is_dir():
            if require_frames:
                raise XenError(f"{frames_dir}: missing frames for clip {name!r}")
            continue
        code = dota_code(m["anomaly_class"])
        labels = window_labels(np.arange(int(m["num_frames"])), int(m["anomaly_start"]), int(m["anomaly_end"]), code)
        ann = root / "annotations" / f"{name}.json"
        if ann.is_file():
            # The per-clip annotation must agree with the metadata; its ego flag is the authority.
            a = read_dota_annotation(ann)
            for k in ("anomaly_start", "anomaly_end", "num_frames"):
                if int(a[k]) != int(m[k]):
                    raise XenError(f"{ann}: {k} = {a[k]} disagrees with {meta_path.name} ({m[k]})")
            labels.ego = int(bool(a["ego_involve"]))
        # DoTA's own boxes mark only the anomalous participants (a label leak), so they are never used
        # as tracks: the object experts read ROOT/tracks/<clip>.csv from the user's own tracker.
        tracks = root / "tracks" / f"{name}.csv"
        clips.append(EvalClip(name, frames_dir, 10.0, labels, tracks if tracks.is_file() else None,
                              ann if ann.is_file() else None))
    if not clips:
        raise XenError(f"{root}: no clip of split {split!r} has frames under frames/<clip>/images/")
    return clips


def _frame_source(d: Path) -> Path:
    if any(p.suffix.lower() in IMAGE_SUFFIXES for p in d.iterdir()):
        return d
    videos = sorted(p for p in d.iterdir() if p.suffix.lower() in VIDEO_SUFFIXES)
    if len(videos) == 1:
        return videos[0]
    raise XenError(f"{d}: expected image files or exactly one video, found {len(videos)} video(s)")


def load_clips(root: str | Path, fps: float | None = None) -> list[EvalClip]:
    """Every sub-folder of ``root`` that holds a clip (see the module docstring)."""
    root = Path(root)
    if not root.is_dir():
        raise XenError(f"{root}: no such folder")
    clips = []
    for d in sorted(p for p in root.iterdir() if p.is_dir()):
        src = _frame_source(d)
        meta = json.loads((d / "meta.json").read_text()) if (d / "meta.json").is_file() else {}
        clip_fps = float(meta.get("fps", fps or DAD_FPS))
        if (d / "labels.csv").is_file():
            all_labels = read_labels_csv(d / "labels.csv")
            if d.name not in all_labels:
                raise XenError(f"{d / 'labels.csv'}: no rows for clip {d.name!r}")
            labels = all_labels[d.name]
            if labels.category is None and meta.get("category"):
                labels.category = meta["category"]
        elif "anomaly_start" in meta and "anomaly_end" in meta:
            if src.is_dir():
                numbers = sorted(int(p.stem) for p in src.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
            else:
                import cv2

                n = int(cv2.VideoCapture(str(src)).get(cv2.CAP_PROP_FRAME_COUNT))
                numbers = list(range(1, n + 1))  # a video's frames are numbered from 1 (xen_core.inputs.video)
            labels = window_labels(np.array(numbers), int(meta["anomaly_start"]), int(meta["anomaly_end"]),
                                   meta.get("category"))
        else:
            raise XenError(f"{d}: needs labels.csv or meta.json with anomaly_start and anomaly_end")
        tracks = d / "tracks.csv"
        clips.append(EvalClip(d.name, src, clip_fps, labels, tracks if tracks.is_file() else None,
                              camera=meta.get("camera"), source=meta.get("source")))
    if not clips:
        raise XenError(f"{root}: no clip folders")
    return clips


def auto_tracks_path(folder: str | Path, clip: str) -> Path:
    """Where the front-end tracks of ``clip`` are cached: ``folder/<clip>.tracks.csv``."""
    return Path(folder) / f"{clip}.tracks.csv"


def make_auto_tracks(clip: EvalClip, path: str | Path, model_rate_hz: float, tracker=None,
                     progress: bool = True) -> Path:
    """Run the track front-end (detector + tracker) over ``clip.frames`` at ``model_rate_hz`` into ``path``.

    The file is written to a temporary name and renamed, so a killed run never leaves a partial cache file
    that a later run would take for the clip's tracks.

    Args:
        clip: The clip (its ``frames`` and ``fps`` are read).
        path: The tracks CSV to write.
        model_rate_hz: Model rate of the front-end, Hz.
        tracker: A :class:`xen_core.inputs.track.Tracker` (reset here); None: a new one with the shipped detector.
        progress: A bar over the clip's frames.

    Returns:
        ``path``.

    Raises:
        XenError: The clip's frames cannot be read.
    """
    from xen_core.inputs.track import track_source

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    try:
        track_source(clip.frames, tmp, clip.fps, model_rate_hz, tracker, progress=progress)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def _without_tracks(clips: list[EvalClip], folder: str | Path, say) -> Iterator[tuple[EvalClip, Path, bool]]:
    """``(clip, cache path, cached)`` of each clip without tracks (``say`` reports a cached one); once the
    caller's turn for a clip is over, the clip's ``tracks`` is its cache path."""
    for clip in clips:
        if clip.tracks is not None:
            continue
        path = auto_tracks_path(folder, clip.name)
        cached = path.is_file()
        if cached:
            say(f"{clip.name}: no tracks given; using the front-end tracks {path}")
        yield clip, path, cached
        clip.tracks = path


def add_auto_tracks(clips: list[EvalClip], folder: str | Path, model_rate_hz: float = MODEL_RATE_HZ, tracker=None,
                    say=print) -> list[str]:
    """Give every clip without tracks the tracks of the front-end (``xen track``), cached in ``folder``.

    ``folder/<clip>.tracks.csv`` is made once (detector + tracker over the clip at ``model_rate_hz``) and reused.
    Returns the names of the clips that got front-end tracks; ``say`` reports each one.
    """
    from xen_core.inputs.track import Tracker

    done = []
    for clip, path, cached in _without_tracks(clips, folder, say):
        if not cached:
            tracker = tracker or Tracker(model_rate_hz=model_rate_hz)
            say(f"{clip.name}: no tracks given; running the track front-end (detector + {tracker.method}) -> {path}")
            make_auto_tracks(clip, path, model_rate_hz, tracker)
        done.append(clip.name)
    return done


def defer_auto_tracks(clips: list[EvalClip], folder: str | Path, model_rate_hz: float = MODEL_RATE_HZ,
                      say=print) -> dict[str, float]:
    """:func:`add_auto_tracks` for the workers: every clip without tracks gets its cache path
    ``folder/<clip>.tracks.csv`` as ``tracks`` now, and the front-end is left to the process that scores the clip
    (:func:`xen_core.eval.parallel.score_clips`, ``auto_tracks``), which makes the file when it is missing.

    Returns:
        ``{clip: model_rate_hz}`` of the clips whose cache file is missing (the front-end runs on them); ``say``
        reports each clip without tracks.
    """
    from xen_core.inputs.track import DEFAULT_METHOD

    todo = {}
    for clip, path, cached in _without_tracks(clips, folder, say):
        if not cached:
            say(f"{clip.name}: no tracks given; the track front-end (detector + {DEFAULT_METHOD}) runs on the "
                f"worker that scores it -> {path}")
            todo[clip.name] = float(model_rate_hz)
    return todo
