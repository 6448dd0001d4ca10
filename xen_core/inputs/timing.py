"""Subsampling a stream to the model rate by time stamp, not by frame count.

A 30 Hz camera feeding a 10 Hz model keeps every third frame only if its
stamps are regular. Stamps jitter and drop, so we keep the first frame at or
after each tick of a fixed grid ``t0 + k / model_rate_hz`` (with a tolerance of
a quarter of the tick interval for stamp jitter). The grid is anchored on the
first frame, so the kept rate equals the model rate on average, whatever the
input rate.
"""
from __future__ import annotations

import math

from xen_core import MODEL_RATE_HZ


class RateSubsampler:
    """Decide, frame by frame, whether a stamp is due at ``model_rate_hz``.

    Args:
        model_rate_hz: Target rate in Hz (the model rate). ``0`` or ``None`` keeps every frame.
        tolerance: Fraction of the tick interval by which a frame may come early.
        grid: Anchor the grid on multiples of the tick interval (``k / model_rate_hz``) instead of
            on the first frame. Online nodes use it, so that every node keeps the
            same stamps even when one of them missed the first frames; for a clip
            whose first stamp is 0 (offline) both anchors are the same.

    Attributes:
        interval_s: Seconds between two ticks of the grid (0: every frame is kept).
    """

    def __init__(self, model_rate_hz: float | None = MODEL_RATE_HZ, tolerance: float = 0.25,
                 grid: bool = False) -> None:
        self.interval_s = 0.0 if not model_rate_hz else 1.0 / float(model_rate_hz)
        self.tolerance = float(tolerance)
        self.grid = grid
        self.reset()

    def reset(self) -> None:
        """Forget the grid; the next frame is kept and anchors a new one."""
        self.next_due: float | None = None
        self.last: float | None = None

    def update(self, t: float) -> bool:
        """Return True when the frame stamped ``t`` (seconds) should be processed.

        A stamp earlier than the previous one (a bag loop, a clock reset)
        re-anchors the grid.
        """
        if self.last is not None and t < self.last:
            self.reset()
        self.last = t
        if self.interval_s == 0.0:
            return True
        if self.next_due is None:
            anchor = math.floor(t / self.interval_s + 1e-6) * self.interval_s if self.grid else t
            if anchor < t - 1e-9:
                self.next_due = anchor + self.interval_s  # the anchor itself is not a frame
            else:
                self.next_due = t + self.interval_s
                return True
        if t + self.tolerance * self.interval_s >= self.next_due:
            # Advance the grid past t so that a long gap does not trigger a burst.
            steps = max(1, math.floor((t + self.tolerance * self.interval_s - self.next_due) / self.interval_s) + 1)
            self.next_due += steps * self.interval_s
            return True
        return False
