r"""Streaming behavior score :math:`s^{beh}_t` (Sec. 4.3).

Per step (one frame at the model rate), for time :math:`t`:

1. the :class:`~xen_core.inputs.tracks.TrackBuffer` adds the frame's boxes (bad ones dropped and counted);
2. **score**: each remembered object has the predictions :math:`\hat X_{t|t-k}`, :math:`1 \le k \le \delta`,
   made at earlier steps. Footnote cases: within the first :math:`\delta` steps of a track only
   :math:`t - 1` exist (objects count from ``config.min_predictions`` predictions: 2 in the paper, the
   whole horizon :math:`\delta` in the shipped model, see :class:`BehaviorConfig`); :math:`\Delta t_{lost}` steps after the track was lost only
   :math:`\delta - \Delta t_{lost}` exist. An object counts in :math:`N` when it has at least 2
   predictions for :math:`t` (the STD of one value is 0 by construction and says nothing);
   lost objects keep counting while they do. Its term is
   :math:`\frac14 \sum_{\hat y} \mathrm{STD}(\hat y_{t|t-k})` (population STD over its predictions),
   divided by :math:`\lambda_{\hat h}`, the mean predicted height over the same predictions.
   ``score="unscaled"`` gives eq. (fol-anomaly-score) without the division (FOL baseline, Table 6 last row).
   :math:`s_t` is the mean over the :math:`N` objects; None (not observed) when :math:`N = 0` (deviation:
   the paper's 0 is a strongly "normal" observation after normalisation whenever no object is tracked).
3. **predict**: every object present at :math:`t` updates its encoder GRUs with :math:`X_t` (and
   :math:`f^{obj}_t`), hidden states carried since its first appearance (zeros then), and the decoder
   predicts :math:`\hat X_{t+1|t} .. \hat X_{t+\delta|t}` with the anchor :math:`X_t`; all present objects
   go through the network in one batch.

A track absent for more than :math:`\delta` steps is forgotten (no prediction of it is left); if it comes
back before, it continues with its hidden state (a short tracker gap), else it starts afresh.

On the scaling. The typeset equation for :math:`s^{beh}` multiplies by :math:`\lambda_{\hat h}`, but the text
derives the scaling from :math:`\mathrm{STD} = \sqrt\alpha\,\hat h` and asks for a score that does not depend on
the height, and Fig. (height-scaling) says a small object must score *higher* than a large one with the same
STD. Only a division does both, so we divide (the text is the authority where the two disagree).

Return value: None for the first two steps after ``reset()`` (no object can have two predictions yet) and
whenever no object has two predictions for the step, else a float. A None has one of two causes, told apart
by :attr:`BehaviorScorer.nothing_to_score`: the first ``min_predictions`` steps after ``reset()`` (the
expert is not ready: no track can be long enough yet), or no object in view with enough predictions (it
looked and found nothing to score: no track long enough, a fact about the scene, not a fault).
"""
from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import torch

from xen_core.experts.behavior.model import BehaviorConfig, BehaviorModel
from xen_core.experts.behavior.roi_align import roi_align_auto
from xen_core.scores.calibration import Calibration
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.errors import XenError
from xen_core.inputs.flow import DISFlow, FlowStream
from xen_core.inputs.frame import Frame
from xen_core.inputs.tracks import TrackBuffer

SCORE_MODES = ("scaled", "unscaled")


def flow_features(flow: np.ndarray | torch.Tensor, boxes: np.ndarray, roi: int = 5) -> torch.Tensor:
    """:math:`f^{obj}_t`: RoIAlign (roi x roi) of the flow field inside normalised boxes, flattened.

    Args:
        flow: (H, W, 2) flow in pixels of that field (DIS at 384x672 by default).
        boxes: (N, 4) normalised ``[cx, cy, w, h]``.
        roi: Bins per side.

    Returns:
        (N, 2 * roi * roi) float32, the flow in normalised image units (u / W, v / H), like the boxes.
    """
    f = torch.as_tensor(np.asarray(flow, dtype=np.float32)) if not torch.is_tensor(flow) else flow.float()
    if f.ndim != 3 or f.shape[2] != 2:
        raise ValueError(f"flow must be (H, W, 2), got {tuple(f.shape)}")
    h, w = f.shape[:2]
    b = torch.as_tensor(np.asarray(boxes, dtype=np.float32)).reshape(-1, 4)
    xyxy = torch.stack([(b[:, 0] - b[:, 2] / 2) * w, (b[:, 1] - b[:, 3] / 2) * h,
                        (b[:, 0] + b[:, 2] / 2) * w, (b[:, 1] + b[:, 3] / 2) * h], dim=1)
    field = f.permute(2, 0, 1) / torch.tensor([w, h], dtype=torch.float32)[:, None, None]
    return roi_align_auto(field, xyxy, roi).reshape(len(b), -1)


def object_score(preds: np.ndarray, scaled: bool = True) -> float:
    r"""One object's term: :math:`\frac14\sum_{\hat y}\mathrm{STD}(\hat y)` (/ :math:`\lambda_{\hat h}` when scaled).

    Args:
        preds: (n, 4) predictions for the same time step, ``n >= 2``.
    """
    std = preds.std(axis=0).sum() / 4.0
    return float(std / preds[:, 3].mean()) if scaled else float(std)


class BehaviorScorer:
    """Online behavior expert: one :meth:`update` per frame at the model rate.

    Args:
        model: A behavior model (eval mode).
        calibration: The checkpoint's calibration of its default score mode.
        meta: The checkpoint's meta.
        score: ``"scaled"`` (Xen, default from the config) or ``"unscaled"`` (FOL).
        backbone: The frozen MobileNetV2 trunk (loaded from the local weights file when the model
            needs images and none is given).

    Attributes:
        inputs: Modalities the model needs, e.g. ``("box",)``.
        bad_boxes: Cumulative count of dropped bad boxes.
        missing_inputs: Counts of steps where a needed flow / image was not given (zeros used instead).
        last_scores: ``{"scaled": s, "unscaled": s}`` of the last step (both are always computed).
        last_objects: Number N of objects in the last score.
        last_counts: ``{track_id: number of predictions for the last step}`` (footnote bookkeeping).
        last_object_scores: ``{track_id: its term of the last score}`` (objects with >= 2 predictions).
    """

    expert = "behavior"

    def __init__(self, model: BehaviorModel, calibration: Calibration | None = None, meta: dict | None = None,
                 score: str | None = None, backbone: torch.nn.Module | None = None) -> None:
        self.model = model.eval()
        self.config: BehaviorConfig = model.config
        self.score_mode = score or self.config.score
        if self.score_mode not in SCORE_MODES:
            raise XenError(f"behavior score must be one of {','.join(SCORE_MODES)}, got {self.score_mode!r}")
        self.calibration = calibration or Calibration()
        self.meta = meta or {}
        self.inputs = tuple(self.config.inputs)
        self.backbone = backbone
        if "image" in self.inputs and self.backbone is None:
            from xen_core.experts.behavior.backbone import load_backbone

            self.backbone = load_backbone()
        self.delta = self.config.delta
        self.min_predictions = max(2, int(getattr(self.config, "min_predictions", 2)))
        self.buffer = TrackBuffer(history=1, max_lost=self.delta)
        self.missing_inputs: Counter = Counter()
        self.flows = FlowStream(DISFlow())  # the flow input, as in training
        self.reset()

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None, score: str | None = None) -> "BehaviorScorer":
        """Load ``path`` or, when None, the shipped default ``xen_core/weights/behavior.pt``."""
        ck = resolve_checkpoint(path, "behavior")
        cal = ck.calibration
        if score and score != BehaviorConfig.from_dict(ck.config).score:
            other = ck.meta.get(f"calibration_{score}")
            cal = Calibration.from_dict(other, f"{ck.path}: calibration_{score}") if other else Calibration()
        return cls(model_from_checkpoint(ck), cal, ck.meta, score)

    @property
    def bad_boxes(self) -> int:
        return self.buffer.bad_boxes

    @property
    def bad_box_reasons(self) -> dict[str, int]:
        return dict(self.buffer.bad.counts)

    @property
    def frame_inputs(self) -> tuple[str, ...]:
        """What :meth:`update` reads from a frame: the boxes, and the image when the model uses flow or image."""
        return ("boxes", "image") if (self.model.use_flow or self.model.use_image) else ("boxes",)

    def reset(self) -> None:
        """Start a new clip: forget all tracks, hidden states, predictions and the previous image."""
        self.flows.reset()
        self.buffer.reset()
        self.h_box: dict[int, torch.Tensor] = {}
        self.h_flow: dict[int, torch.Tensor] = {}
        self.preds: dict[int, dict[int, np.ndarray]] = {}  # tid -> {step made: (delta, 4)}
        self.last_box: dict[int, tuple[int, np.ndarray]] = {}  # tid -> (step, box) for the velocity prior
        self.last_scores = {"scaled": None, "unscaled": None}
        self.last_objects = 0
        self.nothing_to_score = False  # the last None was "no object to score", not the warm-up
        self.last_counts: dict[int, int] = {}
        self.last_object_scores: dict[int, float] = {}

    def _forget(self, tid: int) -> None:
        for d in (self.h_box, self.h_flow, self.preds, self.last_box):
            d.pop(tid, None)

    def predictions_for(self, tid: int, step: int) -> np.ndarray:
        """(n, 4) predictions :math:`\\hat X_{step|s}` of a track made at earlier steps s (n <= delta)."""
        made = self.preds.get(tid, {})
        rows = [made[s][step - s - 1] for s in sorted(made) if 0 < step - s <= self.delta]
        return np.array(rows).reshape(-1, 4)

    def _embed_image(self, image: np.ndarray) -> torch.Tensor:
        from xen_core.experts.behavior.backbone import preprocess

        return self.model.embed_image(self.backbone(preprocess(image, self.config.image_size)))

    def update(self, frame: Frame) -> dict[str, float | None]:
        """Score one model-rate frame: ``{"beh": s_beh or None}``.

        The frame's boxes are the objects; with a flow model the DIS flow (``xen_core.inputs.flow.DISFlow``, as
        in training) is computed here from the previous frame's image to this one, and an image model embeds
        the frame's image. A missing image is counted in ``missing_inputs`` and zeros are used (:meth:`score`).
        """
        flow = self.flows.update(frame.image) if self.model.use_flow else None
        image = frame.image if self.model.use_image else None
        return {"beh": self.score(frame.boxes or {}, flow=flow, image=image)}

    @torch.no_grad()
    def score(self, boxes: Mapping[int, Sequence[float]], flow: np.ndarray | None = None,
              image: np.ndarray | None = None) -> float | None:
        """Score one frame, then predict the next delta steps of every present object.

        Args:
            boxes: ``{track_id: [cx, cy, w, h]}`` normalised.
            flow: (H, W, 2) DIS flow from the previous model-rate frame to this one, in pixels of the
                flow field (needed for ``flow``; zeros are used and counted when None).
            image: RGB uint8 (H, W, 3) of this frame (needed for ``image``; counted when None).

        Returns:
            None for the first two steps after ``reset()`` or with no object to score, else :math:`s^{beh}_t`.
        """
        up = self.buffer.update(boxes)
        t = up.step
        for tid in up.dropped:
            self._forget(tid)
        # 1. score time t from the predictions made before t
        scaled, unscaled = [], []
        self.last_counts = {}
        self.last_object_scores = {}
        for tid in list(self.preds):
            p = self.predictions_for(tid, t)
            self.last_counts[tid] = len(p)
            if len(p) >= self.min_predictions:
                scaled.append(object_score(p, True))
                unscaled.append(object_score(p, False))
                self.last_object_scores[tid] = scaled[-1] if self.score_mode == "scaled" else unscaled[-1]
            for s in [s for s in self.preds[tid] if t - s >= self.delta]:
                del self.preds[tid][s]  # not needed for any future step
        self.last_objects = len(scaled)
        self.last_scores = {"scaled": float(np.mean(scaled)) if scaled else None,
                            "unscaled": float(np.mean(unscaled)) if unscaled else None}
        # 2. encode X_t (and f_t) and predict t+1 .. t+delta for every present object, in one batch
        ids = sorted(up.boxes)
        if ids:
            x = torch.tensor(np.stack([up.boxes[i] for i in ids]), dtype=torch.float32)
            hb0, hf0 = self.model.init_state(1)
            hb = torch.cat([self.h_box.get(i, hb0) for i in ids])
            hf = torch.cat([self.h_flow.get(i, hf0) for i in ids]) if self.model.use_flow else None
            f = None
            if self.model.use_flow:
                if flow is None:
                    self.missing_inputs["flow"] += 1
                    f = torch.zeros(len(ids), self.config.flow_dim)
                else:
                    f = flow_features(flow, x.numpy(), self.config.roi)
            e = None
            if self.model.use_image:
                if image is None:
                    self.missing_inputs["image"] += 1
                else:
                    e = self._embed_image(image)
            prev = None
            if getattr(self.config, "velocity_prior", False) or self.config.box_input != "absolute":
                # X_{t-1} when the track was seen at t-1, else X_t (V_t = 0)
                prev = torch.tensor(np.stack([self.last_box[i][1] if self.last_box.get(i, (None,))[0] == t - 1
                                              else up.boxes[i] for i in ids]), dtype=torch.float32)
                for i in ids:
                    self.last_box[i] = (t, np.asarray(up.boxes[i], np.float32))
            hb, hf = self.model.encode(x if prev is None else self.model.box_features(x, prev), f, hb, hf)
            if not getattr(self.config, "velocity_prior", False):
                prev = None  # the decoder's constant-velocity anchor is off
            pred = (self.model.decode(x, hb, hf, e) if prev is None else
                    self.model.decode(x, hb, hf, e, prev)).numpy().astype(np.float64)
            for n, i in enumerate(ids):
                self.h_box[i] = hb[n:n + 1]
                if hf is not None:
                    self.h_flow[i] = hf[n:n + 1]
                self.preds.setdefault(i, {})[t] = pred[n]
        self.nothing_to_score = t >= self.min_predictions and self.last_scores[self.score_mode] is None
        if t < 2:
            return None
        return self.last_scores[self.score_mode]


def model_from_checkpoint(ck: Checkpoint) -> BehaviorModel:
    """Rebuild the behavior model of a checkpoint (XenError on a mismatch)."""
    return ck.build(lambda cfg: BehaviorModel(BehaviorConfig.from_dict(cfg)), "behavior")
