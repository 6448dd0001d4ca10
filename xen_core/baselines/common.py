r"""What the four baselines share: frame helpers, the scorer base classes, clip scoring and image training.

Every baseline scorer (``conv_ae/scorer.py``, ``anopred/scorer.py``, ``fol/scorer.py``,
``fol_ensemble/scorer.py``) derives from :class:`BaselineScorer` and has

* ``column``: its score column (one of :data:`xen_core.experts.BASELINE_COLUMNS`) and checkpoint ``expert``;
* ``inputs``: what :meth:`update` needs, a subset of ``("image", "box", "flow")``;
* ``calibration``: a :class:`~xen_core.scores.calibration.Calibration` holding ``column``, fitted with
  :func:`~xen_core.scores.calibration.calibrate_clips` on the scorer's own scores on its training clips;
* ``from_checkpoint(path_or_None)`` (None: the shipped ``xen_core/weights/<column>.pt``), ``reset()``
  and ``update(rgb, boxes=None, flow=None) -> float | None`` (None while not ready).

``rgb`` is the frame, RGB uint8 HxWx3, at the model rate; ``boxes`` ``{track_id: [cx, cy, w, h]}``
normalised; ``flow`` the flow from the previous model-rate frame to this one, (H, W, 2) in pixels of
that field. A frame that is not an RGB uint8 image is counted in ``bad_frames`` and skipped (the
stream goes on; it returns None for that frame).

Image training (Conv-AE, AnoPred): every source (frame folder or video, ``PATH[@FPS][:FIRST-LAST]``)
is read at the model rate with :func:`xen_core.inputs.video.iter_frames` and downscaled once to the
model resolution (area interpolation, as the scorers do); an :class:`ImageTask` says how a model
turns a window of frames into a batch and a loss, and :func:`train_image` trains it through the one
loop :func:`xen_core.training.fit` (Adam without weight decay, Sec. 6), keeps the epoch with the
lowest validation loss and calibrates the streaming scorer on the training clips.

Imports flow one way: this module imports no baseline; ``conv_ae``, ``anopred``, ``fol`` import it;
``fol_ensemble`` imports ``anopred`` and ``fol``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, Sequence

import cv2
import numpy as np
import torch
from tqdm import tqdm

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.complexity import count_macs_both, count_params
from xen_core.errors import XenError
from xen_core.experts.offline import clip_frames, score_frames
from xen_core.inputs.frame import Frame
from xen_core.inputs.tracks import TrackClip
from xen_core.inputs.video import iter_frames
from xen_core.scores.calibration import Calibration, calibrate_clips
from xen_core.scores.io import ClipScores
from xen_core.training import fit, not_learned

#: Image baselines: batch 4 and lr 2e-4 by default (Table 8's FFP values; AnoPred's original lr too).
BATCH_SIZE = 4
LEARNING_RATE = 2e-4


# ------------------------------------------------------------------------------------------ frames
def valid_rgb(rgb) -> bool:
    """True for an RGB uint8 HxWx3 array of at least 8x8 pixels."""
    return (isinstance(rgb, np.ndarray) and rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3
            and rgb.shape[0] >= 8 and rgb.shape[1] >= 8)


def resize_rgb(rgb: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """``rgb`` at ``size`` = (H, W) with area interpolation (a no-op copy when already that size)."""
    if rgb.shape[:2] == tuple(size):
        return rgb.copy()
    return cv2.resize(rgb, (size[1], size[0]), interpolation=cv2.INTER_AREA)


def to_tensor01(img: np.ndarray) -> torch.Tensor:
    """uint8 (..., H, W, 3) -> float (..., 3, H, W) in [0, 1]."""
    t = torch.from_numpy(np.ascontiguousarray(img)).float() / 255.0
    return t.movedim(-1, -3)


def load_state(model: torch.nn.Module, state: Mapping, what: str, where: str) -> torch.nn.Module:
    """Load ``state`` into ``model`` (eval mode), or a one-line :class:`XenError` when it does not fit."""
    try:
        model.load_state_dict(dict(state))
    except (RuntimeError, KeyError, TypeError) as e:
        raise XenError(f"{where}: weights do not fit the {what} model ({str(e).splitlines()[0][:200]})") from None
    return model.eval()


def restrict_tracks(clip: TrackClip, first: int | None, last: int | None, name: str) -> TrackClip:
    """A copy of ``clip`` kept to frames ``first..last``, renamed ``name``.

    Frames ``first`` and ``last`` are made present (possibly empty) so that the clip's frame range,
    and so the model-rate grid of :meth:`TrackClip.iter_frames`, matches the frames of the source.
    """
    lo = clip.first_frame if first is None else first
    hi = clip.last_frame if last is None else last
    boxes = {f: b for f, b in clip.boxes.items() if lo <= f <= hi}
    if not any(boxes.values()):
        raise XenError(f"{clip.source}: no box in frames {lo}-{hi}")
    boxes.setdefault(lo, {})
    boxes.setdefault(hi, {})
    return TrackClip(name, dict(sorted(boxes.items())), clip.image_size, clip.fps, clip.labels, clip.source,
                     first_image=lo)


# ------------------------------------------------------------------------------------------ scorers
class BaselineScorer:
    """Base of the four baseline scorers: calibration, meta, model rate, bad-frame count, loading."""

    column = ""
    inputs: tuple[str, ...] = ()

    def _init_common(self, calibration: Calibration | None, meta: dict | None) -> None:
        self.calibration = calibration or Calibration()
        self.meta = dict(meta or {})
        self.rate = float(self.meta.get("rate_hz", MODEL_RATE_HZ))
        self.bad_frames = 0

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None):
        """Load ``path`` or, when None, the shipped ``xen_core/weights/<column>.pt``."""
        return cls.from_checkpoint_obj(resolve_checkpoint(path, cls.column))

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint):  # pragma: no cover - overridden
        """The scorer of a loaded checkpoint."""
        raise NotImplementedError

    def update(self, frame: Frame) -> dict[str, float | None]:
        """Score one model-rate frame (its image, and its boxes for the box baselines): ``{column: score}``."""
        return {self.column: self.score(frame.image, frame.boxes)}

    def score(self, rgb, boxes=None, flow=None) -> float | None:  # pragma: no cover - overridden
        """The baseline's score of frame t from its image (and boxes, flow); None while not ready."""
        raise NotImplementedError

    def _check(self, rgb) -> bool:
        if valid_rgb(rgb):
            return True
        self.bad_frames += 1
        return False


class ImageScorer(BaselineScorer):
    """An image baseline: one network built from its config dataclass (``MODEL(CONFIG.from_dict(...))``)."""

    MODEL: type = torch.nn.Module
    CONFIG: type = object

    def __init__(self, model: torch.nn.Module, calibration: Calibration | None = None, meta: dict | None = None) -> None:
        self.model = model.eval()
        self.config = model.config
        self._init_common(calibration, meta)
        self.reset()

    def reset(self) -> None:  # pragma: no cover - overridden
        """Start a new clip."""
        raise NotImplementedError

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint):
        """Rebuild the network from the checkpoint's config and weights."""
        return cls(ck.build(lambda cfg: cls.MODEL(cls.CONFIG.from_dict(cfg)), cls.column), ck.calibration, ck.meta)


def score_source(scorer, source, tracks: Mapping[int, Mapping[int, Sequence[float]]] | None = None,
                 rate: float | None = None, progress: bool = False) -> ClipScores:
    """Score one clip frame by frame: ``ClipScores(frames, {scorer.column: values})`` (NaN = not ready).

    The frames drive the clock (:func:`xen_core.experts.offline.clip_frames` at the model rate) and each kept
    frame's boxes (by input frame number) go to the scorer, exactly as ``xen evaluate`` does.

    Args:
        scorer: Any baseline scorer.
        source: A frames folder / video, a ``PATH[@FPS][:FIRST-LAST]`` spec or a ``video.Source``.
        tracks: ``{frame: {track_id: box}}`` (``TrackClip.boxes``); None: no object.
        rate: Model rate (default: the scorer's).
        progress: A tqdm bar over the frames.
    """
    frames = clip_frames(source, tracks or {}, model_rate_hz=rate or scorer.rate)
    return score_frames({scorer.column: scorer}, frames, progress=progress, desc=f"score {scorer.column}")


def profile_row(model: str, profile: str, build: Callable[[], torch.nn.Module],
                inputs: Callable[[], tuple[torch.Tensor, ...]], paper: tuple[int, int], note: str) -> dict:
    """Params and MACs of one profile of an image baseline, next to its row of Table 7.

    ``flops`` is :func:`xen_core.complexity.count_macs` in the ``"output"`` convention (ConvTranspose2d counted
    per output position), which reproduces Table 7; the note gives the ``"input"`` count too.

    Args:
        model: Its score column (``conv_ae``).
        profile: The profile name (``paper``, ``edge``).
        build: Builds the network of that profile.
        inputs: Its forward's inputs (batch 1).
        paper: Table 7's ``(params, flops)``.
        note: What the profile is (frames, size, widths).
    """
    macs = count_macs_both(build, inputs)
    return {"model": model, "profile": profile, "params": count_params(build()), "flops": float(macs["output"]),
            "paper_params": paper[0], "paper_flops": paper[1],
            "note": f"{note}; flops = MACs per frame with ConvTranspose2d counted per output position (the "
                    f"convention that reproduces Table 7); per input position it is {macs['input'] / 1e9:.2f}G."}


# ------------------------------------------------------------------------------------------ image training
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


def load_clip(name: str, frames, size: tuple[int, int]) -> ClipFrames:
    """Keep ``frames`` (an iterable of :class:`~xen_core.inputs.video.Frame`) at ``size``."""
    numbers, images = [], []
    for fr in frames:
        numbers.append(fr.index)
        images.append(resize_rgb(fr.image, size))
    if not images:
        raise XenError(f"clip {name}: no frames")
    return ClipFrames(name, np.array(numbers, np.int64), np.stack(images))


def load_sources(sources: Sequence, size: tuple[int, int], rate: float = MODEL_RATE_HZ,
                 progress: bool = False) -> list[ClipFrames]:
    """Every source at the model rate and ``size``; clip names must be unique."""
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
                batch: int = BATCH_SIZE, lr: float = LEARNING_RATE, seed: int = 0, hflip: bool = True) -> list[float]:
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
    require_reference: bool | None = None,
) -> tuple[Checkpoint, dict]:
    """Train an image baseline on normal sources through :func:`~xen_core.training.fit` and calibrate it.

    Args:
        task: The baseline (:data:`xen_core.baselines.conv_ae.train.TASK`, ...).
        sources: :class:`~xen_core.inputs.video.Source` list (ignored when ``clips`` is given).
        config: The model config (a profile, possibly with ``size`` changed).
        val: Clip names held out for validation (default: the last source).
        epochs, batch, lr, max_steps, seed: optimisation (``max_steps`` caps the total steps).
        rate: Model rate in Hz.
        hflip: Random horizontal flips of the whole sample (the only augmentation).
        progress, log: tqdm bars and a line logger.
        meta: Extra checkpoint meta (command, data, licence).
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
    if epochs < 1 or batch < 1 or not lr > 0:
        raise XenError("epochs and batch must be >= 1 and lr > 0")
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model, first = task.build(config), task.first(config)
    if clips is None:
        clips = load_sources(sources, tuple(config.size), rate, progress)
    train, valc = split_val(clips, val, first)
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

    res = fit(model, loss_fn, batches, validate, epochs=epochs, lr=lr, steps_per_epoch=math.ceil(len(tr_items) / batch),
              max_steps=max_steps, desc=f"train {task.kind}", progress=progress, on_epoch=on_epoch)
    best = res.history[res.best_epoch] if res.history else {}
    beats = res.best_val < best["reference"] if best.get("reference") is not None else None
    if beats is False:
        why = (f"{task.kind} did not learn: its best validation loss {res.best_val:.5f} (epoch {res.best_epoch + 1}) "
               f"does not beat the trivial reference, {task.reference_kind}, {best['reference']:.5f}")
        not_learned(why, max_steps, require_reference)
    t0 = time.time()
    scores = stream_scores(task.scorer(model), train)
    cal = calibrate_clips(scores, support=DEFAULT_SUPPORT, fs=rate, experts=[task.kind])
    m = {"validation_loss": res.best_val,
         "validation_loss_kind": task.loss_kind if va_items else "train loss (no validation clip)",
         "validation_reference_loss": best.get("reference"), "validation_reference_kind": task.reference_kind,
         "beats_reference": beats, "validation_score": best.get("score"), "validation_reference_score": best.get("score_reference"),
         "val_score_per_epoch": [h.get("score") for h in res.history],
         "best_epoch": res.best_epoch + 1, "epochs": len(res.history), "steps": res.steps, "batch_size": batch,
         "lr": lr, "optimizer": "Adam (no weight decay)", "trainer": "xen_core.training.fit", "seed": seed,
         "rate_hz": rate, "hflip": hflip, "train_clips": hist["train_clips"], "val_clips": hist["val_clips"],
         "frames_train": int(sum(len(c) for c in train)), "frames_val": int(sum(len(c) for c in valc)),
         "train_loss_first10": float(np.mean(hist["train_loss"][:10])),
         "train_loss_last10": float(np.mean(hist["train_loss"][-10:])), "val_loss_per_epoch": hist["val_loss"],
         "train_seconds": res.seconds, "calibration_seconds": time.time() - t0, **(meta or {})}
    cfg = config.to_dict()
    devs = list(task.deviations(config))
    if not math.isclose(lr, LEARNING_RATE):
        devs.append(f"D-lr: Adam lr {lr:g} instead of {LEARNING_RATE:g}")
    if devs:
        cfg["deviations"] = list(devs)
    return Checkpoint(task.kind, cfg, model.state_dict(), cal, m), hist
