"""Re-fit a checkpoint's calibration on its calibration data, without retraining (Sec. 5.1).

A checkpoint records the normal data its calibration was fitted on in ``meta["calibration_data"]``:
a list of entries ::

    {"frames": "normal_driving/road_highway_640x360_30fps.mp4"}           # video / frame folder
    {"frames": "normal_driving/camvid_0016E5_15fps", "fps": 15.0}          # frame folder and its rate
    {"frames": "udacity/solidWhiteRight.mp4", "tracks": "udacity/solidWhiteRight.tracks.csv"}
    {"tracks": "kitti_tracking/label_02/0000.txt", "tracks_format": "kitti"}  # boxes only

Relative paths are relative to the shared data folder (``../shared/data`` next to the repository, or
``$XEN_SHARED_DATA``). Checkpoints shipped before this key existed get :data:`FALLBACK_CALIBRATION_DATA`.
No entry may point into ``dad/``: those clips are the only real-crash evaluation and are never fitted on.

:func:`score_calibration_data` streams the checkpoint's own scorer (its public ``reset()`` /
``update(...)``) over that data frame by frame at the model rate, exactly as online;
:func:`recalibrate_checkpoint` fits a new :class:`~xen_core.scores.calibration.Calibration` on the scores.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from xen_core import LOWPASS_EXPERTS, MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.scores.calibration import DEFAULT_ALPHA, Calibration, calibrate_clips
from xen_core.scores.io import ClipScores
from xen_core.scores.lowpass import smooth_clip

REPO = Path(__file__).resolve().parents[2]

_KITTI = [{"tracks": f"kitti_tracking/label_02/{i:04d}.txt", "tracks_format": "kitti"} for i in range(13)]
_SCENE_NORMAL = [
    {"frames": "normal_driving/road_highway_640x360_30fps.mp4"},
    {"frames": "normal_driving/driving_highway_640x360_24fps.mp4"},
    {"frames": "normal_driving/kitti_raw_2011_09_26_10fps", "fps": 10.0},
    {"frames": "normal_driving/camvid_0016E5_15fps", "fps": 15.0},
]
_UDACITY = {"frames": "udacity/solidWhiteRight.mp4", "tracks": "udacity/solidWhiteRight.tracks.csv"}

#: Calibration data of the checkpoints shipped before ``meta["calibration_data"]`` existed: their training
#: clips, less every ``dad/`` clip (scene and the baselines were also calibrated on DAD frames 1-60; those are
#: left out here, as the DAD clips are the evaluation set).
FALLBACK_CALIBRATION_DATA: dict[str, list[dict[str, Any]]] = {
    "scene": _SCENE_NORMAL,
    "interaction": _KITTI,
    "behavior": _KITTI,
    "conv_ae": [*_SCENE_NORMAL, {"frames": _UDACITY["frames"]}],
    "anopred": [*_SCENE_NORMAL, {"frames": _UDACITY["frames"]}],
    "fol": [_UDACITY],
    "fol_ensemble": [_UDACITY],
}


def shared_data_root() -> Path:
    """``$XEN_SHARED_DATA`` or ``../shared/data`` next to the repository."""
    return Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))


def _resolve(path: str, root: Path) -> Path:
    p = Path(path)
    return p if p.is_absolute() else root / p


def calibration_data(ck, root: Path | None = None) -> list[dict[str, Any]]:
    """The calibration data entries of a checkpoint (its meta, else the fallback of its expert).

    Raises:
        XenError: When none is recorded or known, an entry is malformed or points into ``dad/``.
    """
    data = ck.meta.get("calibration_data") or FALLBACK_CALIBRATION_DATA.get(ck.expert)
    if not data:
        raise XenError(f"{ck.path or ck.expert}: no calibration_data in the checkpoint meta and no fallback "
                       f"for expert {ck.expert!r}")
    for e in data:
        if not isinstance(e, Mapping) or not (e.get("frames") or e.get("tracks")):
            raise XenError(f"{ck.path or ck.expert}: calibration_data entry {e!r} needs 'frames' or 'tracks'")
        for k in ("frames", "tracks"):
            if e.get(k) and "dad" in Path(str(e[k])).parts:
                raise XenError(f"{ck.path or ck.expert}: calibration_data {e[k]!r} is a DAD clip (evaluation only)")
    return [dict(e) for e in data]


def _scorer(ck):
    from xen_core.experts import get

    spec = get(ck.expert)
    cls = spec.scorer_class()
    if ck.path is None:
        raise XenError(f"{ck.expert}: checkpoint has no file to load the scorer from")
    return spec, cls.from_checkpoint(ck.path)


def score_calibration_data(ck, data: Sequence[Mapping[str, Any]] | None = None, root: Path | None = None,
                           rate: float = MODEL_RATE_HZ, progress: bool = True) -> dict[str, ClipScores]:
    """Raw scores of a checkpoint's scorer on its calibration data, ``{clip: ClipScores}`` (NaN = no score).

    Args:
        ck: A loaded :class:`xen_core.checkpoint.Checkpoint` (with its ``path``).
        data: Entries as in ``meta["calibration_data"]`` (default: :func:`calibration_data`).
        root: Folder relative paths are resolved against (default: :func:`shared_data_root`).
        rate: Model rate.
        progress: tqdm bars.
    """
    from tqdm import tqdm

    from xen_core.eval.datasets import EvalClip
    from xen_core.eval.evaluate import score_clip
    from xen_core.inputs.tracks import read_tracks, score_clips
    from xen_core.inputs.video import clip_name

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
            clips = read_tracks(tracks, e.get("tracks_format", "csv"), e.get("image_size"), e.get("fps"))
            res = score_clips(scorer, clips, column[0], rate)
            out.update(res)
            continue
        clip = EvalClip(clip_name(frames), frames, float(e.get("fps", 10.0)), None, tracks)
        if spec.fused:
            res = score_clip(clip, {spec.name: scorer}, rate)
        else:
            res = score_clip(clip, {}, rate, baselines={column[0]: scorer})
        out[clip.name] = ClipScores(res.frames, {c: res.columns[c] for c in column})
    return out


def fitted_signal(scores: Mapping[str, ClipScores], column: str, cal: Calibration) -> np.ndarray:
    """The pooled signal a calibration of ``column`` is fitted on: low-passed per clip for int/beh, NaN dropped."""
    pooled = []
    for c in scores.values():
        if column not in c.columns:
            continue
        v = c.columns[column]
        if column in LOWPASS_EXPERTS:
            v = smooth_clip(v, cal.fs, cal.lowpass_cutoff, cal.lowpass_order, cal.lowpass_start)
        pooled.append(v)
    v = np.concatenate(pooled) if pooled else np.array([])
    return v[np.isfinite(v)]


def fraction_above(scores: Mapping[str, ClipScores], cal: Calibration) -> dict[str, float]:
    """``{column: fraction of the fitted signal above its threshold}`` for every column of ``cal``."""
    out = {}
    for col, ec in cal.experts.items():
        v = fitted_signal(scores, col, cal)
        out[col] = float(np.mean(v > ec.threshold)) if len(v) else float("nan")
    return out


def recalibrate_checkpoint(ck, scores: Mapping[str, ClipScores] | None = None, alpha: float | None = None,
                           lowpass_start: str | None = None, progress: bool = True) -> Calibration:
    """A new calibration of ``ck``'s columns fitted on its calibration data (scored when ``scores`` is None).

    The low-pass settings and alpha of the checkpoint's calibration are kept unless overridden.
    """
    from xen_core.experts import get

    old = ck.calibration
    scores = scores if scores is not None else score_calibration_data(ck, progress=progress)
    return calibrate_clips(scores, alpha=alpha or old.alpha or DEFAULT_ALPHA, fs=old.fs,
                           experts=list(get(ck.expert).columns), cutoff=old.lowpass_cutoff, order=old.lowpass_order,
                           start=lowpass_start or old.lowpass_start)
