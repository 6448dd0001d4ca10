r"""What the four baselines share: frame helpers, the scorer base classes and clip scoring.

Every baseline scorer (``conv_ae/scorer.py``, ``anopred/scorer.py``, ``fol/scorer.py``,
``fol_ensemble/scorer.py``) derives from :class:`BaselineScorer` and has

* ``column``: its score column (one of :data:`xen_core.experts.BASELINE_COLUMNS`) and checkpoint ``expert``;
* ``inputs``: what :meth:`update` needs, a subset of ``("image", "box", "flow")``;
* ``calibration``: a :class:`~xen_core.scores.calibration.Calibration` holding ``column``, fitted with
  :func:`~xen_core.scores.calibration.calibrate_clips` on the scorer's own scores on its training clips;
* ``from_checkpoint(path_or_None)`` (None: the shipped ``xen_core/weights/<column>.pt``), ``reset()``
  and ``update(rgb, boxes=None, flow=None) -> float | None`` (None while not ready).

``rgb`` is the frame, RGB uint8 HxWx3, at the model rate; ``boxes`` ``{track_id: [cx, cy, w, h]}``
normalised; ``flow`` the flow from the previous model-rate frame to this one, (H, W, 2) in pixels of
that field. A frame that is not an RGB uint8 image is counted in ``bad_frames`` and skipped (the
stream goes on; it returns None for that frame).

Image training (Conv-AE, AnoPred) is :mod:`xen_core.baselines.image_training`.

Imports flow one way: this module imports no baseline; ``conv_ae``, ``anopred``, ``fol`` import it;
``fol_ensemble`` imports ``anopred`` and ``fol``.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Mapping, Sequence

import cv2
import numpy as np
import torch

from xen_core import MODEL_RATE_HZ
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.complexity import count_macs_both, count_params
from xen_core.errors import XenError
from xen_core.experts.offline import clip_frames, score_frames
from xen_core.inputs.frame import Frame
from xen_core.inputs.tracks import TrackClip
from xen_core.scores.calibration import Calibration
from xen_core.scores.io import ClipScores


# ------------------------------------------------------------------------------------------ frames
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


def load_state(model: torch.nn.Module, state: Mapping, what: str, where: str) -> torch.nn.Module:
    """Load ``state`` into ``model`` (eval mode), or a one-line :class:`XenError` when it does not fit."""
    try:
        model.load_state_dict(dict(state))
    except (RuntimeError, KeyError, TypeError) as e:
        raise XenError(f"{where}: weights do not fit the {what} model ({str(e).splitlines()[0][:200]})") from None
    return model.eval()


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


# ------------------------------------------------------------------------------------------ scorers
class BaselineScorer:
    """Base of the four baseline scorers: calibration, meta, model rate, bad-frame count, loading."""

    column = ""
    inputs: tuple[str, ...] = ()

    def _init_common(self, calibration: Calibration | None, meta: dict | None) -> None:
        self.calibration = calibration or Calibration()
        self.meta = dict(meta or {})
        self.rate = float(self.meta.get("rate_hz", MODEL_RATE_HZ))
        self.bad_frames = 0

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None):
        """Load ``path`` or, when None, the shipped ``xen_core/weights/<column>.pt``."""
        return cls.from_checkpoint_obj(resolve_checkpoint(path, cls.column))

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint):  # pragma: no cover - overridden
        """The scorer of a loaded checkpoint."""
        raise NotImplementedError

    def update(self, frame: Frame) -> dict[str, float | None]:
        """Score one model-rate frame (its image, and its boxes for the box baselines): ``{column: score}``."""
        return {self.column: self.score(frame.image, frame.boxes)}

    def score(self, rgb, boxes=None, flow=None) -> float | None:  # pragma: no cover - overridden
        """The baseline's score of frame t from its image (and boxes, flow); None while not ready."""
        raise NotImplementedError

    def _check(self, rgb) -> bool:
        if valid_rgb(rgb):
            return True
        self.bad_frames += 1
        return False


class ImageScorer(BaselineScorer):
    """An image baseline: one network built from its config dataclass (``MODEL(CONFIG.from_dict(...))``)."""

    MODEL: type = torch.nn.Module
    CONFIG: type = object

    def __init__(self, model: torch.nn.Module, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        self.model = model.eval()
        self.config = model.config
        self._init_common(calibration, meta)
        self.reset()

    def reset(self) -> None:  # pragma: no cover - overridden
        """Start a new clip."""
        raise NotImplementedError

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint):
        """Rebuild the network from the checkpoint's config and weights."""
        return cls(ck.build(lambda cfg: cls.MODEL(cls.CONFIG.from_dict(cfg)), cls.column), ck.calibration, ck.meta)


def score_source(scorer, source, tracks: Mapping[int, Mapping[int, Sequence[float]]] | None = None,
                 rate: float | None = None, progress: bool = False) -> ClipScores:
    """Score one clip frame by frame: ``ClipScores(frames, {scorer.column: values})`` (NaN = not ready).

    The frames drive the clock (:func:`xen_core.experts.offline.clip_frames` at the model rate) and each kept
    frame's boxes (by input frame number) go to the scorer, exactly as ``xen evaluate`` does.

    Args:
        scorer: Any baseline scorer.
        source: A frames folder / video, a ``PATH[@FPS][:FIRST-LAST]`` spec or a ``video.Source``.
        tracks: ``{frame: {track_id: box}}`` (``TrackClip.boxes``); None: no object.
        rate: Model rate (default: the scorer's).
        progress: A tqdm bar over the frames.
    """
    frames = clip_frames(source, tracks or {}, model_rate_hz=rate or scorer.rate)
    return score_frames({scorer.column: scorer}, frames, progress=progress, desc=f"score {scorer.column}")


def profile_row(model: str, profile: str, build: Callable[[], torch.nn.Module],
                inputs: Callable[[], tuple[torch.Tensor, ...]], paper: tuple[int, int], note: str) -> dict:
    """Params and MACs of one profile of an image baseline, next to its row of Table 7.

    ``flops`` is :func:`xen_core.complexity.count_macs` in the ``"output"`` convention (ConvTranspose2d counted
    per output position), which reproduces Table 7; the note gives the ``"input"`` count too.

    Args:
        model: Its score column (``conv_ae``).
        profile: The profile name (``paper``, ``edge``).
        build: Builds the network of that profile.
        inputs: Its forward's inputs (batch 1).
        paper: Table 7's ``(params, flops)``.
        note: What the profile is (frames, size, widths).
    """
    macs = count_macs_both(build, inputs)
    return {"model": model, "profile": profile, "params": count_params(build()), "flops": float(macs["output"]),
            "paper_params": paper[0], "paper_flops": paper[1],
            "note": f"{note}; flops = MACs per frame with ConvTranspose2d counted per output position (the "
                    f"convention that reproduces Table 7); per input position it is {macs['input'] / 1e9:.2f}G."}
