r"""Streaming AnoPred scorer: :math:`-\mathrm{PSNR}(\hat I_t, I_t)`, :math:`\hat I_t` predicted from :math:`I_{t-4:t-1}`."""
from __future__ import annotations

from collections import deque

import numpy as np
import torch

from xen_core.baselines.anopred.model import AnoPredConfig, UNet, error_map, neg_psnr_from_map
from xen_core.baselines.frames import resize_rgb, to_tensor01
from xen_core.baselines.scorer import ImageScorer


class AnoPredScorer(ImageScorer):
    """AnoPred: :math:`-\\mathrm{PSNR}(\\hat I_t, I_t)`, :math:`\\hat I_t` predicted from :math:`I_{t-4:t-1}`.

    The prediction of the next frame is made as soon as frame t is in (so the next update only
    compares), as the scene expert's FFP does; ready from the 5th frame after :meth:`reset`.
    ``last_error_map`` is the (H, W) squared-error map of the last scored frame (for FOL-Ensemble).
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
    def score(self, rgb: np.ndarray, boxes=None, flow=None) -> float | None:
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
