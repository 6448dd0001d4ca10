"""Input helpers of the baselines: checking, resizing and converting a frame, and cutting a track clip to a source.

A baseline scores RGB uint8 HxWx3 frames at the model rate (:func:`valid_rgb`; a frame that fails it is counted
and skipped by the scorer), downscaled once to the model resolution with area interpolation (:func:`resize_rgb`,
in the scorers and in image training alike); :func:`restrict_tracks` keeps a track clip to the frame range of a
``PATH[@FPS][:FIRST-LAST]`` source.
"""
from __future__ import annotations

import cv2
import numpy as np
import torch

from xen_core.errors import XenError
from xen_core.inputs.tracks import TrackClip


def valid_rgb(rgb) -> bool:
    """True for an RGB uint8 HxWx3 array of at least 8x8 pixels."""
    return (isinstance(rgb, np.ndarray) and rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3
            and rgb.shape[0] >= 8 and rgb.shape[1] >= 8)


def resize_rgb(rgb: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """``rgb`` at ``size`` = (H, W) with area interpolation (a no-op copy when already that size)."""
    if rgb.shape[:2] == tuple(size):
        return rgb.copy()
    return cv2.resize(rgb, (size[1], size[0]), interpolation=cv2.INTER_AREA)


def to_tensor01(img: np.ndarray) -> torch.Tensor:
    """uint8 (..., H, W, 3) -> float (..., 3, H, W) in [0, 1]."""
    t = torch.from_numpy(np.ascontiguousarray(img)).float() / 255.0
    return t.movedim(-1, -3)


def restrict_tracks(clip: TrackClip, first: int | None, last: int | None, name: str) -> TrackClip:
    """A copy of ``clip`` kept to frames ``first..last``, renamed ``name``.

    Frames ``first`` and ``last`` are made present (possibly empty) so that the clip's frame range,
    and so the model-rate grid of :meth:`TrackClip.iter_frames`, matches the frames of the source.
    """
    lo = clip.first_frame if first is None else first
    hi = clip.last_frame if last is None else last
    boxes = {f: b for f, b in clip.boxes.items() if lo <= f <= hi}
    if not any(boxes.values()):
        raise XenError(f"{clip.source}: no box in frames {lo}-{hi}")
    boxes.setdefault(lo, {})
    boxes.setdefault(hi, {})
    return TrackClip(name, dict(sorted(boxes.items())), clip.image_size, clip.fps, clip.labels, clip.source,
                     first_image=lo)
