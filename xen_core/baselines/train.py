"""Training entry of the image baselines by name (``conv_ae`` / ``anopred``), for ``xen train`` and tests.

The work is :func:`xen_core.baselines.common.train_image` with the baseline's :class:`~xen_core.baselines.common.ImageTask`
(``conv_ae/train.py``, ``anopred/train.py``), through the one loop :func:`xen_core.training.fit`.
FOL trains in :mod:`xen_core.baselines.fol.train`, the ensemble is bundled in
:mod:`xen_core.baselines.fol_ensemble.train`.
"""
from __future__ import annotations

from typing import Sequence

import torch

from xen_core.baselines import anopred, conv_ae
from xen_core.baselines.common import BATCH_SIZE, LEARNING_RATE, ClipFrames, ImageTask, sample_indices
from xen_core.baselines.common import train_image, train_steps as _train_steps
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError

#: Name -> image training task.
TASKS: dict[str, ImageTask] = {t.kind: t for t in (conv_ae.TASK, anopred.TASK)}
KINDS = tuple(TASKS)

__all__ = ["TASKS", "KINDS", "ClipFrames", "sample_indices", "task", "train_image_baseline", "train_steps"]


def task(kind: str) -> ImageTask:
    """The training task of ``kind``; a one-line error for an unknown name."""
    if kind not in TASKS:
        raise XenError(f"unknown image baseline {kind!r}; expected one of {','.join(KINDS)}")
    return TASKS[kind]


def train_image_baseline(kind: str, sources: Sequence, config, **kw) -> tuple[Checkpoint, dict]:
    """Train Conv-AE or AnoPred (:func:`xen_core.baselines.common.train_image`, same keywords)."""
    return train_image(task(kind), sources, config, **kw)


def train_steps(kind: str, model: torch.nn.Module, config, clips: Sequence[ClipFrames], items, steps: int,
                batch: int = BATCH_SIZE, lr: float = LEARNING_RATE, seed: int = 0, hflip: bool = True) -> list[float]:
    """``steps`` random batches of ``kind`` through ``fit`` (:func:`xen_core.baselines.common.train_steps`)."""
    return _train_steps(task(kind), model, config, clips, items, steps, batch, lr, seed, hflip)
