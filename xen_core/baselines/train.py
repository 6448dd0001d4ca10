r"""Training of the image baselines (Conv-AE, AnoPred) on normal frames.

The data pipeline is the toolkit's: every source (frame folder or video, ``PATH[@FPS][:FIRST-LAST]``)
is read at the model rate with :func:`xen_core.inputs.video.iter_frames` and downscaled once to the model
resolution (area interpolation, as the scorers do).

* Conv-AE samples: the stack :math:`I_{t-T+1:t}` (T = 10), target the stack itself.
* AnoPred samples: :math:`I_{t-4:t-1} \to I_t`.

Adam without weight decay (as every model of the toolkit, Sec. 6), batch 4 and lr 2e-4 by default
(Table 8's FFP values; AnoPred's original generator lr is 2e-4 too). A random horizontal flip of the
whole sample is the only augmentation. The validation clip(s) are never trained on; the weights of
the epoch with the lowest validation loss are kept. Calibration: the trained streaming scorer is
run frame by frame over every training clip (the same code path as ``xen score``) and
``calibrate_clips`` fits its column. FOL training is in :mod:`xen_core.baselines.fol`, the ensemble
in :mod:`xen_core.baselines.fol_ensemble`.
"""
from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import torch
from tqdm import tqdm

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.anopred import AnoPredConfig, UNet, anopred_loss
from xen_core.baselines.conv_ae import ConvAE, ConvAEConfig, conv_ae_loss
from xen_core.baselines.scorers import AnoPredScorer, ConvAEScorer, resize_rgb
from xen_core.scores.calibration import calibrate_clips
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.scores.io import ClipScores

BATCH_SIZE = 4
LEARNING_RATE = 2e-4
KINDS = ("conv_ae", "anopred")


@dataclass
class ClipFrames:
    """One clip at the model rate and resolution: input frame ``numbers`` and ``images`` (N, H, W, 3) uint8."""

    name: str
    numbers: np.ndarray
    images: np.ndarray

    def __len__(self) -> int:
        return len(self.numbers)


def load_clip(name: str, frames, size: tuple[int, int]) -> ClipFrames:
    """Keep ``frames`` (an iterable of :class:`~xen_core.inputs.video.Frame`) at ``size``."""
    numbers, images = [], []
    for fr in frames:
        numbers.append(fr.number)
        images.append(resize_rgb(fr.rgb, size))
    if not images:
        raise XenError(f"clip {name}: no frames")
    return ClipFrames(name, np.array(numbers, np.int64), np.stack(images))


def load_sources(sources: Sequence, size: tuple[int, int], rate: float = MODEL_RATE_HZ,
                 progress: bool = False) -> list[ClipFrames]:
    """Every source at the model rate and ``size``; clip names must be unique."""
    from xen_core.inputs.video import iter_frames

    out, seen = [], set()
    for src in tqdm(sources, desc="read clips", unit="clip", disable=not progress):
        if src.clip in seen:
            raise XenError(f"two sources have the clip name {src.clip!r}")
        seen.add(src.clip)
        out.append(load_clip(src.clip, iter_frames(src, rate=rate), size))
    return out


def split_val(clips: list[ClipFrames], val: Sequence[str] | None, min_len: int) -> tuple[list[ClipFrames], list[ClipFrames]]:
    """Train / validation clips: the named ones, else the last clip, else the last 15% of the only clip."""
    names = [c.name for c in clips]
    if val:
        unknown = [v for v in val if v not in names]
        if unknown:
            raise XenError(f"--val clip(s) {','.join(unknown)} not among the sources ({','.join(names)})")
        tr, va = [c for c in clips if c.name not in val], [c for c in clips if c.name in val]
    elif len(clips) > 1:
        tr, va = clips[:-1], clips[-1:]
    else:
        c = clips[0]
        k = max(min_len + 1, int(round(0.15 * len(c))))
        if len(c) - k < min_len + 1:
            return [c], []
        tr = [ClipFrames(c.name, c.numbers[:-k], c.images[:-k])]
        va = [ClipFrames(c.name + "#val", c.numbers[-k:], c.images[-k:])]
    if not tr:
        raise XenError("no training clip left after the validation split")
    return tr, va


def _model_and_window(kind: str, config) -> tuple[torch.nn.Module, int]:
    if kind == "conv_ae":
        return ConvAE(config), config.frames - 1  # samples at t >= T-1
    if kind == "anopred":
        return UNet(config), config.past  # samples at t >= past
    raise XenError(f"unknown image baseline {kind!r}; expected one of {','.join(KINDS)}")


def sample_indices(clips: Sequence[ClipFrames], first: int) -> list[tuple[int, int]]:
    """``(clip index, t)`` of every sample: ``first <= t < len``."""
    return [(c, t) for c, clip in enumerate(clips) for t in range(first, len(clip))]


def make_batch(kind: str, config, clips: Sequence[ClipFrames], items: Sequence[tuple[int, int]],
               flip: Sequence[bool] | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """(input, target) tensors of a batch: Conv-AE [0, 1] stack -> itself; AnoPred [-1, 1] past -> frame t."""
    xs, ys = [], []
    for k, (c, t) in enumerate(items):
        imgs = clips[c].images
        if kind == "conv_ae":
            win = imgs[t - config.frames + 1:t + 1]
        else:
            win = imgs[t - config.past:t + 1]
        if flip is not None and flip[k]:
            win = win[:, :, ::-1]
        w = torch.from_numpy(np.ascontiguousarray(win)).float() / 255.0  # (n, H, W, 3)
        w = w.permute(0, 3, 1, 2)  # (n, 3, H, W)
        if kind == "conv_ae":
            x = w.reshape(-1, *w.shape[2:])
            xs.append(x)
            ys.append(x)
        else:
            w = w * 2.0 - 1.0
            xs.append(w[:-1].reshape(-1, *w.shape[2:]))
            ys.append(w[-1])
    return torch.stack(xs), torch.stack(ys)


def batch_loss(kind: str, model: torch.nn.Module, x: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    """Conv-AE: MSE of the stack; AnoPred: L_int + L_gd."""
    out = model(x)
    return conv_ae_loss(out, y) if kind == "conv_ae" else anopred_loss(out, y)[0]


@torch.no_grad()
def evaluate(kind: str, model, config, clips, items, batch: int = 8) -> float:
    """Mean loss over ``items`` (weighted by batch size)."""
    model.eval()
    tot, n = 0.0, 0
    for s in range(0, len(items), batch):
        part = items[s:s + batch]
        x, y = make_batch(kind, config, clips, part)
        tot += float(batch_loss(kind, model, x, y)) * len(part)
        n += len(part)
    return tot / max(1, n)


def train_steps(kind: str, model: torch.nn.Module, config, clips: Sequence[ClipFrames], items, steps: int,
                batch: int = BATCH_SIZE, lr: float = LEARNING_RATE, seed: int = 0, hflip: bool = True) -> list[float]:
    """Plain optimisation loop (for tests and smoke runs): the loss of every step."""
    rng = np.random.default_rng(seed)
    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=0.0)
    losses = []
    model.train()
    for _ in range(steps):
        idx = rng.choice(len(items), size=min(batch, len(items)), replace=False)
        part = [items[i] for i in idx]
        x, y = make_batch(kind, config, clips, part, rng.random(len(part)) < 0.5 if hflip else None)
        loss = batch_loss(kind, model, x, y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    return losses


def stream_scores(scorer, clips: Sequence[ClipFrames]) -> dict[str, ClipScores]:
    """Run the streaming scorer over stored clips (images already at the model size: resize is a no-op)."""
    out = {}
    for c in clips:
        scorer.reset()
        vals = [scorer.update(img) for img in c.images]
        out[c.name] = ClipScores(c.numbers.copy(), {scorer.column: np.array([np.nan if v is None else v for v in vals])})
    return out


def train_image_baseline(
    kind: str,
    sources: Sequence,
    config: ConvAEConfig | AnoPredConfig,
    val: Sequence[str] | None = None,
    epochs: int = 10,
    batch: int = BATCH_SIZE,
    lr: float = LEARNING_RATE,
    max_steps: int | None = None,
    seed: int = 0,
    rate: float = MODEL_RATE_HZ,
    hflip: bool = True,
    progress: bool = True,
    log: Callable[[str], None] | None = None,
    meta: dict | None = None,
    clips: list[ClipFrames] | None = None,
) -> tuple[Checkpoint, dict]:
    """Train Conv-AE or AnoPred on normal sources and calibrate its column on the training clips.

    Args:
        kind: ``conv_ae`` or ``anopred``.
        sources: :class:`~xen_core.inputs.video.Source` list (ignored when ``clips`` is given).
        config: The model config (a profile, possibly with ``size`` changed).
        val: Clip names held out for validation (default: the last source).
        epochs, batch, lr, max_steps, seed: optimisation (``max_steps`` caps the total steps).
        rate: Model rate in Hz.
        hflip: Random horizontal flips.
        progress, log: tqdm bars and a line logger.
        meta: Extra checkpoint meta (command, data, licence).
        clips: Already loaded clips (tests).

    Returns:
        ``(checkpoint, history)``.
    """
    if epochs < 1 or batch < 1 or not lr > 0:
        raise XenError("epochs and batch must be >= 1 and lr > 0")
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model, first = _model_and_window(kind, config)
    if clips is None:
        clips = load_sources(sources, tuple(config.size), rate, progress)
    train, valc = split_val(clips, val, first)
    tr_items, va_items = sample_indices(train, first), sample_indices(valc, first)
    if not tr_items:
        need = first + 1
        raise XenError(f"{kind}: no training sample; every clip needs at least {need} frames at the model rate")
    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=0.0)
    hist: dict = {"train_loss": [], "val_loss": [], "train_clips": [c.name for c in train],
                  "val_clips": [c.name for c in valc], "n_train": len(tr_items), "n_val": len(va_items)}
    steps_per_epoch = math.ceil(len(tr_items) / batch)
    total = min(epochs * steps_per_epoch, max_steps or 10**12)
    best, best_state, best_epoch, step, t0 = math.inf, None, -1, 0, time.time()
    bar = tqdm(total=total, desc=f"train {kind}", unit="step", disable=not progress)
    for epoch in range(epochs):
        model.train()
        order = rng.permutation(len(tr_items))
        ep_losses = []
        for s in range(0, len(order), batch):
            part = [tr_items[i] for i in order[s:s + batch]]
            x, y = make_batch(kind, config, train, part, rng.random(len(part)) < 0.5 if hflip else None)
            loss = batch_loss(kind, model, x, y)
            opt.zero_grad()
            loss.backward()
            opt.step()
            hist["train_loss"].append(float(loss.detach()))
            ep_losses.append(float(loss.detach()))
            step += 1
            bar.update(1)
            bar.set_postfix(loss=f"{float(loss.detach()):.4g}", best_val=f"{best:.4g}")
            if step >= total:
                break
        v = evaluate(kind, model, config, valc, va_items) if va_items else float(np.mean(ep_losses))
        hist["val_loss"].append(v)
        if log:
            log(f"{kind} epoch {epoch + 1}: train {np.mean(ep_losses):.5f}, val {v:.5f}")
        if v < best:
            best, best_epoch, best_state = v, epoch, copy.deepcopy(model.state_dict())
        if step >= total:
            break
    bar.close()
    model.load_state_dict(best_state)
    model.eval()
    seconds = time.time() - t0
    scorer = (ConvAEScorer if kind == "conv_ae" else AnoPredScorer)(model)
    scores = stream_scores(scorer, train)
    cal = calibrate_clips(scores, fs=rate, experts=[kind])
    loss_kind = ("MSE of the 10-frame RGB stack on [0, 1]" if kind == "conv_ae"
                 else "L_int + L_gd on [-1, 1] frames (mean-reduced)")
    m = {"validation_loss": best, "validation_loss_kind": loss_kind if va_items else "train loss (no validation clip)",
         "best_epoch": best_epoch + 1, "epochs": len(hist["val_loss"]), "steps": step, "batch_size": batch, "lr": lr,
         "optimizer": "Adam (no weight decay)", "seed": seed, "rate_hz": rate, "hflip": hflip,
         "train_clips": hist["train_clips"], "val_clips": hist["val_clips"],
         "frames_train": int(sum(len(c) for c in train)), "frames_val": int(sum(len(c) for c in valc)),
         "train_loss_first10": float(np.mean(hist["train_loss"][:10])),
         "train_loss_last10": float(np.mean(hist["train_loss"][-10:])), "val_loss_per_epoch": hist["val_loss"],
         "train_seconds": seconds, **(meta or {})}
    return Checkpoint(kind, config.to_dict(), model.state_dict(), cal, m), hist
