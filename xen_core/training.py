"""The one training loop of xen: every expert and baseline trains through :func:`fit`.

Sec. 6 of the paper trains every network with Adam without weight decay. :func:`fit` owns what
all trainers share: the optimiser, the tqdm bar over all optimiser steps, the per-epoch validation,
keeping the best state (lowest validation loss), the ``max_steps`` cut (tests and short CPU runs),
and an ``on_epoch`` hook, where a trainer checks that the model learns (for example a collapsed
latent) and raises :class:`~xen_core.errors.XenError` when it does not. What every trainer takes besides its
data and its model config is :class:`~xen_core.train_options.TrainOptions`.
"""
from __future__ import annotations

import copy
import math
import time
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Sequence

import torch
from tqdm import tqdm


@dataclass
class FitResult:
    """What :func:`fit` did: the best epoch (0-based), its validation loss, per-epoch history."""

    best_epoch: int = -1
    best_val: float = math.inf
    steps: int = 0
    seconds: float = 0.0
    history: list[dict[str, Any]] = field(default_factory=list)


def not_learned(why: str, max_steps: int | None, require_reference: bool | None = None) -> None:
    """A kept model that does not beat its trivial reference (``why`` says which and by how much): raise, or
    warn on a smoke run.

    Args:
        why: One line naming the model, its loss and the reference it does not beat.
        max_steps: The run's step cap; a capped run is a smoke run.
        require_reference: True: always raise; False: always warn; None: raise unless ``max_steps`` caps the run.

    Raises:
        XenError: The model is not to be written.
    """
    from xen_core.errors import XenError

    if require_reference if require_reference is not None else max_steps is None:
        raise XenError(why + "; train longer or check the data (nothing written)")
    warnings.warn(why + f" (a max_steps={max_steps} smoke run: written anyway)", stacklevel=3)


def shuffled_batches(items: Sequence[Any], batch_size: int, rng: Any) -> Iterable[list[Any]]:
    """One epoch of ``items`` in a random order (``rng.permutation``), in batches of ``batch_size``."""
    order = rng.permutation(len(items))
    for s in range(0, len(order), batch_size):
        yield [items[i] for i in order[s:s + batch_size]]


def fit(
    modules: torch.nn.Module | Sequence[torch.nn.Module],
    loss_fn: Callable[[Any], torch.Tensor],
    batches: Callable[[int], Iterable[Any]],
    validate: Callable[[], float | dict[str, float]],
    *,
    epochs: int,
    lr: float,
    steps_per_epoch: int | None = None,
    max_steps: int | None = None,
    desc: str = "train",
    progress: bool = True,
    on_epoch: Callable[[int, dict[str, Any]], None] | None = None,
    params: Iterable[torch.nn.Parameter] | None = None,
) -> FitResult:
    """Train ``modules`` with Adam (no weight decay, Sec. 6) and restore their best state.

    Args:
        modules: The module(s) whose state is kept at the best epoch (and whose parameters are
            optimised unless ``params`` is given).
        loss_fn: One batch to a scalar loss (``train()`` mode is set by the loop).
        batches: Epoch index to that epoch's batches.
        validate: The validation loss (a float, or a dict with ``"loss"`` and extra numbers that
            go to the history); called in ``eval()`` mode under ``torch.no_grad()``.
        epochs: Number of epochs.
        lr: Adam learning rate.
        steps_per_epoch: For the progress bar total (optional).
        max_steps: Stop after this many optimiser steps in total, whatever ``epochs``.
        desc: Progress-bar label.
        progress: Show the bar.
        on_epoch: Called as ``on_epoch(epoch, record)`` after each validation; may raise.
        params: Parameters to optimise, when not all of ``modules``.

    Returns:
        A :class:`FitResult`; the modules hold their best state.
    """
    mods = [modules] if isinstance(modules, torch.nn.Module) else list(modules)
    if params is None:
        params = [p for m in mods for p in m.parameters()]
    opt = torch.optim.Adam(list(params), lr=lr, weight_decay=0.0)
    res, best_state, t0 = FitResult(), None, time.time()
    total = epochs * steps_per_epoch if steps_per_epoch else None
    if total is not None and max_steps:
        total = min(total, max_steps)
    bar = tqdm(total=total, desc=desc, unit="step", disable=not progress)
    try:
        for ep in range(epochs):
            for m in mods:
                m.train()
            losses = []
            for batch in batches(ep):
                loss = loss_fn(batch)
                opt.zero_grad()
                loss.backward()
                opt.step()
                losses.append(float(loss.detach()))
                res.steps += 1
                bar.update(1)
                bar.set_postfix(loss=f"{losses[-1]:.4g}")
                if max_steps and res.steps >= max_steps:
                    break
            for m in mods:
                m.eval()
            with torch.no_grad():
                v = validate()
            rec = dict(v) if isinstance(v, dict) else {"loss": float(v)}
            rec = {"epoch": ep, "train_loss": float(sum(losses) / max(len(losses), 1)), **rec}
            res.history.append(rec)
            if rec["loss"] < res.best_val:
                res.best_val, res.best_epoch = float(rec["loss"]), ep
                best_state = [copy.deepcopy(m.state_dict()) for m in mods]
            if on_epoch is not None:
                on_epoch(ep, rec)
            if max_steps and res.steps >= max_steps:
                break
    finally:
        bar.close()
    if best_state is not None:
        for m, s in zip(mods, best_state):
            m.load_state_dict(s)
    for m in mods:
        m.eval()
    res.seconds = time.time() - t0
    return res
