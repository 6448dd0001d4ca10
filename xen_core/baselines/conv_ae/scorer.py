r"""Streaming Conv-AE scorer: the pixel MSE of the reconstruction of frame :math:`t` from :math:`I_{t-9:t}`."""
from __future__ import annotations

from collections import deque

import numpy as np
import torch

from xen_core.baselines.conv_ae.model import ConvAE, ConvAEConfig, frame_scores
from xen_core.baselines.frames import resize_rgb, to_tensor01
from xen_core.baselines.scorer import ImageScorer


class ConvAEScorer(ImageScorer):
    """Conv-AE: pixel MSE of the reconstruction of frame t from the stack :math:`I_{t-9:t}`.

    Ready from the 10th frame after :meth:`reset` (T = 10).
    """

    column = "conv_ae"
    inputs = ("image",)
    MODEL, CONFIG = ConvAE, ConvAEConfig

    def reset(self) -> None:
        """Start a new clip: forget the stack."""
        self.stack: deque[torch.Tensor] = deque(maxlen=self.config.frames)
        self.last_recon_error: float | None = None

    @torch.no_grad()
    def score(self, rgb: np.ndarray, boxes=None, flow=None) -> float | None:
        """Push frame t; once T frames are stacked, reconstruct and return the MSE of frame t."""
        if not self._check(rgb):
            return None
        self.stack.append(to_tensor01(resize_rgb(rgb, self.config.size)))
        if len(self.stack) < self.config.frames:
            return None
        x = torch.cat(list(self.stack), 0).unsqueeze(0)
        s = float(frame_scores(self.model(x), x)[0])
        self.last_recon_error = s
        return s
