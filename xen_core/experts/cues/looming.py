r"""Looming: the inverse time to contact of the boxes ahead, from their scale rate.

An object of fixed size :math:`S` at distance :math:`Z` closing at speed :math:`-\dot Z` has image height
:math:`h = fS/Z`, so :math:`\dot h / h = -\dot Z / Z = 1/\mathrm{TTC}` (Lee 1976, the forward-collision cue
of every FCW system): no calibration of the camera is needed, only the box's scale over time.

Per track, the scale :math:`\sigma = \tfrac12 \log(w h)` (boxes normalised by the image size) is fitted by
least squares over its last ``window`` model-rate frames (at least ``min_points`` of them, so that one
jittery box does not make a rate); its slope times the model rate is :math:`1/\mathrm{TTC}` in s⁻¹. Only
boxes *ahead* count: those whose horizontal extent meets the central band ``|x - 0.5| < ahead`` of the image.
The score is the largest approach rate over those tracks, clipped at 0 (receding objects do not loom);
0 with no such track, None before a second frame.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.experts.cues.common import CueScorer
from xen_core.inputs.frame import Frame


class LoomingScorer(CueScorer):
    """``update(frame) -> {"loom": 1/TTC of the most looming box ahead, s⁻¹}`` (see the module docstring)."""

    expert = "looming"
    DEFAULTS: dict[str, Any] = {"window": 5, "min_points": 3, "ahead": 1.0 / 6.0, "min_height": 0.02,
                                "model_rate_hz": MODEL_RATE_HZ}

    def reset(self) -> None:
        self.step = 0
        self.hist: dict[int, list[tuple[int, float]]] = {}

    def update(self, frame: Frame) -> dict[str, float | None]:
        t = self.step
        self.step += 1
        win, need = int(self.config["window"]), int(self.config["min_points"])
        rates = []
        for tid, b in (frame.boxes or {}).items():
            x = np.asarray(b, dtype=float)
            if x.shape != (4,) or not np.all(np.isfinite(x)) or x[2] <= 0 or x[3] < self.config["min_height"]:
                continue
            h = self.hist.setdefault(int(tid), [])
            h.append((t, 0.5 * float(np.log(x[2] * x[3]))))
            del h[: max(0, len(h) - win)]
            pts = [(k, s) for k, s in h if k > t - win]
            ahead = abs(x[0] - 0.5) < self.config["ahead"] + x[2] / 2
            if ahead and len(pts) >= need:
                k = np.array([p[0] for p in pts], float)
                s = np.array([p[1] for p in pts])
                slope = float(np.polyfit(k, s, 1)[0])
                rates.append(slope * float(self.config["model_rate_hz"]))
        for tid in [k for k, h in self.hist.items() if h[-1][0] <= t - win]:
            del self.hist[tid]
        if t < 1:
            return {"loom": None}
        return {"loom": max(0.0, max(rates)) if rates else 0.0}
