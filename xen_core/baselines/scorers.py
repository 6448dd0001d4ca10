r"""Streaming scorers of the four baselines: one :meth:`update` per frame at the model rate.

Every scorer has

* ``column``: its score column (one of :data:`xen_core.BASELINES`) and checkpoint ``expert``;
* ``inputs``: what :meth:`update` needs, a subset of ``("image", "box", "flow")``;
* ``calibration``: a :class:`~xen_core.scores.calibration.Calibration` holding ``column``, fitted with
  :func:`~xen_core.scores.calibration.calibrate_clips` on the scorer's own scores on its training clips;
* ``from_checkpoint(path_or_None)`` (None: the shipped ``xen_core/weights/<column>.pt``), ``reset()``
  and ``update(rgb, boxes=None, flow=None) -> float | None`` (None while not ready).

``rgb`` is the frame, RGB uint8 HxWx3, at the model rate; ``boxes`` ``{track_id: [cx, cy, w, h]}``
normalised; ``flow`` the flow from the previous model-rate frame to this one, (H, W, 2) in pixels of
that field. FOL and FOL-Ensemble compute the flow themselves with :class:`~xen_core.inputs.flow.DISFlow`
(the default provider, as in training) from the previous frame when ``flow`` is None, so
``update(rgb, boxes)`` is enough. A frame that is not an RGB uint8 image is counted in
``bad_frames`` and skipped (the stream goes on; it returns None for that frame).

Readiness (frames counted from ``reset()``): Conv-AE from the 10th frame (T = 10), AnoPred and
FOL-Ensemble from the 5th (four past frames), FOL from the 3rd (two predictions of an object).
"""
from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Mapping, Sequence

import cv2
import numpy as np
import torch

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.anopred import AnoPredConfig, UNet, error_map, neg_psnr_from_map
from xen_core.baselines.conv_ae import ConvAE, ConvAEConfig, frame_scores
from xen_core.baselines.fol_ensemble import SIGMA_SCALE, fuse_maps, object_map
from xen_core.scores.calibration import Calibration
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.errors import XenError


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


def _load(model: torch.nn.Module, state: Mapping, what: str, where: str) -> torch.nn.Module:
    try:
        model.load_state_dict(dict(state))
    except (RuntimeError, KeyError, TypeError) as e:
        raise XenError(f"{where}: weights do not fit the {what} model ({str(e).splitlines()[0][:200]})") from None
    return model.eval()


class _Scorer:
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
        raise NotImplementedError

    def _check(self, rgb) -> bool:
        if valid_rgb(rgb):
            return True
        self.bad_frames += 1
        return False


class _ImageScorer(_Scorer):
    """An image baseline: one network built from its config dataclass (``MODEL(CONFIG.from_dict(...))``)."""

    MODEL: type = torch.nn.Module
    CONFIG: type = object

    def __init__(self, model: torch.nn.Module, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        self.model = model.eval()
        self.config = model.config
        self._init_common(calibration, meta)
        self.reset()

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint):
        return cls(ck.build(lambda cfg: cls.MODEL(cls.CONFIG.from_dict(cfg)), cls.column), ck.calibration, ck.meta)


class ConvAEScorer(_ImageScorer):
    """Conv-AE: pixel MSE of the reconstruction of frame t from the stack :math:`I_{t-9:t}`."""

    column = "conv_ae"
    inputs = ("image",)
    MODEL, CONFIG = ConvAE, ConvAEConfig

    def reset(self) -> None:
        """Start a new clip: forget the stack."""
        self.stack: deque[torch.Tensor] = deque(maxlen=self.config.frames)
        self.last_recon_error: float | None = None

    @torch.no_grad()
    def update(self, rgb: np.ndarray, boxes=None, flow=None) -> float | None:
        """Push frame t; once T frames are stacked, reconstruct and return the MSE of frame t."""
        if not self._check(rgb):
            return None
        self.stack.append(to_tensor01(resize_rgb(rgb, self.config.size)))
        if len(self.stack) < self.config.frames:
            return None
        x = torch.cat(list(self.stack), 0).unsqueeze(0)
        s = float(frame_scores(self.model(x), x)[0])
        self.last_recon_error = s
        return s


class AnoPredScorer(_ImageScorer):
    """AnoPred: :math:`-\\mathrm{PSNR}(\\hat I_t, I_t)`, :math:`\\hat I_t` predicted from :math:`I_{t-4:t-1}`.

    The prediction of the next frame is made as soon as frame t is in (so the next update only
    compares), as the scene expert's FFP does. ``last_error_map`` is the (H, W) squared-error map
    of the last scored frame (for FOL-Ensemble).
    """

    column = "anopred"
    inputs = ("image",)
    MODEL, CONFIG = UNet, AnoPredConfig

    def reset(self) -> None:
        """Start a new clip: forget the past frames and the pending prediction."""
        self.past: deque[torch.Tensor] = deque(maxlen=self.config.past)
        self._pred: torch.Tensor | None = None
        self.last_error_map: np.ndarray | None = None

    @torch.no_grad()
    def update(self, rgb: np.ndarray, boxes=None, flow=None) -> float | None:
        """Score frame t against the prediction made at t-1, then predict frame t+1."""
        if not self._check(rgb):
            return None
        x = to_tensor01(resize_rgb(rgb, self.config.size)) * 2.0 - 1.0
        score = None
        if self._pred is not None:
            err = error_map(self._pred, x.unsqueeze(0))
            self.last_error_map = err[0].numpy().astype(np.float64)
            score = float(neg_psnr_from_map(err)[0])
        else:
            self.last_error_map = None
        self.past.append(x)
        self._pred = (self.model(torch.cat(list(self.past), 0).unsqueeze(0))
                      if len(self.past) == self.config.past else None)
        return score


class FOLScorer(_Scorer):
    """FOL: the behavior expert's streaming scorer with a FOL model and ``score = "unscaled"``.

    Attributes:
        behavior: The wrapped :class:`~xen_core.experts.behavior.scorer.BehaviorScorer`.
        last_objects: ``[(box, s_i)]`` of the objects in the last score: the object's term of
            eq. (fol-anomaly-score) and its box at t (observed, else the mean prediction for t).
    """

    column = "fol"

    def __init__(self, model, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        from xen_core.experts.behavior.scorer import BehaviorScorer

        self.behavior = BehaviorScorer(model, Calibration(), meta, score="unscaled")
        self.config = model.config
        self.inputs = ("image", "box", "flow") if "flow" in self.config.inputs else ("box",)
        self.use_flow = "flow" in self.config.inputs
        self._flow = None
        if self.use_flow:
            from xen_core.inputs.flow import DISFlow

            self._flow = DISFlow()
        self._init_common(calibration, meta)
        self.reset()

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint) -> "FOLScorer":
        from xen_core.baselines.fol import model_from_config

        return cls(model_from_config(ck.config, ck.state_dict, str(ck.path or "checkpoint")), ck.calibration, ck.meta)

    @property
    def bad_boxes(self) -> int:
        return self.behavior.bad_boxes

    def reset(self) -> None:
        """Start a new clip: forget tracks, hidden states, predictions and the previous frame."""
        self.behavior.reset()
        self._prev: np.ndarray | None = None
        self.last_objects: list[tuple[np.ndarray, float]] = []

    def update(self, rgb: np.ndarray | None, boxes: Mapping[int, Sequence[float]] | None = None,
               flow: np.ndarray | None = None) -> float | None:
        """Score frame t (eq. fol-anomaly-score, unscaled), then predict t+1 .. t+10 of every object.

        Args:
            rgb: The frame (used for the DIS flow when ``flow`` is None; may be None for a box-only model).
            boxes: ``{track_id: [cx, cy, w, h]}`` normalised (None: no object).
            flow: Flow from the previous model-rate frame, (H, W, 2) pixels; computed when None.
        """
        from xen_core.experts.behavior.scorer import object_score
        from xen_core.inputs.tracks import sanitize_boxes

        ok = rgb is not None and self._check(rgb)
        if self.use_flow and flow is None and ok and self._prev is not None:
            flow = self._flow.compute(self._prev, rgb)
        if ok:
            self._prev = rgb
        beh = self.behavior
        t = beh.buffer.step + 1  # the step this update will be
        objs = []
        for tid in list(beh.preds):
            p = beh.predictions_for(tid, t)
            if len(p) >= 2:
                objs.append((tid, object_score(p, scaled=False), p.mean(0)))
        boxes = boxes or {}
        s = beh.update(boxes, flow=flow if self.use_flow else None)
        clean, _ = sanitize_boxes(boxes)
        self.last_objects = [(np.asarray(clean.get(tid, mean), np.float64), sc) for tid, sc, mean in objs]
        return s


class FOLEnsembleScorer(_Scorer):
    """FOL-Ensemble: mean of :math:`\\frac12(E_t/\\kappa_E + M_t/\\kappa_M)` (see :mod:`~xen_core.baselines.fol_ensemble`)."""

    column = "fol_ensemble"
    inputs = ("image", "box", "flow")

    def __init__(self, anopred: AnoPredScorer, fol: FOLScorer, kappa_err: float, kappa_obj: float,
                 sigma_scale: float = SIGMA_SCALE, calibration: Calibration | None = None,
                 meta: dict | None = None) -> None:
        if not (kappa_err > 0 and kappa_obj > 0):
            raise XenError(f"fol_ensemble scales must be > 0, got {kappa_err}, {kappa_obj}")
        self.anopred, self.fol = anopred, fol
        self.kappa_err, self.kappa_obj, self.sigma_scale = float(kappa_err), float(kappa_obj), float(sigma_scale)
        self._init_common(calibration, meta)
        self.reset()

    @classmethod
    def from_parts(cls, config: Mapping, state: Mapping, calibration: Calibration | None = None,
                   meta: dict | None = None, where: str = "checkpoint") -> "FOLEnsembleScorer":
        from xen_core.baselines.fol import model_from_config

        try:
            ap_cfg = AnoPredConfig.from_dict(config["anopred"])
            sub = {p: {k[len(p) + 1:]: v for k, v in state.items() if k.startswith(p + ".")} for p in ("anopred", "fol")}
            unet = _load(UNet(ap_cfg), sub["anopred"], "anopred", where)
            fol = model_from_config(config["fol"], sub["fol"], where)
            return cls(AnoPredScorer(unet), FOLScorer(fol), float(config["kappa_err"]), float(config["kappa_obj"]),
                       float(config.get("sigma_scale", SIGMA_SCALE)), calibration, meta)
        except (KeyError, TypeError) as e:
            raise XenError(f"{where}: not a fol_ensemble config ({type(e).__name__}: {e})") from None

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint) -> "FOLEnsembleScorer":
        return cls.from_parts(ck.config, ck.state_dict, ck.calibration, ck.meta, str(ck.path or "checkpoint"))

    def reset(self) -> None:
        """Start a new clip (both parts)."""
        self.anopred.reset()
        self.fol.reset()
        self.last_map: np.ndarray | None = None

    def update(self, rgb: np.ndarray, boxes: Mapping[int, Sequence[float]] | None = None,
               flow: np.ndarray | None = None) -> float | None:
        """Update AnoPred and FOL with frame t and return the fused map's mean (None until AnoPred scores)."""
        ok = self._check(rgb)
        a = self.anopred.update(rgb) if ok else None
        self.fol.update(rgb if ok else None, boxes, flow)
        if a is None:
            return None
        err = self.anopred.last_error_map
        obj = object_map(self.fol.last_objects, err.shape, self.sigma_scale)
        self.last_map = fuse_maps(err, obj, self.kappa_err, self.kappa_obj)
        return float(self.last_map.mean())


#: Column -> scorer class, for ``xen evaluate --variants ...,conv_ae,anopred,fol,fol_ensemble``.
SCORERS = {"conv_ae": ConvAEScorer, "anopred": AnoPredScorer, "fol": FOLScorer, "fol_ensemble": FOLEnsembleScorer}


def score_source(scorer, source, tracks: Mapping[int, Mapping[int, Sequence[float]]] | None = None,
                 rate: float | None = None, progress: bool = False):
    """Score one clip frame by frame: ``ClipScores(frames, {scorer.column: values})`` (NaN = not ready).

    The frames drive the clock (:func:`xen_core.inputs.video.iter_frames` at the model rate) and each kept
    frame's boxes (by input frame number) go to the scorer, exactly as ``xen evaluate`` does.

    Args:
        scorer: Any scorer of :data:`SCORERS`.
        source: A frames folder / video, a ``PATH[@FPS][:FIRST-LAST]`` spec or a ``video.Source``.
        tracks: ``{frame: {track_id: box}}`` (``TrackClip.boxes``); None: no object.
        rate: Model rate (default: the scorer's).
        progress: A tqdm bar over the frames.
    """
    from tqdm import tqdm

    from xen_core.scores.io import ClipScores
    from xen_core.inputs.video import iter_frames

    scorer.reset()
    frames, values = [], []
    for fr in tqdm(iter_frames(source, rate=rate or scorer.rate), desc=f"score {scorer.column}", unit="frame",
                   disable=not progress, leave=False):
        s = scorer.update(fr.rgb, (tracks or {}).get(fr.number, {}))
        frames.append(fr.number)
        values.append(np.nan if s is None else float(s))
    return ClipScores(np.array(frames, np.int64), {scorer.column: np.array(values, float)})
