"""Alarm gating for planners, on top of the paper's rule (ROS-free, streaming).

* ``threshold`` (default, the paper's rule, Sec. 5.2): alarm when ``score > tau``.
* ``hysteresis``: switch on when ``score > tau + on_margin``, off when
  ``score < tau - off_margin``; in between keep the previous state.
* ``k_of_n``: alarm when at least ``k`` of the last ``n`` frames had
  ``score > tau`` (a planner that must not react to a single frame).
"""
from __future__ import annotations

from collections import deque

from xen_core.errors import XenError

ALARM_MODES = ("threshold", "hysteresis", "k_of_n")


class AlarmGate:
    """Streaming alarm decision with ``reset()`` / ``update(score, tau) -> bool``.

    Args:
        mode: One of :data:`ALARM_MODES`.
        on_margin: Hysteresis: the alarm switches on above ``tau + on_margin``.
        off_margin: Hysteresis: the alarm switches off below ``tau - off_margin``.
        k: k-of-n: frames above ``tau`` needed.
        n: k-of-n: window length in frames.
    """

    def __init__(self, mode: str = "threshold", on_margin: float = 0.0, off_margin: float = 0.0,
                 k: int = 3, n: int = 5) -> None:
        if mode not in ALARM_MODES:
            raise XenError(f"alarm mode must be one of {','.join(ALARM_MODES)}, got {mode!r}")
        # checked in every mode, so that any mode can be switched to later
        if not 1 <= k <= n:
            raise XenError(f"k-of-n alarm needs 1 <= k <= n, got k={k} n={n}")
        if on_margin < -off_margin:
            raise XenError("hysteresis needs tau + on_margin >= tau - off_margin")
        self.mode, self.on_margin, self.off_margin, self.k, self.n = mode, on_margin, off_margin, int(k), int(n)
        self.reset()

    def reset(self) -> None:
        self.state = False
        self.window: deque[bool] = deque(maxlen=self.n)

    def update(self, score: float, tau: float) -> bool:
        above = score > tau
        if self.mode == "threshold":
            self.state = above
        elif self.mode == "hysteresis":
            if not self.state and score > tau + self.on_margin:
                self.state = True
            elif self.state and score < tau - self.off_margin:
                self.state = False
        else:
            self.window.append(above)
            self.state = sum(self.window) >= self.k
        return self.state
