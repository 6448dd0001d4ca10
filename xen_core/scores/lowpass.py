r"""Causal Butterworth low-pass filter for the interaction and behavior scores.

The paper smooths :math:`s^{int}_t` and :math:`s^{beh}_t` with a digital
low-pass Butterworth filter of order 2 and cut-off 0.2 Hz (Sec. 6). A digital
IIR filter is the difference equation

.. math::
    a_0 y_t = \sum_{k=0}^{M} b_k x_{t-k} - \sum_{k=1}^{N} a_k y_{t-k},

with coefficients :math:`(b, a)` from the bilinear transform of the analogue
Butterworth prototype (``scipy.signal.butter``). We run it in transposed
direct form II, one sample at a time: exactly what ``scipy.signal.lfilter``
computes for the whole sequence, but causal, so it can run online.

Start of a clip (``start``, carried as ``lowpass.start`` in the calibration):

* ``zero`` (the paper's filter, default): zero initial state,
  ``lfilter(b, a, x)``. The output starts at 0 and needs about 2 s (at 0.2 Hz)
  to reach the level of the scores, so the normalised int/beh sit well below 0
  at the start of each clip.
* ``steady``: the steady state of a constant input equal to the first sample,
  ``lfilter(b, a, x, zi=lfilter_zi(b, a) * x[0])``: the output starts at the
  first score. Still causal (it uses only the first sample).
"""
from __future__ import annotations

from typing import Iterable

import numpy as np
from scipy import signal

from xen_core.config import LOWPASS_CUTOFF_HZ, MODEL_RATE_HZ
from xen_core.errors import XenError

#: Initial-state modes of the low-pass (see the module docstring).
LOWPASS_STARTS = ("zero", "steady")


class ButterworthLowPass:
    """Order-``order`` Butterworth low-pass, stepped one sample at a time.

    Args:
        model_rate_hz: Sample rate of the score stream in Hz: the model rate.
        cutoff_hz: Cut-off frequency in Hz (0.2 Hz in the paper, ``LOWPASS_CUTOFF_HZ``).
        order: Filter order (2 in the paper).
        start: ``"zero"`` (paper) or ``"steady"`` initial state (see the module docstring).
    """

    def __init__(self, model_rate_hz: float = MODEL_RATE_HZ, cutoff_hz: float = LOWPASS_CUTOFF_HZ, order: int = 2,
                 start: str = "zero") -> None:
        if start not in LOWPASS_STARTS:
            raise XenError(f"low-pass start must be one of {','.join(LOWPASS_STARTS)}, got {start!r}")
        if not model_rate_hz > 0:
            raise XenError(f"low-pass sample rate must be > 0 Hz, got {model_rate_hz}")
        if not 0 < cutoff_hz < model_rate_hz / 2:
            raise XenError(f"low-pass cut-off must be in (0, model_rate_hz/2) = (0, {model_rate_hz / 2}) Hz, "
                           f"got {cutoff_hz}")
        self.model_rate_hz, self.cutoff_hz, self.order, self.start = (float(model_rate_hz), float(cutoff_hz), int(order),
                                                                      start)
        b, a = signal.butter(self.order, self.cutoff_hz, btype="low", fs=self.model_rate_hz)
        self.b = b / a[0]
        self.a = a / a[0]
        self.z = np.zeros(max(len(self.a), len(self.b)) - 1)
        self.zi = signal.lfilter_zi(self.b, self.a)  # steady state for a unit constant input
        self.reset()

    def reset(self) -> None:
        """Forget the clip: the next sample is the first one (zero or steady start)."""
        self.z[:] = 0.0
        self.started = False

    def update(self, x: float) -> float:
        """Filter one sample and return the output (transposed direct form II)."""
        x = float(x)
        if not self.started:
            self.started = True
            if self.start == "steady":
                self.z[:] = self.zi * x
        y = self.b[0] * x + self.z[0]
        n = len(self.z)
        for i in range(n - 1):
            self.z[i] = self.b[i + 1] * x + self.z[i + 1] - self.a[i + 1] * y
        self.z[n - 1] = self.b[n] * x - self.a[n] * y
        return float(y)

    def filter_sequence(self, xs: Iterable[float]) -> np.ndarray:
        """Reset, then filter a whole clip sample by sample."""
        self.reset()
        return np.array([self.update(x) for x in xs], dtype=float)


def smooth_clip(values: Iterable[float], model_rate_hz: float = MODEL_RATE_HZ, cutoff_hz: float = LOWPASS_CUTOFF_HZ,
                order: int = 2, start: str = "zero") -> np.ndarray:
    """Low-pass one clip's raw scores as the fusion sees them.

    NaN ("no score") passes through as NaN and does not advance the filter:
    the filter runs over the scores that arrived, from the ``start`` state at
    the clip's first score. ``xen calibrate`` and the fusion both use this rule, so the
    calibration is fitted on exactly the smoothed score that the fusion normalises.
    """
    lp = ButterworthLowPass(model_rate_hz, cutoff_hz, order, start)
    out = []
    for v in values:
        out.append(np.nan if v is None or np.isnan(v) else lp.update(v))
    return np.array(out, dtype=float)
