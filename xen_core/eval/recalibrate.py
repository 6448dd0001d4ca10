"""Calibration orchestration: score normal data with the experts, re-fit a checkpoint's calibration (Sec. 5.1).

This is the pipeline above the score maths of :mod:`xen_core.scores` (which knows no expert): it reads the
registry, loads scorers (:func:`xen_core.experts.offline.load_scorers`), streams clips through them
(:func:`xen_core.eval.evaluate.score_clip`) and hands the scores to
:func:`xen_core.scores.calibration.calibrate_clips` with the registry's columns and low-pass columns.

A checkpoint records the normal data its calibration was fitted on in ``meta["calibration_data"]``:
a list of entries ::

    {"frames": "normal_driving/road_highway_640x360_30fps.mp4"}           # video / frame folder
    {"frames": "normal_driving/camvid_0016E5_15fps", "fps": 15.0}          # frame folder and its rate
    {"frames": "udacity/solidWhiteRight.mp4", "tracks": "udacity/solidWhiteRight.tracks.csv"}
    {"tracks": "kitti_tracking/label_02/0000.txt", "tracks_format": "kitti"}  # boxes only

Relative paths are relative to the shared data folder (``../shared/data`` next to the repository, or
``$XEN_SHARED_DATA``). Every shipped checkpoint carries it (``scripts/recalibrate_shipped.py`` and
``scripts/train_box_experts.py`` write it); a checkpoint without it cannot be recalibrated here (``xen calibrate
--clips`` fits a calibration on normal clips given by hand). No entry may point into ``dad/``: those clips are the only real-crash evaluation and are never fitted on.

:func:`score_calibration_data` streams the checkpoint's own scorer (its public ``reset()`` /
``update(...)``) over that data frame by frame at the model rate, exactly as online;
:func:`recalibrate_checkpoint` fits a new :class:`~xen_core.scores.calibration.Calibration` on the scores.
:func:`normal_clips` and :func:`score_normal_clips` are ``xen calibrate --clips`` (a user's own normal driving).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Mapping, Sequence

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import LOWPASS_COLUMNS, NOVELTY_COLUMNS, get
from xen_core.scores.calibration import DEFAULT_ALPHA, Calibration, calibrate_clips
from xen_core.scores.io import ClipScores

REPO = Path(__file__).resolve().parents[2]


def shared_data_root() -> Path:
    """``$XEN_SHARED_DATA`` or ``../shared/data`` next to the repository."""
    return Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))


def _resolve(path: str, root: Path) -> Path:
    """A data path: absolute, ``repo:`` + a path in this repository, or relative to the shared data root."""
    if str(path).startswith("repo:"):
        return REPO / str(path)[5:]
    p = Path(path)
    return p if p.is_absolute() else root / p


def calibration_data(ck, root: Path | None = None) -> list[dict[str, Any]]:
    """The calibration data entries of a checkpoint (``meta["calibration_data"]``).

    Raises:
        XenError: When none is recorded, an entry is malformed or points into ``dad/``.
    """
    data = ck.meta.get("calibration_data")
    if not data:
        raise XenError(f"{ck.path or ck.expert}: no calibration_data in the checkpoint meta (the normal data its "
                       f"calibration is fitted on); calibrate it on normal clips with xen calibrate --clips")
    for e in data:
        if not isinstance(e, Mapping) or not (e.get("frames") or e.get("tracks")):
            raise XenError(f"{ck.path or ck.expert}: calibration_data entry {e!r} needs 'frames' or 'tracks'")
        for k in ("frames", "tracks"):
            if e.get(k) and "dad" in Path(str(e[k])).parts:
                raise XenError(f"{ck.path or ck.expert}: calibration_data {e[k]!r} is a DAD clip (evaluation only)")
    return [dict(e) for e in data]


def calibrate_scores(clips: Mapping[str, ClipScores], **kwargs: Any) -> Calibration:
    """:func:`~xen_core.scores.calibration.calibrate_clips` with the registry's low-pass and novelty columns
    (``novelty=()`` in ``kwargs`` fits the plain scores)."""
    kwargs.setdefault("novelty", NOVELTY_COLUMNS)
    return calibrate_clips(clips, support=DEFAULT_SUPPORT, lowpass=LOWPASS_COLUMNS, **kwargs)


def _scorer(ck):
    spec = get(ck.expert)
    if ck.path is None:
        raise XenError(f"{ck.expert}: checkpoint has no file to load the scorer from")
    return spec, spec.build(str(ck.path))


def score_calibration_data(ck, data: Sequence[Mapping[str, Any]] | None = None, root: Path | None = None,
                           model_rate_hz: float = MODEL_RATE_HZ, progress: bool = True,
                           max_seconds: float | None = None) -> dict[str, ClipScores]:
    """Raw scores of a checkpoint's scorer on its calibration data, ``{clip: ClipScores}`` (NaN = no score).

    Args:
        ck: A loaded :class:`xen_core.checkpoint.Checkpoint` (with its ``path``).
        data: Entries as in ``meta["calibration_data"]`` (default: :func:`calibration_data`).
        root: Folder relative paths are resolved against (default: :func:`shared_data_root`).
        model_rate_hz: Model rate.
        progress: tqdm bars.
        max_seconds: Score only the first ``max_seconds`` of each clip (a prefix: the streaming scorers are
            causal, so these are the first scores of the whole clip; for quick checks).
    """
    import dataclasses

    from tqdm import tqdm

    from xen_core.eval.datasets import EvalClip
    from xen_core.eval.evaluate import score_clip
    from xen_core.experts.offline import score_track_clips
    from xen_core.inputs.tracks import read_tracks
    from xen_core.inputs.video import Source, clip_name, iter_frames, parse_source, source_fps

    root = root or shared_data_root()
    data = list(data) if data is not None else calibration_data(ck, root)
    spec, scorer = _scorer(ck)
    column = spec.columns
    out: dict[str, ClipScores] = {}
    for e in tqdm(data, desc=f"calibration data {ck.expert}", unit="clip", disable=not progress):
        frames = _resolve(e["frames"], root) if e.get("frames") else None
        tracks = _resolve(e["tracks"], root) if e.get("tracks") else None
        for p in (frames, tracks):
            if p is not None and not p.exists():
                raise XenError(f"{p}: calibration data of {ck.expert} not found (set XEN_SHARED_DATA?)")
        if frames is None:  # boxes only (KITTI labels): the box experts stream the tracks
            clips = _box_only_clips(e, tracks)
            if max_seconds is not None:
                clips = {k: dataclasses.replace(c, boxes={f: b for f, b in c.boxes.items()
                                                          if f < c.start + max_seconds * (c.fps or model_rate_hz)})
                         for k, c in clips.items()}
            res = score_track_clips(spec.name, scorer, clips, model_rate_hz)
            out.update(res)
            continue
        src: Path | Source = frames
        if max_seconds is not None:
            parsed = parse_source(frames, e.get("fps"))
            in_fps = source_fps(parsed)
            first = next(iter_frames(parsed, in_fps, None)).index
            src = Source(parsed.path, parsed.fps, None, int(first + max_seconds * in_fps))
        clip = EvalClip(clip_name(frames), src, float(e.get("fps", 10.0)), None, tracks)
        res = score_clip(clip, {spec.name: scorer}, model_rate_hz)
        out[clip.name] = ClipScores(res.frames, {c: res.columns[c] for c in column})
    return out


def _box_only_clips(entry: Mapping[str, Any], tracks: Path) -> dict:
    """The ``TrackClip`` s of a box-only calibration entry. With ``n_frames`` (a clip of that many images,
    numbered from 1) every image is a frame of the clip, also before the first box, after the last and in a
    clip without any box: the frames its scores had when it was scored with its images."""
    import dataclasses

    from xen_core.inputs.tracks import read_tracks
    from xen_core.inputs.tracks.types import TrackClip

    n = entry.get("n_frames")
    fmt, size, fps = entry.get("tracks_format", "csv"), entry.get("image_size"), entry.get("fps")
    if n is None:
        return read_tracks(tracks, fmt, size, fps)
    rows = [line for line in tracks.read_text().splitlines()[1:] if line.strip()]
    if not rows:  # no box at all
        name = tracks.name.removesuffix(".tracks.csv").removesuffix(".csv")
        return {name: TrackClip(name, {f: {} for f in range(1, int(n) + 1)}, tuple(size), fps, first_image=1)}
    return {k: dataclasses.replace(c, boxes={f: c.boxes.get(f, {}) for f in range(1, int(n) + 1)}, first_image=1)
            for k, c in read_tracks(tracks, fmt, size, fps).items()}


def recalibrate_checkpoint(ck, scores: Mapping[str, ClipScores] | None = None, alpha: float | None = None,
                           lowpass_start: str | None = None, progress: bool = True,
                           cutoff_hz: float | None = None) -> Calibration:
    """A new calibration of ``ck``'s columns fitted on its calibration data (scored when ``scores`` is None).

    The low-pass settings and alpha of the checkpoint's calibration are kept unless overridden.
    """
    spec = get(ck.expert)
    old = ck.calibration
    scores = scores if scores is not None else score_calibration_data(ck, progress=progress)
    return calibrate_clips(scores, support=DEFAULT_SUPPORT, alpha=alpha or old.alpha or DEFAULT_ALPHA,
                           model_rate_hz=old.model_rate_hz, columns=list(spec.columns),
                           cutoff_hz=cutoff_hz or old.cutoff_hz,
                           order=old.lowpass_order, start=lowpass_start or old.lowpass_start,
                           lowpass=spec.lowpass, novelty=spec.novelty)


# ------------------------------------------------------------------ a user's own normal driving (xen calibrate)
VIDEO_SUFFIXES = (".mp4", ".avi", ".mov", ".mkv", ".webm")
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp")


def normal_clips(folder: str | Path, input_fps: float | None = None):
    """The normal clips of ``folder``: ``[EvalClip]`` (labels None).

    A clip is a video ``NAME.mp4`` (tracks, optional: ``NAME.tracks.csv`` next to it), or a sub-folder holding
    numbered images or exactly one video (tracks, optional: ``tracks.csv`` inside; rate of images:
    ``meta.json`` ``{"fps": ..}``, else ``input_fps``). Tracks are ``frame,track_id,label,x1,y1,x2,y2,score`` in
    pixels of the frames, frames numbered as the images (1-based for a video).

    Raises:
        XenError: No such folder, no clip in it, or an image folder without a known rate.
    """
    import json

    from xen_core.eval.datasets import EvalClip

    folder = Path(folder)
    if not folder.is_dir():
        raise XenError(f"{folder}: no such folder of normal clips")
    out = []
    for p in sorted(folder.iterdir()):
        if p.is_file() and p.suffix.lower() in VIDEO_SUFFIXES:
            tracks = p.with_name(p.stem + ".tracks.csv")
            out.append(EvalClip(p.stem, p, float(input_fps or 0) or 10.0, None, tracks if tracks.is_file() else None))
        elif p.is_dir():
            images = [q for q in p.iterdir() if q.suffix.lower() in IMAGE_SUFFIXES]
            videos = sorted(q for q in p.iterdir() if q.suffix.lower() in VIDEO_SUFFIXES)
            meta = p / "meta.json"
            fps = None
            if meta.is_file():
                try:
                    fps = json.loads(meta.read_text()).get("fps")
                except (json.JSONDecodeError, AttributeError) as e:
                    raise XenError(f"{meta}: not a JSON object with 'fps' ({e})") from None
            fps = fps or input_fps
            if images:
                src = p
                if not fps:
                    raise XenError(f"{p}: frame folder without a rate: add meta.json {{\"fps\": ..}} or pass --input-fps")
            elif len(videos) == 1:
                src = videos[0]
            else:
                continue  # not a clip (e.g. an output folder)
            tracks = p / "tracks.csv"
            out.append(EvalClip(p.name, src, float(fps or 10.0), None, tracks if tracks.is_file() else None))
    if not out:
        raise XenError(f"{folder}: no clip (videos, or folders of numbered images / one video)")
    return out


def score_normal_clips(clips, scorers: Mapping[str, Any], model_rate_hz: float = MODEL_RATE_HZ,
                       progress: bool = True) -> dict[str, ClipScores]:
    """Raw scores of the experts on normal clips, frame by frame (the box experts only on clips with tracks).

    Args:
        clips: ``[EvalClip]`` (:func:`normal_clips`).
        scorers: ``{expert: scorer}`` (:func:`xen_core.experts.offline.load_scorers`).
        model_rate_hz: Model rate in Hz.
        progress: A tqdm bar over the clips.

    Raises:
        XenError: When a box expert is asked for and no clip has tracks.
    """
    from tqdm import tqdm

    from xen_core.eval.evaluate import score_clip

    experts_of = normal_clip_experts(clips, list(scorers))
    out = {}
    for c in tqdm(clips, desc="score normal clips", unit="clip", disable=not progress):
        use = {n: scorers[n] for n in experts_of[c.name]}
        if use:
            out[c.name] = score_clip(c, use, model_rate_hz)
    return out


def normal_clip_experts(clips, names: Sequence[str]) -> dict[str, list[str]]:
    """``{clip: the experts of names to score it with}``: the box experts only on clips with tracks.

    Raises:
        XenError: When a box expert is asked for and no clip has tracks.
    """
    box_experts = [n for n in names if "boxes" in get(n).inputs]
    if box_experts and not any(c.tracks is not None for c in clips):
        raise XenError(f"{', '.join(box_experts)} need tracked boxes and no clip has tracks "
                       "(NAME.tracks.csv / tracks.csv, or a bag with a box topic); add them or choose --experts scene")
    return {c.name: [n for n in names if c.tracks is not None or n not in box_experts] for c in clips}
