r"""Normalisation of one expert's raw score stream, step by step (Sec. 5.1): low-pass, novelty, :math:`(s-\mu)/\sigma`.

:class:`ScoreNormalizer` is what the Kalman fusion (:class:`xen_core.fusion.kalman.XenFusion`) observes and what
each expert node publishes as its normalised score. Registry-free like the rest of :mod:`xen_core.scores`: which
columns are low-passed comes from the caller (the registry's ``LOWPASS_COLUMNS``).
"""
from __future__ import annotations

from typing import Collection

import numpy as np

from xen_core.scores.calibration import Calibration
from xen_core.scores.lowpass import ButterworthLowPass


class ScoreNormalizer:
    r"""One expert's raw score -> the smoothed score that the fusion normalises, step by step.

    The ``lowpass`` columns (``int`` and ``beh``) go through the causal Butterworth low-pass first; a column of the
    calibration's ``novelty_columns`` then becomes its temporal novelty (:mod:`xen_core.scores.novelty`; its
    history frozen while the smoothed score is above the expert's own threshold); then eq. (score-normalization)
    :math:`\bar s = (s - \mu)/\sigma`. A missing score (None/NaN) does not advance the filter. The fusion and
    each expert node's per-expert output use this one class.

    Args:
        expert: ``ffp``, ``str``, ``int`` or ``beh``.
        calibration: Its ``model_rate_hz`` and low-pass settings are used; without an entry for
            ``expert`` the normalised value is None.
        lowpass: The columns low-passed before normalisation (the registry's ``LOWPASS_COLUMNS``, from the
            caller).
    """

    def __init__(self, expert: str, calibration: Calibration, lowpass: Collection[str]) -> None:
        self.expert = expert
        self.cal = calibration.columns.get(expert)
        # The low-pass start (zero | steady) travels in the calibration, as used when it was fitted.
        self.lowpass = (ButterworthLowPass(calibration.model_rate_hz, calibration.cutoff_hz,
                                           calibration.lowpass_order, calibration.lowpass_start)
                        if expert in lowpass else None)
        self.novelty = calibration.novelty() if expert in calibration.novelty_columns else None

    def reset(self) -> None:
        if self.lowpass is not None:
            self.lowpass.reset()
        if self.novelty is not None:
            self.novelty.reset()

    def update(self, raw: float | None) -> tuple[float | None, float | None]:
        """Returns ``(smoothed, normalised)``: the (low-passed, novelty) score and its normalised value, or Nones."""
        ok = raw is not None and np.isfinite(raw)
        if self.novelty is not None:  # a step of its window on every frame, scored or not
            v = self.lowpass.update(float(raw)) if (ok and self.lowpass is not None) else (float(raw) if ok else None)
            d = self.novelty.update(v, None if self.cal is None else self.cal.threshold)
            return (None, None) if d is None else (d, None if self.cal is None else float(self.cal.normalize(d)))
        if not ok:
            return None, None
        v = self.lowpass.update(float(raw)) if self.lowpass is not None else float(raw)
        return v, (None if self.cal is None else float(self.cal.normalize(v)))

    def above_threshold(self, smoothed: float | None) -> bool:
        """The expert alone alarms: its smoothed score is above its own threshold τ_exp."""
        return bool(self.cal is not None and smoothed is not None and smoothed > self.cal.threshold)
