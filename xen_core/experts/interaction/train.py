"""Training of the interaction expert on normal tracks (Sec. 4.2, Table 8).

Samples are exactly the pair windows the streaming scorer would queue: the same
:class:`~xen_core.experts.interaction.scorer.PairWindows` runs over every training clip at
the model rate, so the model is trained on the distribution it scores. The loss is
the mean of eq. (im-loss) over a batch; Adam without weight decay, batch 64, learning
rate 2e-4 (Table 8, :data:`~xen_core.train_options.INTERACTION_DEFAULTS`), constant, through
:func:`xen_core.training.fit` (the weights with the lowest validation loss are kept). Every epoch reports the held-out loss next to two trivial
references (copy the anchor box, linear extrapolation) and the variance of the latent z across
the validation windows; a collapsed latent stops the training with a :class:`XenError`.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np
import torch
from tqdm import tqdm

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import calibrate_clips
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.experts.interaction.model import GRUAE, InteractionConfig, interaction_loss, linear_fit
from xen_core.experts.interaction.scorer import InteractionScorer, iter_pair_windows
from xen_core.experts import get
from xen_core.experts.offline import score_track_clips
from xen_core.inputs.tracks import TrackClip, split_clips
from xen_core.train_options import INTERACTION_DEFAULTS, TrainOptions
from xen_core.training import fit

#: Below this total variance of z across validation windows the latent counts as collapsed. A dead ReLU
#: bottleneck gives exactly 0; the linear bottleneck of a working model is O(0.1-1) (docs/interaction.md).
MIN_LATENT_VAR = 1e-6


def pair_samples(clips: Mapping[str, TrackClip], config: InteractionConfig, model_rate_hz: float = MODEL_RATE_HZ,
                 fps: float | None = None) -> dict[str, np.ndarray]:
    """``{clip: (N, T, 8)}`` queued pair windows of each clip (clips without any pair are left out)."""
    out = {}
    for name, clip in clips.items():
        frames = (b for _, b in clip.iter_frames(fps or clip.fps, model_rate_hz))
        xs = list(iter_pair_windows(frames, config.t_int, config.n_max))
        if xs:
            out[name] = np.concatenate(xs)
    return out


def reference_losses(x: torch.Tensor, tau_std: float) -> dict[str, float]:
    """Mean eq. (im-loss) of two trivial reconstructions of pair windows x (N, T, 8).

    * ``copy_anchor``: every step reconstructed as the anchor box (k = 1), what a decoder that ignores z
      and outputs P = 0 gives;
    * ``linear_extrapolation``: :math:`X_1 + (k - 1)(X_2 - X_1)`, constant velocity from the first two steps;
    * ``linear_fit``: the least-squares straight line through the whole window, per coordinate (the
      strictest of the three: a reconstruction from 2 numbers per coordinate instead of 4 latent units).
    """
    if not len(x):
        return {"copy_anchor": math.nan, "linear_extrapolation": math.nan, "linear_fit": math.nan}
    k = torch.arange(x.shape[1], dtype=x.dtype)[None, :, None]
    copy = x[:, :1].expand_as(x)
    lin = x[:, :1] + k * (x[:, 1:2] - x[:, :1])
    return {"copy_anchor": float(interaction_loss(copy, x, tau_std).mean()),
            "linear_extrapolation": float(interaction_loss(lin, x, tau_std).mean()),
            "linear_fit": float(interaction_loss(linear_fit(x), x, tau_std).mean())}


@torch.no_grad()
def evaluate(model: GRUAE, x: torch.Tensor, batch: int = 1024) -> dict[str, float]:
    """Mean eq. (im-loss) over samples and the variance of the latent z across them.

    Returns:
        ``{"loss": mean loss, "latent_var": sum over the z_dim units of the variance of z across windows,
        "latent_var_min": the smallest unit's variance}``.
    """
    model.eval()
    tot, zs = 0.0, []
    for s in range(0, len(x), batch):
        tot += float(model.pair_loss(x[s:s + batch]).sum())
        zs.append(model.latent(x[s:s + batch]))
    z = torch.cat(zs) if zs else torch.zeros(0, model.config.z_dim)
    var = z.var(dim=0, unbiased=False) if len(z) > 1 else torch.zeros(model.config.z_dim)
    return {"loss": tot / max(1, len(x)), "latent_var": float(var.sum()), "latent_var_min": float(var.min())}


def check_latent(latent_var: float, min_var: float = MIN_LATENT_VAR) -> None:
    """XenError when the latent z has (near) zero variance across windows: the bottleneck collapsed, every
    window decodes to one template and the score is displacement, not abnormality."""
    if not latent_var > min_var:
        raise XenError(f"the interaction latent collapsed: variance of z across validation windows {latent_var:.3g} "
                       f"<= {min_var:g} (a dead bottleneck, e.g. a ReLU on phi_z); use latent_relu=False")


def check_beats_references(loss: float, refs: Mapping[str, float]) -> None:
    """XenError unless the held-out loss is below that of every trivial reference (:func:`reference_losses`)."""
    worse = {k: v for k, v in refs.items() if not loss < v}
    if worse:
        raise XenError(f"the interaction model does not beat {', '.join(worse)} on held-out windows "
                       f"(eq. im-loss {loss:.4g} vs " + ", ".join(f"{v:.4g}" for v in worse.values())
                       + "): train longer or check the data")


def train_interaction(
    clips: Mapping[str, TrackClip],
    config: InteractionConfig | None = None,
    options: TrainOptions | None = None,
    *,
    check: bool = True,
    min_latent_var: float = MIN_LATENT_VAR,
    val_clips: Sequence[str] | None = None,
    calibration_clips: Mapping[str, TrackClip] | None = None,
    **train_options: Any,
) -> tuple[Checkpoint, dict]:
    """Train the GRU-AE, calibrate its scores on the training clips and return the checkpoint.

    Args:
        clips: Normal-traffic clips.
        config: Model config (Sec. 6 sizes, deviations of :class:`InteractionConfig`).
        options: :class:`~xen_core.train_options.TrainOptions` (defaults:
            :data:`~xen_core.train_options.INTERACTION_DEFAULTS`, 10 epochs, Table 8's batch size and learning
            rate; ``model_rate_hz`` None: ``config.model_rate_hz``); ``train_options``: the same fields as
            keywords, which win.
        check: Also raise :class:`XenError` when the kept model does not beat copy-the-anchor on the
            validation windows (off only for smoke runs of a few steps). The latent-collapse check
            (every epoch) is always on.
        min_latent_var: The collapse threshold of :func:`check_latent`.
        val_clips: Names of the clips to validate on (instead of a seeded ``val_fraction`` split).
        calibration_clips: The normal clips to calibrate on (default: ``clips``), e.g. tracker boxes when the
            model trains on ground truth but runs on a tracker's boxes.

    Returns:
        ``(checkpoint, history)``; ``history["epochs"]`` has per epoch the validation loss, the latent
        variance and the two references of :func:`reference_losses`.
    """
    config = config or InteractionConfig()
    o = TrainOptions.resolve(options, train_options, INTERACTION_DEFAULTS)
    if o.model_rate_hz is not None:
        config.model_rate_hz = float(o.model_rate_hz)
    model_rate_hz = config.model_rate_hz
    torch.manual_seed(o.seed)
    rng = np.random.default_rng(o.seed)
    samples = pair_samples(clips, config, model_rate_hz, o.fps)
    if not samples:
        raise XenError("no pair of tracks is present for a whole window in the training clips")
    if val_clips is not None:
        val_names = sorted(n for n in samples if n in set(val_clips))
        train_names = sorted(n for n in samples if n not in set(val_clips))
    else:
        train_names, val_names = split_clips(list(samples), o.val_fraction, o.seed)
    x_train = np.concatenate([samples[n] for n in train_names])
    if val_names:
        x_val = np.concatenate([samples[n] for n in val_names])
    elif o.val_fraction > 0 and len(x_train) >= 10:
        perm = rng.permutation(len(x_train))
        n_val = max(1, int(round(o.val_fraction * len(x_train))))
        x_val, x_train = x_train[perm[:n_val]], x_train[perm[n_val:]]
    else:
        x_val = x_train[:0]
    xt, xv = torch.from_numpy(x_train), torch.from_numpy(x_val)
    x_check = xv if len(xv) else xt  # without validation windows the checks use the training windows
    refs = reference_losses(x_check, config.tau_std)

    model = GRUAE(config)
    train_loss: list[float] = []

    def batches(epoch: int):
        perm = torch.from_numpy(rng.permutation(len(xt)))
        for s in range(0, len(xt), o.batch_size):
            yield xt[perm[s:s + o.batch_size]]

    def loss_fn(x: torch.Tensor) -> torch.Tensor:
        loss = model.pair_loss(x).mean()  # mean eq. (im-loss) of the batch
        train_loss.append(float(loss.detach()))
        return loss

    def validate() -> dict[str, float]:
        return {**evaluate(model, x_check), **refs}

    def on_epoch(epoch: int, rec: dict) -> None:
        if o.progress:
            tqdm.write(f"epoch {epoch + 1}: validation loss {rec['loss']:.4g} | copy anchor {refs['copy_anchor']:.4g} "
                       f"| linear extrapolation {refs['linear_extrapolation']:.4g} | linear fit "
                       f"{refs['linear_fit']:.4g} | latent variance "
                       f"{rec['latent_var']:.3g} (min unit {rec['latent_var_min']:.3g})")
        check_latent(rec["latent_var"], min_latent_var)

    res = fit(model, loss_fn, batches, validate, epochs=o.epochs, lr=o.lr,
              steps_per_epoch=math.ceil(len(xt) / o.batch_size), max_steps=o.max_steps, desc="train interaction",
              progress=o.progress, on_epoch=on_epoch)
    best = res.history[res.best_epoch]
    if check:
        check_beats_references(best["loss"], refs)
    hist: dict = {"train_loss": train_loss, "val_loss": [r["loss"] for r in res.history], "epochs": res.history,
                  "train_clips": train_names, "val_clips": val_names, "n_train": int(len(xt)), "n_val": int(len(xv)),
                  "best_val_loss": res.best_val, "best": best, "references": refs, "steps": res.steps,
                  "train_seconds": res.seconds}

    # Calibrate on the model's own raw scores on all its training clips, streamed as online.
    scorer = InteractionScorer(model)
    scores = score_track_clips("interaction", scorer, calibration_clips or clips, model_rate_hz,
                               None if calibration_clips else o.fps, progress=o.progress)
    spec = get("interaction")
    calibration = calibrate_clips(scores, support=DEFAULT_SUPPORT, model_rate_hz=model_rate_hz, columns=["int"],
                                  lowpass=spec.lowpass, novelty=spec.novelty)
    m = {"validation_loss": res.best_val, "validation_copy_anchor": refs["copy_anchor"],
         "validation_linear_extrapolation": refs["linear_extrapolation"], "validation_linear_fit": refs["linear_fit"],
         "validation_latent_var": best["latent_var"],
         "validation_split": "clips" if val_names else ("samples" if len(xv) else "none (training windows)"),
         "train_clips": train_names, "val_clips": val_names, "n_train_windows": hist["n_train"],
         "n_val_windows": hist["n_val"], "epochs": len(res.history), "best_epoch": res.best_epoch + 1,
         "val_loss_per_epoch": hist["val_loss"], "latent_var_per_epoch": [r["latent_var"] for r in res.history],
         "steps": res.steps, "seed": o.seed, "batch_size": o.batch_size, "lr": o.lr,
         "optimizer": "Adam (no weight decay)",
         "model_rate_hz": model_rate_hz, "bad_boxes_in_calibration": scorer.bad_boxes, **(o.meta or {})}
    ck = Checkpoint("interaction", config.to_dict(), model.state_dict(), calibration, m)
    return ck, hist
