r"""Streaming interaction score :math:`s^{int}_t` (Sec. 4.2).

Per step (one frame at the model rate):

1. the :class:`~xen_core.inputs.tracks.TrackBuffer` adds the frame's boxes (bad ones dropped and counted);
2. every pair of tracks present in all :math:`T_{int}` frames of the window ``t - T_int + 1 .. t`` gets its
   distance score :math:`ds^{ij}` (eq. distance score);
3. the priority queue keeps the :math:`N_{max} = 20` pairs with the lowest :math:`ds^{ij}`
   (ties broken by track IDs, so the choice is deterministic);
4. all queued pairs go through the GRU-AE in one batch; :math:`L^{ij}_{int}` (eq. im-loss) is each pair's score;
5. :math:`s^{int}_t` is their mean; None (not observed) when no pair is present for the whole window.
   Deviation: the paper's 0 there is, through the calibration's point mass, a strongly "normal"
   observation (about -1.6σ) whenever the road is empty, which biases the fused score low.

A None has one of two causes, told apart by :attr:`InteractionScorer.nothing_to_score`: the first
:math:`T_{int} - 1` frames after ``reset()`` (the expert is not ready: no window yet) or a window without a
pair of tracks (it looked and found nothing to score: a fact about the scene, not a fault).

The raw score is returned; the 0.2 Hz Butterworth low-pass is applied by the fusion
(and by the calibration), not here.
"""
from __future__ import annotations

import heapq
from pathlib import Path
from typing import Iterator, Mapping, Sequence

import numpy as np
import torch

from xen_core.scores.calibration import Calibration
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.experts.interaction.model import GRUAE, InteractionConfig
from xen_core.inputs.frame import Frame
from xen_core.inputs.tracks import TrackBuffer


def distance_score(a: np.ndarray, b: np.ndarray) -> float:
    r""":math:`ds^{ij} = \min_k |c^{x,i}_k - c^{x,j}_k| - (w^i_k + w^j_k)/2 + |c^{y,i}_k - c^{y,j}_k| - (h^i_k + h^j_k)/2`.

    Args:
        a, b: (T, 4) windows ``[cx, cy, w, h]`` of the two tracks.
    """
    d = (np.abs(a[:, 0] - b[:, 0]) - (a[:, 2] + b[:, 2]) / 2
         + np.abs(a[:, 1] - b[:, 1]) - (a[:, 3] + b[:, 3]) / 2)
    return float(d.min())


def select_pairs(windows: Mapping[int, np.ndarray], n_max: int) -> list[tuple[float, int, int]]:
    """The priority queue of a window: at most ``n_max`` pairs with the lowest distance score.

    Args:
        windows: ``{track_id: (T, 4)}`` of the tracks present for the whole window.
        n_max: Capacity :math:`N_{max}`.

    Returns:
        ``[(ds, i, j)]`` in ascending ``ds`` (then ``i``, ``j``), with ``i`` the track whose box centre is
        left of the other's at the first step of the window (canonical pair order; ties by ID).
    """
    ids = sorted(windows)
    heap: list[tuple[float, int, int]] = []
    for n, i in enumerate(ids):
        for j in ids[n + 1:]:
            a, b = windows[i], windows[j]
            first, second = (i, j) if (a[0, 0], i) <= (b[0, 0], j) else (j, i)
            item = (-distance_score(a, b), -first, -second)  # max-heap of the n_max smallest
            if len(heap) < n_max:
                heapq.heappush(heap, item)
            elif item > heap[0]:
                heapq.heapreplace(heap, item)
    return sorted((-d, -i, -j) for d, i, j in heap)


def pair_array(windows: Mapping[int, np.ndarray], pairs: Sequence[tuple[float, int, int]]) -> np.ndarray:
    """(P, T, 8) float32 inputs ``[X^i_k, X^j_k]`` of the queued pairs."""
    if not pairs:
        t = next(iter(windows.values())).shape[0] if windows else 0
        return np.zeros((0, t, 8), np.float32)
    return np.stack([np.concatenate([windows[i], windows[j]], axis=1) for _, i, j in pairs]).astype(np.float32)


class PairWindows:
    """Streaming window bookkeeping shared by the scorer and the training-set builder.

    ``update(boxes)`` returns None while fewer than ``t_int`` frames were seen, else the
    ``(pairs, x)`` of this window (possibly empty).
    """

    def __init__(self, t_int: int = 3, n_max: int = 20) -> None:
        self.t_int, self.n_max = int(t_int), int(n_max)
        self.buffer = TrackBuffer(history=self.t_int, max_lost=0)

    def reset(self) -> None:
        self.buffer.reset()

    def update(self, boxes: Mapping[int, Sequence[float]]):
        up = self.buffer.update(boxes)
        if up.step + 1 < self.t_int:
            return None
        windows = {t: w for t in self.buffer.present() if (w := self.buffer.window(t, self.t_int)) is not None}
        pairs = select_pairs(windows, self.n_max)
        return pairs, pair_array(windows, pairs)


def iter_pair_windows(frames: Iterator[Mapping[int, Sequence[float]]], t_int: int = 3,
                      n_max: int = 20) -> Iterator[np.ndarray]:
    """The (P, T, 8) queued pair windows of a clip, frame by frame (the training samples)."""
    pw = PairWindows(t_int, n_max)
    for boxes in frames:
        out = pw.update(boxes)
        if out is not None and len(out[0]):
            yield out[1]


class InteractionScorer:
    """Online interaction expert: one :meth:`update` per model-rate frame.

    Args:
        model: A GRU-AE (put in eval mode).
        calibration: The checkpoint's calibration (``Calibration()`` when none).
        meta: The checkpoint's meta data.

    Attributes:
        bad_boxes: Cumulative count of dropped bad boxes (never reset).
        last_pairs: ``[(i, j, ds, L_int)]`` scored at the last step.
        nothing_to_score: True when the last step had a whole window but no pair of tracks in it (its None
            means "nothing to score"); False when it scored or was not ready (fewer than T_int frames).
    """

    expert = "interaction"
    frame_inputs = ("boxes",)

    def __init__(self, model: GRUAE, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        self.model = model.eval()
        self.config: InteractionConfig = model.config
        self.calibration = calibration or Calibration()
        self.meta = meta or {}
        self.windows = PairWindows(self.config.t_int, self.config.n_max)
        self.last_pairs: list[tuple[int, int, float, float]] = []
        self.nothing_to_score = False

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None) -> "InteractionScorer":
        """Load ``path`` or, when None, the shipped default ``xen_core/weights/interaction.pt``."""
        ck = resolve_checkpoint(path, "interaction")
        return cls(model_from_checkpoint(ck), ck.calibration, ck.meta)

    @property
    def bad_boxes(self) -> int:
        return self.windows.buffer.bad_boxes

    @property
    def bad_box_reasons(self) -> dict[str, int]:
        return dict(self.windows.buffer.bad.counts)

    def reset(self) -> None:
        """Start a new clip: forget all tracks."""
        self.windows.reset()
        self.last_pairs = []
        self.nothing_to_score = False

    def update(self, frame: Frame) -> dict[str, float | None]:
        """Score one model-rate frame from its boxes: ``{"int": s_int or None}`` (see :meth:`score`)."""
        return {"int": self.score(frame.boxes or {})}

    @torch.no_grad()
    def score(self, boxes: Mapping[int, Sequence[float]]) -> float | None:
        """Score one frame. ``boxes``: ``{track_id: [cx, cy, w, h]}`` normalised.

        Returns:
            None while fewer than T_int frames were seen since ``reset()`` or when no pair of tracks is
            present for the whole window (nothing to score: not observed); else :math:`s^{int}_t`.
        """
        out = self.windows.update(boxes)
        self.nothing_to_score = out is not None and not out[0]
        if out is None or self.nothing_to_score:
            self.last_pairs = []
            return None
        pairs, x = out
        losses = self.model.pair_loss(torch.from_numpy(x)).numpy().astype(float)  # one batch for all pairs
        self.last_pairs = [(i, j, d, float(v)) for (d, i, j), v in zip(pairs, losses)]
        return float(losses.mean())


def model_from_checkpoint(ck: Checkpoint) -> GRUAE:
    """Rebuild the GRU-AE of a checkpoint (XenError on a config or weights mismatch)."""
    return ck.build(lambda cfg: GRUAE(InteractionConfig.from_dict(cfg)), "interaction")
