"""Training entry of the image baselines by name (``conv_ae`` / ``anopred``), for ``xen train`` and tests.

The work is :func:`xen_core.baselines.image_training.train_image` with the baseline's
:class:`~xen_core.baselines.image_training.ImageTask`
(``conv_ae/train.py``, ``anopred/train.py``), through the one loop :func:`xen_core.training.fit`.
FOL trains in :mod:`xen_core.baselines.fol.train`, the ensemble is bundled in
:mod:`xen_core.baselines.fol_ensemble.train`.
"""
from __future__ import annotations

from typing import Any, Sequence

import torch

from xen_core.baselines import anopred, conv_ae
from xen_core.baselines.image_training import ClipFrames, ImageTask, sample_indices
from xen_core.baselines.image_training import train_image, train_steps as _train_steps
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.train_options import IMAGE_DEFAULTS, TrainOptions

#: Name -> image training task.
TASKS: dict[str, ImageTask] = {t.kind: t for t in (conv_ae.TASK, anopred.TASK)}
KINDS = tuple(TASKS)

__all__ = ["TASKS", "KINDS", "ClipFrames", "sample_indices", "task", "train_image_baseline", "train_steps"]


def task(kind: str) -> ImageTask:
    """The training task of ``kind``; a one-line error for an unknown name."""
    if kind not in TASKS:
        raise XenError(f"unknown image baseline {kind!r}; expected one of {','.join(KINDS)}")
    return TASKS[kind]


def train_image_baseline(kind: str, sources: Sequence, config, options: TrainOptions | None = None,
                         **kw: Any) -> tuple[Checkpoint, dict]:
    """Train Conv-AE or AnoPred (:func:`xen_core.baselines.image_training.train_image`, same arguments)."""
    return train_image(task(kind), sources, config, options, **kw)


def train_steps(kind: str, model: torch.nn.Module, config, clips: Sequence[ClipFrames], items, steps: int,
                batch: int = IMAGE_DEFAULTS.batch_size, lr: float = IMAGE_DEFAULTS.lr, seed: int = 0,
                hflip: bool = True) -> list[float]:
    """``steps`` random batches of ``kind`` through ``fit`` (:func:`xen_core.baselines.image_training.train_steps`)."""
    return _train_steps(task(kind), model, config, clips, items, steps, batch, lr, seed, hflip)
