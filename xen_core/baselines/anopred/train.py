r"""AnoPred training: :math:`I_{t-4:t-1} \to I_t` on [-1, 1] frames, loss :math:`L_{int} + L_{gd}`.

The loop, the validation split, the best-epoch choice and the calibration are
:func:`xen_core.baselines.image_training.train_image` (through :func:`xen_core.training.fit`). The trivial
reference on the validation clips is the copy of the last past frame, :math:`\hat I_t = I_{t-1}`.
"""
from __future__ import annotations

from typing import Any, Sequence

import torch

from xen_core.baselines.anopred.model import AnoPredConfig, UNet, anopred_loss, error_map, neg_psnr_from_map
from xen_core.baselines.anopred.scorer import AnoPredScorer
from xen_core.baselines.image_training import ClipFrames, ImageTask, train_image, window_tensor
from xen_core.checkpoint import Checkpoint
from xen_core.train_options import TrainOptions


def make_batch(config: AnoPredConfig, clips: Sequence[ClipFrames], items: Sequence[tuple[int, int]],
               flip: Sequence[bool] | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """(past, frame): (B, 3 past, H, W) frames t-past..t-1 and (B, 3, H, W) frame t, both in [-1, 1]."""
    xs, ys = [], []
    for k, (c, t) in enumerate(items):
        w = window_tensor(clips[c], t - config.past, t + 1, bool(flip is not None and flip[k])) * 2.0 - 1.0
        xs.append(w[:-1].reshape(-1, *w.shape[2:]))
        ys.append(w[-1])
    return torch.stack(xs), torch.stack(ys)


def _loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    return anopred_loss(pred, target)[0]


def _reference(y: torch.Tensor, x: torch.Tensor, mean_frame: torch.Tensor) -> torch.Tensor:
    """The last past frame (the last 3 input channels) as the prediction of frame t."""
    return x[:, -3:]


def _score(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """The streamed score, -PSNR in dB on [0, 1] frames, per sample."""
    return neg_psnr_from_map(error_map(pred, target))


def _deviations(config: AnoPredConfig) -> list[str]:
    return (["D-residual: predicts I_{t-1} + a correction (last conv zero-initialised) instead of "
             "tanh(u-net); an untrained model is the copy of the last frame"] if config.residual else [])


TASK = ImageTask(
    kind="anopred", build=UNet, first=lambda c: c.past, make_batch=make_batch, loss=_loss, reference=_reference,
    reference_kind="copy of the last past frame (L_int + L_gd)", scorer=AnoPredScorer,
    loss_kind="L_int + L_gd on [-1, 1] frames (mean-reduced)", score=_score, deviations=_deviations)


def train_anopred(sources: Sequence, config: AnoPredConfig, options: TrainOptions | None = None,
                  **kw: Any) -> tuple[Checkpoint, dict]:
    """Train AnoPred on normal sources: :func:`xen_core.baselines.image_training.train_image` with :data:`TASK`."""
    return train_image(TASK, sources, config, options, **kw)
