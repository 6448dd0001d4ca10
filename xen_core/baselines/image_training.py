r"""Image-baseline training (Conv-AE, AnoPred): clips at the model rate and resolution, samples, and the trainer.

Every source (frame folder or video, ``PATH[@FPS][:FIRST-LAST]``) is read at the model rate with
:func:`xen_core.inputs.video.iter_frames` and downscaled once to the model resolution (area interpolation,
as the scorers do); an :class:`ImageTask` says how a model turns a window of frames into a batch and a
loss, and :func:`train_image` trains it through the one loop :func:`xen_core.training.fit` (Adam without
weight decay, Sec. 6), keeps the epoch with the lowest validation loss and calibrates the streaming
scorer on the training clips. Its options are :class:`~xen_core.train_options.TrainOptions`, defaults
:data:`~xen_core.train_options.IMAGE_DEFAULTS`.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np
import torch
from tqdm import tqdm

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.frames import resize_rgb, to_tensor01
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.experts import DEFAULT_SUPPORT
from xen_core.inputs.video import iter_frames
from xen_core.scores.calibration import calibrate_clips
from xen_core.scores.io import ClipScores
from xen_core.train_options import IMAGE_DEFAULTS, TrainOptions
from xen_core.training import fit, not_learned


@dataclass
class ClipFrames:
    """One clip at the model rate and resolution: input frame ``numbers`` and ``images`` (N, H, W, 3) uint8."""

    name: str
    numbers: np.ndarray
    images: np.ndarray

    def __len__(self) -> int:
        return len(self.numbers)


@dataclass(frozen=True)
class ImageTask:
    """How one image baseline trains.

    Attributes:
        kind: Checkpoint expert and score column (``conv_ae`` / ``anopred``).
        build: Config to a fresh network.
        first: Config to the first frame index with a full input window (a sample at ``t >= first``).
        make_batch: ``(config, clips, items, flip)`` to ``(input, target)`` tensors.
        loss: ``(model output, target)`` to the scalar training loss.
        reference: ``(target, input, mean_frame)`` to a trivial prediction of ``target`` (the loss of
            this prediction on the validation clips is the reference a trained model must beat), or None.
        reference_kind: What the reference is, for the model card.
        scorer: The streaming scorer class (``scorer(model)``).
        loss_kind: What the loss is, for the model card.
        score: ``(model output, target)`` to the per-sample anomaly score the scorer streams (lower = better
            predicted), or None; the validation reports its mean for the model and for ``reference``.
        deviations: Config to the named deviations from the paper (stored in the checkpoint config).
    """

    kind: str
    build: Callable
    first: Callable
    make_batch: Callable
    loss: Callable
    reference: Callable | None
    reference_kind: str
    scorer: type
    loss_kind: str
    score: Callable | None = None
    deviations: Callable = lambda config: []


def resized_clip(name: str, frames, size: tuple[int, int]) -> ClipFrames:
    """Keep ``frames`` (an iterable of :class:`~xen_core.inputs.video.Frame`) at ``size``."""
    numbers, images = [], []
    for fr in frames:
        numbers.append(fr.index)
        images.append(resize_rgb(fr.image, size))
    if not images:
        raise XenError(f"clip {name}: no frames")
    return ClipFrames(name, np.array(numbers, np.int64), np.stack(images))


def load_sources(sources: Sequence, size: tuple[int, int], model_rate_hz: float = MODEL_RATE_HZ,
                 progress: bool = False) -> list[ClipFrames]:
    """Every source at the model rate and ``size``; clip names must be unique."""
    out, seen = [], set()
    for src in tqdm(sources, desc="read clips", unit="clip", disable=not progress):
        if src.clip in seen:
            raise XenError(f"two sources have the clip name {src.clip!r}")
        seen.add(src.clip)
        out.append(resized_clip(src.clip, iter_frames(src, model_rate_hz=model_rate_hz), size))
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


def sample_indices(clips: Sequence[ClipFrames], first: int) -> list[tuple[int, int]]:
    """``(clip index, t)`` of every sample: ``first <= t < len``."""
    return [(c, t) for c, clip in enumerate(clips) for t in range(first, len(clip))]


def window_tensor(clip: ClipFrames, lo: int, hi: int, flip: bool) -> torch.Tensor:
    """Frames ``lo..hi-1`` of ``clip`` as (n, 3, H, W) in [0, 1], optionally flipped horizontally."""
    win = clip.images[lo:hi]
    if flip:
        win = win[:, :, ::-1]
    return to_tensor01(win)


def stream_scores(scorer, clips: Sequence[ClipFrames]) -> dict[str, ClipScores]:
    """Run the streaming scorer over stored clips (images already at the model size: resize is a no-op)."""
    out = {}
    for c in clips:
        scorer.reset()
        vals = [scorer.score(img) for img in c.images]
        out[c.name] = ClipScores(c.numbers.copy(), {scorer.column: np.array([np.nan if v is None else v for v in vals])})
    return out


def _mean_loss(task: ImageTask, model, config, clips, items, batch: int = 8, mean_frame=None) -> dict[str, float]:
    """Mean loss over ``items`` (weighted by batch size), and that of the trivial reference."""
    tot, ref, sc, sc_ref, n = 0.0, 0.0, 0.0, 0.0, 0
    use_ref = task.reference is not None and mean_frame is not None
    with torch.no_grad():
        for s in range(0, len(items), batch):
            part = items[s:s + batch]
            x, y = task.make_batch(config, clips, part, None)
            pred = model(x)
            tot += float(task.loss(pred, y)) * len(part)
            if task.score is not None:
                sc += float(task.score(pred, y).sum())
            if use_ref:
                r = task.reference(y, x, mean_frame)
                ref += float(task.loss(r, y)) * len(part)
                if task.score is not None:
                    sc_ref += float(task.score(r, y).sum())
            n += len(part)
    out = {"loss": tot / max(1, n)}
    if task.score is not None:
        out["score"] = sc / max(1, n)
    if use_ref:
        out["reference"] = ref / max(1, n)
        if task.score is not None:
            out["score_reference"] = sc_ref / max(1, n)
    return out


def mean_frame(clips: Sequence[ClipFrames]) -> torch.Tensor:
    """The per-pixel mean training frame, (3, H, W) in [0, 1] (the trivial references use it)."""
    acc = sum(c.images.astype(np.float64).sum(0) for c in clips)
    n = sum(len(c) for c in clips)
    return torch.from_numpy((acc / max(1, n) / 255.0).astype(np.float32)).permute(2, 0, 1).contiguous()


def train_steps(task: ImageTask, model: torch.nn.Module, config, clips: Sequence[ClipFrames], items, steps: int,
                batch: int = IMAGE_DEFAULTS.batch_size, lr: float = IMAGE_DEFAULTS.lr, seed: int = 0,
                hflip: bool = True) -> list[float]:
    """``steps`` random batches through :func:`~xen_core.training.fit` (tests, smoke runs): every step's loss."""
    rng = np.random.default_rng(seed)
    losses: list[float] = []

    def batches(_epoch: int):
        for _ in range(steps):
            idx = rng.choice(len(items), size=min(batch, len(items)), replace=False)
            part = [items[i] for i in idx]
            yield task.make_batch(config, clips, part, rng.random(len(part)) < 0.5 if hflip else None)

    def loss_fn(b):
        loss = task.loss(model(b[0]), b[1])
        losses.append(float(loss.detach()))
        return loss

    fit(model, loss_fn, batches, lambda: 0.0, epochs=1, lr=lr, steps_per_epoch=steps, desc=f"train {task.kind}",
        progress=False)
    return losses


def train_image(
    task: ImageTask,
    sources: Sequence,
    config,
    options: TrainOptions | None = None,
    *,
    val_clips: Sequence[str] | None = None,
    hflip: bool = True,
    log: Callable[[str], None] | None = None,
    clips: list[ClipFrames] | None = None,
    require_reference: bool | None = None,
    **train_options: Any,
) -> tuple[Checkpoint, dict]:
    """Train an image baseline on normal sources through :func:`~xen_core.training.fit` and calibrate it.

    Args:
        task: The baseline (:data:`xen_core.baselines.conv_ae.train.TASK`, ...).
        sources: :class:`~xen_core.inputs.video.Source` list (ignored when ``clips`` is given).
        config: The model config (a profile, possibly with ``size`` changed).
        options: :class:`~xen_core.train_options.TrainOptions` (defaults:
            :data:`~xen_core.train_options.IMAGE_DEFAULTS`, 10 epochs, batch 4, lr 2e-4, the model rate
            :data:`xen_core.MODEL_RATE_HZ`; ``max_steps`` caps the total steps); ``train_options``: the same
            fields as keywords, which win.
        val_clips: Clip names held out for validation (default: the last source).
        hflip: Random horizontal flips of the whole sample (the only augmentation).
        log: A line logger.
        clips: Already loaded clips (tests).
        require_reference: Raise :class:`XenError` when the kept epoch's validation loss does not beat the
            task's trivial reference on the validation clips (a model that did not learn is not written).
            None (default): raise unless ``max_steps`` caps the run (a smoke run: one warning line instead,
            and ``meta["beats_reference"]`` False).

    Returns:
        ``(checkpoint, history)``; the checkpoint holds the weights of the epoch with the lowest
        validation loss and the calibration of its column on the training clips (streamed by the
        scorer, the same code path as ``xen score``).
    """
    o = TrainOptions.resolve(options, train_options, IMAGE_DEFAULTS)
    batch, lr, model_rate_hz = o.batch_size, o.lr, o.model_rate_hz
    if o.epochs < 1 or batch < 1 or not lr > 0:
        raise XenError("epochs and batch must be >= 1 and lr > 0")
    torch.manual_seed(o.seed)
    rng = np.random.default_rng(o.seed)
    model, first = task.build(config), task.first(config)
    if clips is None:
        clips = load_sources(sources, tuple(config.size), model_rate_hz, o.progress)
    train, valc = split_val(clips, val_clips, first)
    tr_items, va_items = sample_indices(train, first), sample_indices(valc, first)
    if not tr_items:
        raise XenError(f"{task.kind}: no training sample; every clip needs at least {first + 1} frames at the "
                       f"model rate")
    mframe = mean_frame(train)
    hist: dict = {"train_loss": [], "val_loss": [], "train_clips": [c.name for c in train],
                  "val_clips": [c.name for c in valc], "n_train": len(tr_items), "n_val": len(va_items)}

    def batches(_epoch: int):
        order = rng.permutation(len(tr_items))
        for s in range(0, len(order), batch):
            part = [tr_items[i] for i in order[s:s + batch]]
            yield task.make_batch(config, train, part, rng.random(len(part)) < 0.5 if hflip else None)

    def loss_fn(b):
        loss = task.loss(model(b[0]), b[1])
        hist["train_loss"].append(float(loss.detach()))
        return loss

    def validate():
        if not va_items:  # no validation clip: the epoch's mean training loss decides
            n = max(1, math.ceil(len(tr_items) / batch))
            return float(np.mean(hist["train_loss"][-n:]))
        return _mean_loss(task, model, config, valc, va_items, mean_frame=mframe)

    def on_epoch(ep: int, rec: dict) -> None:
        hist["val_loss"].append(rec["loss"])
        if log:
            ref = f", reference {rec['reference']:.5f}" if "reference" in rec else ""
            if "score" in rec:
                ref += f"; score {rec['score']:.4f}" + (f" (reference {rec['score_reference']:.4f})"
                                                         if "score_reference" in rec else "")
            log(f"{task.kind} epoch {ep + 1}: train {rec['train_loss']:.5f}, val {rec['loss']:.5f}{ref}")

    res = fit(model, loss_fn, batches, validate, epochs=o.epochs, lr=lr,
              steps_per_epoch=math.ceil(len(tr_items) / batch), max_steps=o.max_steps, desc=f"train {task.kind}",
              progress=o.progress, on_epoch=on_epoch)
    best = res.history[res.best_epoch] if res.history else {}
    beats = res.best_val < best["reference"] if best.get("reference") is not None else None
    if beats is False:
        why = (f"{task.kind} did not learn: its best validation loss {res.best_val:.5f} (epoch {res.best_epoch + 1}) "
               f"does not beat the trivial reference, {task.reference_kind}, {best['reference']:.5f}")
        not_learned(why, o.max_steps, require_reference)
    t0 = time.time()
    scores = stream_scores(task.scorer(model), train)
    cal = calibrate_clips(scores, support=DEFAULT_SUPPORT, model_rate_hz=model_rate_hz, columns=[task.kind])
    m = {"validation_loss": res.best_val,
         "validation_loss_kind": task.loss_kind if va_items else "train loss (no validation clip)",
         "validation_reference_loss": best.get("reference"), "validation_reference_kind": task.reference_kind,
         "beats_reference": beats, "validation_score": best.get("score"), "validation_reference_score": best.get("score_reference"),
         "val_score_per_epoch": [h.get("score") for h in res.history],
         "best_epoch": res.best_epoch + 1, "epochs": len(res.history), "steps": res.steps, "batch_size": batch,
         "lr": lr, "optimizer": "Adam (no weight decay)", "trainer": "xen_core.training.fit", "seed": o.seed,
         "model_rate_hz": model_rate_hz, "hflip": hflip, "train_clips": hist["train_clips"],
         "val_clips": hist["val_clips"],
         "frames_train": int(sum(len(c) for c in train)), "frames_val": int(sum(len(c) for c in valc)),
         "train_loss_first10": float(np.mean(hist["train_loss"][:10])),
         "train_loss_last10": float(np.mean(hist["train_loss"][-10:])), "val_loss_per_epoch": hist["val_loss"],
         "train_seconds": res.seconds, "calibration_seconds": time.time() - t0, **(o.meta or {})}
    cfg = config.to_dict()
    devs = list(task.deviations(config))
    if not math.isclose(lr, IMAGE_DEFAULTS.lr):
        devs.append(f"D-lr: Adam lr {lr:g} instead of {IMAGE_DEFAULTS.lr:g}")
    if devs:
        cfg["deviations"] = list(devs)
    return Checkpoint(task.kind, cfg, model.state_dict(), cal, m), hist
