r"""Temporal novelty: a score relative to its own recent past (online adaptation; a deviation from the paper).

The KDE normalisation of Sec. 5.1 (eq. score-normalization) describes a score on the normal driving it was
fitted on. Through another camera, or another tracker, the level of a score moves with the camera (texture,
blur, exposure, compression, the tracker's jitter on its boxes) more than with the event. What a camera does
to every frame it does to the frames before too, so the difference to the recent past cancels it:

.. math::
    d_t = x_t - \operatorname{median}\{x_k : t - W \le k \le t - g,\ x_k \text{ scored}\},

over a window of :math:`W` steps that ends :math:`g` steps before now (the gap keeps the onset of an event
out of its own reference), once at least :math:`m` scored values are in it (None until then: not ready). A step
is one model-rate frame, scored or not. A value whose novelty is above ``freeze_above`` is not added to the
history, and the window stops moving while it is, so that an anomaly does not become the reference of its own continuation: the normaliser freezes it
while the expert's own smoothed score is above its threshold (:class:`xen_core.scores.normalizer.ScoreNormalizer`).

The calibration is fitted on :math:`d_t` of normal clips (``Calibration.novelty_columns``), without freezing.
"""
from __future__ import annotations

from collections import deque
from typing import Iterable

import numpy as np

from xen_core.errors import XenError

#: Default window, gap and minimum history, in seconds.
WINDOW_S, GAP_S, MIN_HISTORY_S = 2.0, 0.5, 1.0


class RunningMedianNovelty:
    """:math:`d_t = x_t - \\operatorname{median}(\\text{history})`, stepped one sample at a time.

    Args:
        window: W, steps.
        gap: g, steps (0 <= g < W).
        min_history: m, scored values needed in the window.
    """

    def __init__(self, window: int, gap: int, min_history: int) -> None:
        if not (0 <= gap < window) or min_history < 1 or min_history > window - gap + 1:
            raise XenError(f"novelty: need 0 <= gap < window and 1 <= min_history <= window - gap + 1, got "
                           f"window {window}, gap {gap}, min_history {min_history}")
        self.window, self.gap, self.min_history = int(window), int(gap), int(min_history)
        self.reset()

    @classmethod
    def from_seconds(cls, model_rate_hz: float, window_s: float = WINDOW_S, gap_s: float = GAP_S,
                     min_history_s: float = MIN_HISTORY_S) -> "RunningMedianNovelty":
        """Window, gap and minimum history in seconds at the model rate ``model_rate_hz`` (rounded to steps)."""
        return cls(int(round(window_s * model_rate_hz)), int(round(gap_s * model_rate_hz)),
                   int(round(min_history_s * model_rate_hz)))

    def reset(self) -> None:
        self.step = 0
        self.hist: deque[tuple[int, float]] = deque()

    def update(self, x: float | None, freeze_above: float | None = None) -> float | None:
        """One step: ``d_t`` of ``x`` (None when ``x`` is None/NaN or the history is too short).

        ``x`` joins the history unless it is missing or its ``d_t`` is above ``freeze_above``: then the step is
        frozen, and the window does not move either (a long anomaly keeps the reference from before it)."""
        t = self.step
        while self.hist and self.hist[0][0] < t - self.window:
            self.hist.popleft()
        if x is None or not np.isfinite(x):
            self.step += 1
            return None
        ref = [v for k, v in self.hist if k <= t - self.gap]
        d = float(x) - float(np.median(ref)) if len(ref) >= self.min_history else None
        if freeze_above is None or d is None or d <= freeze_above:
            self.hist.append((t, float(x)))
            self.step += 1
        return d


def novelty_clip(values: Iterable[float], model_rate_hz: float, window_s: float = WINDOW_S, gap_s: float = GAP_S,
                 min_history_s: float = MIN_HISTORY_S) -> np.ndarray:
    """:class:`RunningMedianNovelty` over one clip from a reset (NaN = missing in and not ready out)."""
    f = RunningMedianNovelty.from_seconds(model_rate_hz, window_s, gap_s, min_history_s)
    out = [f.update(None if not np.isfinite(v) else float(v)) for v in np.asarray(list(values), float)]
    return np.array([np.nan if v is None else v for v in out], dtype=float)
