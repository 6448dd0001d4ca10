r"""Conv-AE training: the stack :math:`I_{t-T+1:t}` (T = 10) on [0, 1] reconstructs itself (MSE of the stack).

The loop, the validation split, the best-epoch choice and the calibration are
:func:`xen_core.baselines.image_training.train_image` (through :func:`xen_core.training.fit`). The trivial
reference on the validation clips is the mean training frame repeated over the stack.
"""
from __future__ import annotations

from typing import Any, Sequence

import torch

from xen_core.baselines.image_training import ClipFrames, ImageTask, train_image, window_tensor
from xen_core.baselines.conv_ae.model import ConvAE, ConvAEConfig, conv_ae_loss, frame_scores
from xen_core.baselines.conv_ae.scorer import ConvAEScorer
from xen_core.checkpoint import Checkpoint
from xen_core.train_options import TrainOptions


def make_batch(config: ConvAEConfig, clips: Sequence[ClipFrames], items: Sequence[tuple[int, int]],
               flip: Sequence[bool] | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """(stack, stack): (B, 3T, H, W) in [0, 1], the frames t-T+1..t of each ``(clip, t)``."""
    xs = []
    for k, (c, t) in enumerate(items):
        w = window_tensor(clips[c], t - config.frames + 1, t + 1, bool(flip is not None and flip[k]))
        xs.append(w.reshape(-1, *w.shape[2:]))
    x = torch.stack(xs)
    return x, x


def _reference(y: torch.Tensor, x: torch.Tensor, mean_frame: torch.Tensor) -> torch.Tensor:
    """The mean training frame, repeated for every frame of the stack."""
    return mean_frame.repeat(y.shape[1] // 3, 1, 1).expand_as(y)


TASK = ImageTask(
    kind="conv_ae", build=ConvAE, first=lambda c: c.frames - 1, make_batch=make_batch, loss=conv_ae_loss,
    reference=_reference, reference_kind="the mean training frame (MSE of the stack)", scorer=ConvAEScorer,
    loss_kind="MSE of the 10-frame RGB stack on [0, 1]", score=frame_scores)


def train_conv_ae(sources: Sequence, config: ConvAEConfig, options: TrainOptions | None = None,
                  **kw: Any) -> tuple[Checkpoint, dict]:
    """Train Conv-AE on normal sources: :func:`xen_core.baselines.image_training.train_image` with :data:`TASK`."""
    return train_image(TASK, sources, config, options, **kw)
