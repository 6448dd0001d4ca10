r"""FOL training on normal tracks: the behavior expert's data and loss, through :func:`xen_core.training.fit`.

The samples and the loss are the behavior expert's (:mod:`xen_core.experts.behavior.train`: runs of a
track cut into windows with a burn-in, MSE of the :math:`\delta = 10` future normalised boxes), Adam
without weight decay, batch 16, lr 5e-4 (Table 8); whole clips are held out for validation (seeded
split) and the epoch with the lowest validation MSE is kept. The trivial reference a trained FOL must
beat on the validation windows is the zero-motion prediction (every future box = the current box).
The checkpoint (``expert = "fol"``) is calibrated on its own raw (not low-passed) unscaled scores on
the training clips, streamed exactly as online.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import torch

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.scorer import score_source
from xen_core.baselines.fol.model import fol_config, model_from_config
from xen_core.baselines.fol.scorer import FOLScorer
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.experts.behavior.model import BehaviorModel
from xen_core.experts.behavior.train import POSITIONS, batch_loss, prepare_runs, split_windows
from xen_core.inputs.frames import FrameSource
from xen_core.experts.offline import score_track_clips
from xen_core.inputs.tracks import TrackClip
from xen_core.scores.calibration import calibrate_clips
from xen_core.train_options import FOL_DEFAULTS, TrainOptions
from xen_core.training import fit, shuffled_batches


def zero_motion_mse(runs, wins, delta: int) -> float:
    """MSE of the zero-motion prediction (every future box = the box at t) on the loss steps of ``wins``.

    The same terms as :func:`xen_core.experts.behavior.train.batch_loss` (every step ``t`` of a window
    from its first loss step with a future box, up to ``delta`` future boxes, 4 coordinates).
    """
    sq, n = 0.0, 0
    for i, a, stop, first in wins:
        b = runs[i].boxes.astype(np.float64)
        L = len(b)
        for t in range(first, min(stop, L - 1)):
            fut = b[t + 1:t + 1 + delta]
            sq += float(((fut - b[t]) ** 2).sum())
            n += fut.size
    return sq / max(1, n)


def train_fol(
    tracks: Mapping[str, TrackClip],
    profile: str = "edge",
    options: TrainOptions | None = None,
    *,
    inputs: str | Sequence[str] = ("box", "flow"),
    frames: Mapping[str, Path] | None = None,
    sources: Mapping[str, object] | None = None,
    **train_options: Any,
) -> tuple[Checkpoint, dict]:
    """Train FOL on normal tracks and calibrate its ``fol`` score.

    Args:
        tracks: ``{clip: TrackClip}`` of normal traffic (fps set).
        profile: Its config by name, ``edge`` or ``paper`` widths (the network is :func:`fol_config` of it and
            ``inputs``).
        options: :class:`~xen_core.train_options.TrainOptions` (defaults:
            :data:`~xen_core.train_options.FOL_DEFAULTS`, 5 epochs, the behavior expert's batch size and learning
            rate, ``model_rate_hz`` :data:`xen_core.MODEL_RATE_HZ`; ``fps`` is unused: each clip's own);
            ``train_options``: the same fields as keywords, which win.
        inputs: ``box,flow`` (FOL) or ``box`` (when no frames exist, e.g. KITTI labels).
        frames: ``{clip: frames folder or video}`` (frame numbers as in the tracks; needed for flow).
        sources: ``{clip: video.Source}``; when given with a box+flow model, the calibration streams the
            frames with :func:`~xen_core.baselines.scorer.score_source` (frame-driven, as ``xen score fol``
            and ``xen evaluate`` do); otherwise it is track-driven.

    Returns:
        ``(checkpoint, history)``; ``history["train_loss"]`` has every step's MSE.
    """
    config = fol_config(profile, inputs)
    o = TrainOptions.resolve(options, train_options, FOL_DEFAULTS)
    frame_sources = None
    if "flow" in config.inputs:
        if not frames:
            raise XenError("FOL with flow needs the frames of every tracks clip (--frames); use --inputs box "
                           "for tracks without frames (e.g. KITTI labels)")
        missing = [c for c in tracks if c not in frames]
        if missing:
            raise XenError(f"no frames for tracks clip(s) {','.join(missing[:3])}")
        frame_sources = {c: FrameSource(frames[c], frame_base=1) for c in tracks}
    torch.manual_seed(o.seed)
    rng = np.random.default_rng(o.seed)
    runs, trunk = prepare_runs(dict(tracks), config, o.model_rate_hz, None, frame_sources, None, o.progress)
    if not runs:
        raise XenError("no track of the training clips is seen on two consecutive model-rate frames")
    train_names, val_names, w_train, w_val = split_windows(runs, o.val_fraction, o.seed, rng)
    if not w_train:
        raise XenError("no training window left after the validation split")
    model = BehaviorModel(config)
    hist: dict = {"train_loss": [], "val_loss": [], "train_clips": train_names, "val_clips": val_names,
                  "n_train": len(w_train), "n_val": len(w_val)}
    steps_per_epoch = math.ceil(len(w_train) / o.batch_size)
    reference = zero_motion_mse(runs, w_val, config.delta) if w_val else None

    def batches(_epoch: int):
        return shuffled_batches(w_train, o.batch_size, rng)

    def loss_fn(wins) -> torch.Tensor:
        sq, n = batch_loss(model, runs, wins, trunk, POSITIONS, rng)
        loss = sq / max(1, n)  # MSE
        hist["train_loss"].append(float(loss.detach()))
        return loss

    def validate() -> float:
        if not w_val:
            return float(np.mean(hist["train_loss"][-steps_per_epoch:]))
        tot, n = 0.0, 0
        for s in range(0, len(w_val), 64):
            sq, k = batch_loss(model, runs, w_val[s:s + 64], trunk)
            tot, n = tot + float(sq), n + k
        return tot / max(1, n)

    res = fit(model, loss_fn, batches, validate, epochs=o.epochs, lr=o.lr, steps_per_epoch=steps_per_epoch,
              max_steps=o.max_steps, desc="train fol", progress=o.progress,
              on_epoch=lambda ep, rec: hist["val_loss"].append(rec["loss"]))
    hist.update(best_val_loss=res.best_val, steps=res.steps)

    scorer = FOLScorer(model_from_config(config.to_dict(), model.state_dict()))
    if sources is not None and "flow" in config.inputs:
        clips = {c: score_source(scorer, sources[c], tracks[c].boxes, o.model_rate_hz, progress=o.progress)
                 for c in tracks}
    else:
        clips = score_track_clips("fol", scorer, dict(tracks), o.model_rate_hz, progress=o.progress)
    cal = calibrate_clips(clips, support=DEFAULT_SUPPORT, model_rate_hz=o.model_rate_hz, columns=["fol"])
    m = {"validation_loss": res.best_val,
         "validation_loss_kind": ("MSE of normalised boxes over the delta=10 horizon" if w_val
                                  else "train loss (no validation window)"),
         "validation_reference_loss": reference,
         "validation_reference_kind": "zero-motion prediction (every future box = the current box)",
         "validation_split": "clips" if val_names else ("windows" if w_val else "none"),
         "train_clips": train_names, "val_clips": val_names, "n_train_windows": len(w_train),
         "n_val_windows": len(w_val), "steps": res.steps, "epochs": len(res.history),
         "best_epoch": res.best_epoch + 1, "batch_size": o.batch_size, "lr": o.lr,
         "optimizer": "Adam (no weight decay)",
         "trainer": "xen_core.training.fit", "seed": o.seed, "model_rate_hz": o.model_rate_hz,
         "inputs": list(config.inputs),
         "profile": profile, "calibration_clips": sorted(clips),
         "train_loss_first10": float(np.mean(hist["train_loss"][:10])),
         "train_loss_last10": float(np.mean(hist["train_loss"][-10:])),
         "val_loss_per_epoch": list(hist["val_loss"]), "train_seconds": res.seconds, **(o.meta or {})}
    cfg = {**config.to_dict(), "profile": profile}
    return Checkpoint("fol", cfg, model.state_dict(), cal, m), hist
