r"""Streaming FOL scorer: the behavior expert's scorer with a FOL model and the unscaled STD score."""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from xen_core.baselines.scorer import BaselineScorer
from xen_core.baselines.fol.model import model_from_config
from xen_core.checkpoint import Checkpoint
from xen_core.experts.behavior.scorer import BehaviorScorer, object_score
from xen_core.inputs.flow import DISFlow, FlowStream
from xen_core.inputs.tracks import sanitize_boxes
from xen_core.scores.calibration import Calibration


class FOLScorer(BaselineScorer):
    """FOL: the behavior expert's streaming scorer with a FOL model and ``score = "unscaled"``.

    With a box+flow model the flow is computed with :class:`~xen_core.inputs.flow.DISFlow` (the
    default provider, as in training) from the previous frame when ``flow`` is None, so
    ``update(frame)`` (its image and boxes) is enough. Ready from the 3rd frame (two predictions of an object).

    Attributes:
        behavior: The wrapped :class:`~xen_core.experts.behavior.scorer.BehaviorScorer`.
        last_objects: ``[(box, s_i)]`` of the objects in the last score: the object's term of
            eq. (fol-anomaly-score) and its box at t (observed, else the mean prediction for t).
    """

    column = "fol"

    def __init__(self, model, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        self.behavior = BehaviorScorer(model, Calibration(), meta, score="unscaled")
        self.config = model.config
        self.use_flow = "flow" in self.config.inputs
        self.inputs = ("image", "box", "flow") if self.use_flow else ("box",)
        self._flows = FlowStream(DISFlow()) if self.use_flow else None
        self._init_common(calibration, meta)
        self.reset()

    @property
    def frame_inputs(self) -> tuple[str, ...]:
        """The boxes, and the image of a box+flow model (its DIS flow is computed here)."""
        return ("boxes", "image") if self.use_flow else ("boxes",)

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint) -> "FOLScorer":
        """Rebuild the FOL network from the checkpoint."""
        return cls(model_from_config(ck.config, ck.state_dict, str(ck.path or "checkpoint")), ck.calibration, ck.meta)

    @property
    def bad_boxes(self) -> int:
        """Boxes the behavior scorer dropped as invalid."""
        return self.behavior.bad_boxes

    def reset(self) -> None:
        """Start a new clip: forget tracks, hidden states, predictions and the previous frame."""
        self.behavior.reset()
        if self._flows is not None:
            self._flows.reset()
        self.last_objects: list[tuple[np.ndarray, float]] = []

    def score(self, rgb: np.ndarray | None, boxes: Mapping[int, Sequence[float]] | None = None,
               flow: np.ndarray | None = None) -> float | None:
        """Score frame t (eq. fol-anomaly-score, unscaled), then predict t+1 .. t+10 of every object.

        Args:
            rgb: The frame (used for the DIS flow when ``flow`` is None; may be None for a box-only model).
            boxes: ``{track_id: [cx, cy, w, h]}`` normalised (None: no object).
            flow: Flow from the previous model-rate frame, (H, W, 2) pixels; computed when None.
        """
        ok = rgb is not None and self._check(rgb)
        own = self._flows.update(rgb if ok else None) if self._flows is not None else None
        flow = own if flow is None else flow
        beh = self.behavior
        t = beh.buffer.step + 1  # the step this update will be
        objs = []
        for tid in list(beh.preds):
            p = beh.predictions_for(tid, t)
            if len(p) >= 2:
                objs.append((tid, object_score(p, scaled=False), p.mean(0)))
        boxes = boxes or {}
        s = beh.score(boxes, flow=flow if self.use_flow else None)
        clean, _ = sanitize_boxes(boxes)
        self.last_objects = [(np.asarray(clean.get(tid, mean), np.float64), sc) for tid, sc, mean in objs]
        return s
