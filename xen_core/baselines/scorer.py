r"""The base classes of the baseline scorers, and scoring one clip with any of them.

Every baseline scorer (``conv_ae/scorer.py``, ``anopred/scorer.py``, ``fol/scorer.py``,
``fol_ensemble/scorer.py``) derives from :class:`BaselineScorer` and has

* ``column``: its score column (one of :data:`xen_core.experts.BASELINE_COLUMNS`) and checkpoint ``expert``;
* ``inputs``: what it scores from, a subset of ``("image", "box", "flow")``;
* ``calibration``: a :class:`~xen_core.scores.calibration.Calibration` holding ``column``, fitted with
  :func:`~xen_core.scores.calibration.calibrate_clips` on the scorer's own scores on its training clips;
* ``from_checkpoint(path_or_None)`` (None: the shipped ``xen_core/weights/<column>.pt``), ``reset()``
  and ``update(frame) -> {column: score or None}`` (None while not ready), the interface of every scorer
  (:class:`~xen_core.inputs.frame.Frame`).

``update`` passes the frame's image and boxes to ``score(rgb, boxes=None, flow=None) -> float | None``:
``rgb`` is the frame, RGB uint8 HxWx3, at the model rate; ``boxes`` ``{track_id: [cx, cy, w, h]}``
normalised; ``flow`` the flow from the previous model-rate frame to this one, (H, W, 2) in pixels of
that field (FOL computes it from the frames when None). A frame that is not an RGB uint8 image is counted in
``bad_frames`` and skipped (the stream goes on; it returns None for that frame).
"""
from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import torch

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.frames import valid_rgb
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.errors import XenError
from xen_core.experts.offline import clip_frames, score_frames
from xen_core.inputs.frame import Frame
from xen_core.scores.calibration import Calibration
from xen_core.scores.io import ClipScores


def load_weights(model: torch.nn.Module, state: Mapping, what: str, where: str) -> torch.nn.Module:
    """Load ``state`` into ``model`` (eval mode), or a one-line :class:`XenError` when it does not fit."""
    try:
        model.load_state_dict(dict(state))
    except (RuntimeError, KeyError, TypeError) as e:
        raise XenError(f"{where}: weights do not fit the {what} model ({str(e).splitlines()[0][:200]})") from None
    return model.eval()


class BaselineScorer:
    """Base of the four baseline scorers: calibration, meta, model rate, bad-frame count, loading."""

    column = ""
    inputs: tuple[str, ...] = ()

    def _init_common(self, calibration: Calibration | None, meta: dict | None) -> None:
        self.calibration = calibration or Calibration()
        self.meta = dict(meta or {})
        self.model_rate_hz = float(self.meta.get("model_rate_hz", MODEL_RATE_HZ))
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
                 model_rate_hz: float | None = None, progress: bool = False) -> ClipScores:
    """Score one clip frame by frame: ``ClipScores(frames, {scorer.column: values})`` (NaN = not ready).

    The frames drive the clock (:func:`xen_core.experts.offline.clip_frames` at the model rate) and each kept
    frame's boxes (by input frame number) go to the scorer, exactly as ``xen evaluate`` does.

    Args:
        scorer: Any baseline scorer.
        source: A frames folder / video, a ``PATH[@FPS][:FIRST-LAST]`` spec or a ``video.Source``.
        tracks: ``{frame: {track_id: box}}`` (``TrackClip.boxes``); None: no object.
        model_rate_hz: Model rate (default: the scorer's).
        progress: A tqdm bar over the frames.
    """
    frames = clip_frames(source, tracks or {}, model_rate_hz=model_rate_hz or scorer.model_rate_hz)
    return score_frames({scorer.column: scorer}, frames, progress=progress, desc=f"score {scorer.column}")
