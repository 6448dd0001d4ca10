"""Training of the interaction expert on normal tracks (Sec. 4.2, Table 8).

Samples are exactly the pair windows the streaming scorer would queue: the same
:class:`~xen_core.experts.interaction.scorer.PairWindows` runs over every training clip at
the model rate, so the model is trained on the distribution it scores. The loss is
the mean of eq. (im-loss) over a batch; Adam without weight decay, batch 64, learning
rate 2e-4 (Table 8), constant. The weights with the lowest validation loss are kept.
"""
from __future__ import annotations

import math
import time
from typing import Mapping

import numpy as np
import torch
from tqdm import tqdm

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import calibrate_clips
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.experts.interaction.model import GRUAE, InteractionConfig
from xen_core.experts.interaction.scorer import InteractionScorer, iter_pair_windows
from xen_core.inputs.tracks import TrackClip, score_clips, split_clips

BATCH_SIZE = 64  # Table 8
LEARNING_RATE = 2e-4  # Table 8


def pair_samples(clips: Mapping[str, TrackClip], config: InteractionConfig, rate_hz: float = MODEL_RATE_HZ,
                 fps: float | None = None) -> dict[str, np.ndarray]:
    """``{clip: (N, T, 8)}`` queued pair windows of each clip (clips without any pair are left out)."""
    out = {}
    for name, clip in clips.items():
        frames = (b for _, b in clip.iter_frames(fps or clip.fps, rate_hz))
        xs = list(iter_pair_windows(frames, config.t_int, config.n_max))
        if xs:
            out[name] = np.concatenate(xs)
    return out


@torch.no_grad()
def evaluate(model: GRUAE, x: torch.Tensor, batch: int = 1024) -> float:
    """Mean eq. (im-loss) over samples."""
    model.eval()
    tot = 0.0
    for s in range(0, len(x), batch):
        tot += float(model.pair_loss(x[s:s + batch]).sum())
    return tot / max(1, len(x))


def train_interaction(
    clips: Mapping[str, TrackClip],
    config: InteractionConfig | None = None,
    epochs: int = 10,
    max_steps: int | None = None,
    batch_size: int = BATCH_SIZE,
    lr: float = LEARNING_RATE,
    val_fraction: float = 0.15,
    seed: int = 0,
    rate_hz: float = MODEL_RATE_HZ,
    fps: float | None = None,
    progress: bool = True,
    meta: dict | None = None,
) -> tuple[Checkpoint, dict]:
    """Train the GRU-AE, calibrate its scores on the training clips and return the checkpoint.

    Args:
        clips: Normal-traffic clips.
        config: Model config (Sec. 6 defaults).
        epochs: Passes over the training samples.
        max_steps: Stop after this many optimiser steps (for tests), whatever ``epochs``.
        batch_size, lr: Table 8.
        val_fraction: Fraction of clips held out for validation (sample-level when < 3 clips).
        seed: Seeds the split, the init and the shuffling.
        rate_hz: Model rate; input fps from the clips or ``fps``.
        progress: tqdm bars.
        meta: Extra checkpoint meta (command, data, licence).

    Returns:
        ``(checkpoint, history)``; ``history`` has ``train_loss`` (per step), ``val_loss`` (per epoch),
        ``best_val_loss``, split clip names, sample counts and wall time.
    """
    config = config or InteractionConfig()
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    samples = pair_samples(clips, config, rate_hz, fps)
    if not samples:
        raise XenError("no pair of tracks is present for a whole window in the training clips")
    train_names, val_names = split_clips(list(samples), val_fraction, seed)
    x_train = np.concatenate([samples[n] for n in train_names])
    if val_names:
        x_val = np.concatenate([samples[n] for n in val_names])
    elif val_fraction > 0 and len(x_train) >= 10:
        perm = rng.permutation(len(x_train))
        n_val = max(1, int(round(val_fraction * len(x_train))))
        x_val, x_train = x_train[perm[:n_val]], x_train[perm[n_val:]]
    else:
        x_val = x_train[:0]
    xt, xv = torch.from_numpy(x_train), torch.from_numpy(x_val)

    model = GRUAE(config)
    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=0.0)
    hist: dict = {"train_loss": [], "val_loss": [], "train_clips": train_names, "val_clips": val_names,
                  "n_train": int(len(xt)), "n_val": int(len(xv))}
    best, best_state, step, t0 = math.inf, None, 0, time.time()
    steps_per_epoch = math.ceil(len(xt) / batch_size)
    total = min(epochs * steps_per_epoch, max_steps or 10**12)
    bar = tqdm(total=total, desc="train interaction", unit="step", disable=not progress)
    for epoch in range(epochs):
        model.train()
        perm = torch.from_numpy(rng.permutation(len(xt)))
        for s in range(0, len(xt), batch_size):
            loss = model.pair_loss(xt[perm[s:s + batch_size]]).mean()  # mean eq. (im-loss) of the batch
            opt.zero_grad()
            loss.backward()
            opt.step()
            hist["train_loss"].append(float(loss.detach()))
            step += 1
            bar.update(1)
            bar.set_postfix(loss=f"{float(loss.detach()):.4g}", best_val=f"{best:.4g}")
            if max_steps and step >= max_steps:
                break
        v = evaluate(model, xv) if len(xv) else float(np.mean(hist["train_loss"][-steps_per_epoch:]))
        hist["val_loss"].append(v)
        if v < best:
            best, best_state = v, {k: t.detach().clone() for k, t in model.state_dict().items()}
        if max_steps and step >= max_steps:
            break
    bar.close()
    model.load_state_dict(best_state)
    model.eval()
    hist["best_val_loss"] = best
    hist["steps"] = step
    hist["train_seconds"] = time.time() - t0

    # Calibrate on the model's own raw scores on all its training clips, streamed as online.
    scorer = InteractionScorer(model)
    scores = score_clips(scorer, clips, "int", rate_hz, fps, progress=progress)
    calibration = calibrate_clips(scores, fs=rate_hz, experts=["int"])
    m = {"validation_loss": best, "validation_split": "clips" if val_names else "samples",
         "train_clips": train_names, "val_clips": val_names, "n_train_windows": hist["n_train"],
         "n_val_windows": hist["n_val"], "epochs": len(hist["val_loss"]), "val_loss_per_epoch": hist["val_loss"], "steps": step, "seed": seed,
         "batch_size": batch_size, "lr": lr, "optimizer": "Adam (no weight decay)", "rate_hz": rate_hz,
         "bad_boxes_in_calibration": scorer.bad_boxes, **(meta or {})}
    ck = Checkpoint("interaction", config.to_dict(), model.state_dict(), calibration, m)
    return ck, hist
