r"""Training the scene expert (Sec. 4.1, Sec. 6, Table 8) on normal driving clips.

1. Every clip is read at the model rate and its inputs are computed once
   (:class:`~xen_core.experts.scene.scorer.SceneFeatures`: scene image, DIS flow
   :math:`f_{t-1}` resized with scaling, disparity :math:`d_t`), optionally cached on disk
   (:func:`xen_core.experts.scene.clips.cached_clip`).
2. **FFP stage**: OFP and FFP jointly, Adam (no weight decay), batch 4, lr 2e-4
   (Table 8, :data:`~xen_core.train_options.SCENE_DEFAULTS`), loss :math:`L_2 + L_{grad} + L_{of}`
   with equal weights on the paper's sums (eq. L_ffp; ``losses.py`` divides the whole sum by
   :math:`H W`, one constant).
   A sample at time ``t`` is ``(f_{t-3:t-1}, I_t) -> (f_t, I_{t+1})``.
3. **STR stage**: OFP frozen; :math:`\hat f_t` is computed once for every
   sample; STR is trained with eq. (str-objective), batch 4, lr 2e-4.
   Both stages train through :func:`xen_core.training.fit`, the one training loop.
4. The validation clip(s) are never trained on; each stage keeps the weights
   of its epoch with the lowest validation loss.
5. Calibration: the trained :class:`~xen_core.experts.scene.scorer.SceneScorer` is run
   frame by frame over every training clip (the same code path as
   ``xen score scene``) and ``calibrate_clips`` fits ``ffp`` (support real)
   and ``str`` (support positive).

Augmentation (where the paper is silent): a random horizontal flip of the
whole sample (images, flows with u negated, disparity), since the normal
data here are ~600 frames.
"""
from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np
import torch
from tqdm import tqdm

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.experts.scene.clips import ClipData, cached_clip
from xen_core.scores.calibration import calibrate_clips
from xen_core.checkpoint import Checkpoint
from xen_core.inputs.depth import DepthProvider, make_depth_provider
from xen_core.errors import XenError
from xen_core.inputs.flow import FlowProvider, make_flow_provider
from xen_core.experts.scene.losses import LAMBDA_D, LAMBDA_TV, ffp_loss, neg_psnr, str_loss
from xen_core.experts.scene.model import SCENE_SIZE, T_FFP, SceneNets, SceneProfile
from xen_core.experts.scene.scorer import SceneFeatures, SceneScorer, flow_tensor, image_tensor
from xen_core.scores.io import ClipScores
from xen_core.train_options import SCENE_DEFAULTS, SCENE_EPOCHS_STR, TrainOptions
from xen_core.training import FitResult, fit, not_learned


def ffp_indices(clip: ClipData, t_ffp: int = T_FFP) -> list[int]:
    """Times ``t`` (0-based) with ``f_{t-T+1:t-1}``, ``f_t`` and ``I_{t+1}``: ``T-1 <= t <= N-2``."""
    return list(range(t_ffp - 1, len(clip) - 1))


def str_indices(clip: ClipData, t_ffp: int = T_FFP) -> list[int]:
    """Times ``t`` (0-based) with ``f_{t-T+1:t-1}`` and ``d_t``: ``T-1 <= t <= N-1``."""
    return list(range(t_ffp - 1, len(clip)))


def _past_flows(clip: ClipData, t: int, t_ffp: int) -> np.ndarray:
    return clip.flows[t - t_ffp + 1:t]


def ffp_batch(clips: Sequence[ClipData], items: Sequence[tuple[int, int]], t_ffp: int = T_FFP,
              flip: Sequence[bool] | None = None) -> tuple[torch.Tensor, ...]:
    """Tensors (past flows, I_t, f_t, I_{t+1}) for ``items`` = [(clip index, t)], optionally h-flipped."""
    past, img, flow, nxt = [], [], [], []
    for k, (c, t) in enumerate(items):
        clip = clips[c]
        p, i0, f, i1 = _past_flows(clip, t, t_ffp), clip.images[t], clip.flows[t], clip.images[t + 1]
        if flip is not None and flip[k]:
            p, f = _hflip_flow(p), _hflip_flow(f)
            i0, i1 = i0[:, ::-1], i1[:, ::-1]
        past.append(p)
        img.append(i0)
        flow.append(f)
        nxt.append(i1)
    return (flow_tensor(np.stack(past)), image_tensor(np.stack(img)),
            flow_tensor(np.stack(flow)[:, None]), image_tensor(np.stack(nxt)))


def _hflip_flow(f: np.ndarray) -> np.ndarray:
    out = f[..., :, ::-1, :].copy()
    out[..., 0] *= -1.0  # u changes sign under a horizontal flip
    return out


def random_crop(tensors: Sequence[torch.Tensor], crop: int | None, rng: np.random.Generator) -> list[torch.Tensor]:
    """The same random ``crop`` x ``crop`` window of every (B, C, H, W) tensor (all of one size); None: as is.

    The scene networks are fully convolutional, so a crop is a cheaper sample of the same
    function; ``crop`` must be a multiple of 8 (three 2x2 poolings in OFP and STR).
    """
    if crop is None:
        return list(tensors)
    h, w = tensors[0].shape[-2:]
    if crop > min(h, w) or crop % 8:
        raise XenError(f"crop {crop} must be a multiple of 8 and at most the scene size {h}x{w}")
    y, x = int(rng.integers(0, h - crop + 1)), int(rng.integers(0, w - crop + 1))
    return [t[..., y:y + crop, x:x + crop] for t in tensors]


def _batches(n: int, batch: int, rng: np.random.Generator) -> list[np.ndarray]:
    order = rng.permutation(n)
    return [order[i:i + batch] for i in range(0, n, batch)]


def _history(res: FitResult) -> dict[str, Any]:
    """A stage's record for the checkpoint's ``meta``: per-epoch losses, best epoch (1-based), steps."""
    return {"train_loss": [h["train_loss"] for h in res.history], "val_loss": [h["loss"] for h in res.history],
            "best_epoch": res.best_epoch + 1, "steps": res.steps, "seconds": round(res.seconds, 1),
            "val_terms": {k: v for k, v in res.history[res.best_epoch].items() if k not in ("epoch", "train_loss")}
            if res.history and res.best_epoch >= 0 else {}}


def train_ffp(nets: SceneNets, clips: Sequence[ClipData], train: Sequence[tuple[int, int]],
              val: Sequence[tuple[int, int]], epochs: int, batch: int = SCENE_DEFAULTS.batch_size,
              lr: float = SCENE_DEFAULTS.lr, rng: np.random.Generator | None = None, hflip: bool = True,
              max_steps: int | None = None, progress: bool = True, log: Callable[[str], None] | None = None,
              crop: int | None = None) -> FitResult:
    """Train OFP + FFP jointly with eq. (L_ffp) through :func:`xen_core.training.fit`; keep the best-validation weights.

    Args:
        nets: Networks (OFP and FFP are trained).
        clips: Precomputed clips.
        train: Training samples [(clip index, t)].
        val: Validation samples (may be empty: then the training loss of the epoch selects).
        epochs: Number of passes over ``train``.
        batch: Batch size (4, Table 8).
        lr: Learning rate (2e-4, Table 8).
        rng: Shuffling / flipping generator.
        hflip: Random horizontal flips.
        max_steps: Stop after this many optimiser steps in total (tests, bounded CPU runs).
        progress: Show a tqdm bar.
        log: Called with one line per epoch.
        crop: Train on random ``crop`` x ``crop`` windows of each batch (None: whole frames);
            validation always uses whole frames.

    Returns:
        :class:`~xen_core.training.FitResult`; its history holds ``train_loss``, ``loss`` (validation
        L_ffp), ``l2``, ``grad``, ``of`` and ``neg_psnr`` per epoch.
    """
    rng = rng or np.random.default_rng(0)
    t_ffp = nets.t_ffp
    last_train: list[float] = []

    def batches(ep: int) -> Iterable[list[tuple[int, int]]]:
        for idx in _batches(len(train), batch, rng):
            yield [train[i] for i in idx]

    def loss_fn(items: list[tuple[int, int]]) -> torch.Tensor:
        flip = rng.random(len(items)) < 0.5 if hflip else None
        past, img, flow, nxt = random_crop(ffp_batch(clips, items, t_ffp, flip), crop, rng)
        fhat = nets.ofp(past)
        loss, _ = ffp_loss(nets.ffp(img, fhat), nxt, fhat, flow)  # eq. (L_ffp)
        last_train.append(float(loss.detach()))
        return loss

    def validate() -> dict[str, float]:
        if val:
            return evaluate_ffp(nets, clips, val)
        return {"loss": float(np.mean(last_train)) if last_train else math.inf}

    def on_epoch(ep: int, rec: dict[str, Any]) -> None:
        last_train.clear()
        if log:
            log(f"ffp epoch {ep + 1}/{epochs}: train {rec['train_loss']:.4f} val {rec['loss']:.4f}"
                + (f" (psnr {-rec['neg_psnr']:.2f} dB)" if "neg_psnr" in rec else ""))

    return fit([nets.ofp, nets.ffp], loss_fn, batches, validate, epochs=epochs, lr=lr,
               steps_per_epoch=math.ceil(len(train) / batch), max_steps=max_steps, desc="ffp (OFP+FFP)",
               progress=progress, on_epoch=on_epoch)


@torch.inference_mode()
def evaluate_ffp(nets: SceneNets, clips: Sequence[ClipData], items: Sequence[tuple[int, int]],
                 batch: int = 8) -> dict[str, float]:
    """Mean L_ffp, its terms, mean s_ffp (-PSNR) and that of copying the last frame (``copy_neg_psnr``) over ``items``."""
    nets.eval()
    tot: dict[str, float] = {"loss": 0.0, "l2": 0.0, "grad": 0.0, "of": 0.0, "neg_psnr": 0.0, "copy_neg_psnr": 0.0}
    n = 0
    for i in range(0, len(items), batch):
        chunk = items[i:i + batch]
        past, img, flow, nxt = ffp_batch(clips, chunk, nets.t_ffp)
        fhat = nets.ofp(past)
        pred = nets.ffp(img, fhat)
        loss, parts = ffp_loss(pred, nxt, fhat, flow)
        k = len(chunk)
        tot["loss"] += float(loss) * k
        for key, v in parts.items():
            tot[key] += v * k
        tot["neg_psnr"] += float(neg_psnr((pred + 1) / 2, (nxt + 1) / 2).sum())
        tot["copy_neg_psnr"] += float(neg_psnr((img + 1) / 2, (nxt + 1) / 2).sum())  # reference: I_t as I^_{t+1}
        n += k
    return {k: v / max(n, 1) for k, v in tot.items()}


@torch.inference_mode()
def predict_flows(nets: SceneNets, clips: Sequence[ClipData], items: Sequence[tuple[int, int]], flip: bool = False,
                  batch: int = 8, progress: bool = False) -> torch.Tensor:
    """:math:`[\\hat f_t, d_t]` (N, 3, H, W) for STR samples, with the frozen OFP."""
    nets.ofp.eval()
    out = []
    for i in tqdm(range(0, len(items), batch), desc="ofp" + (" (flipped)" if flip else ""), unit="batch",
                  disable=not progress, leave=False):
        past, disp = [], []
        for c, t in items[i:i + batch]:
            p, d = _past_flows(clips[c], t, nets.t_ffp), clips[c].disps[t]
            if flip:
                p, d = _hflip_flow(p), d[:, ::-1]
            past.append(p)
            disp.append(d)
        fhat = nets.ofp(flow_tensor(np.stack(past)))
        out.append(torch.cat([fhat, torch.from_numpy(np.ascontiguousarray(np.stack(disp)))[:, None]], dim=1))
    return torch.cat(out) if out else torch.zeros(0, 3, 1, 1)


def train_str(nets: SceneNets, clips: Sequence[ClipData], train: Sequence[tuple[int, int]],
              val: Sequence[tuple[int, int]], epochs: int, batch: int = SCENE_DEFAULTS.batch_size,
              lr: float = SCENE_DEFAULTS.lr, lambda_d: float = LAMBDA_D, lambda_tv: float = LAMBDA_TV,
              rng: np.random.Generator | None = None, hflip: bool = True, max_steps: int | None = None,
              progress: bool = True, log: Callable[[str], None] | None = None, crop: int | None = None) -> FitResult:
    """Train STR with eq. (str-objective) through :func:`xen_core.training.fit`, OFP frozen.

    :math:`[\\hat f_t, d_t]` is computed once per sample with the frozen OFP (and once more
    h-flipped when ``hflip``); the best-validation STR weights are kept. Arguments as
    :func:`train_ffp`, plus the loss weights ``lambda_d`` and ``lambda_tv`` (Sec. 6).
    """
    rng = rng or np.random.default_rng(0)
    for p in nets.ofp.parameters():
        p.requires_grad_(False)  # Sec. 4.1: OFP is frozen while STR trains
    try:
        x_train = predict_flows(nets, clips, train, progress=progress)
        x_flip = predict_flows(nets, clips, train, flip=True, progress=progress) if hflip else None
        x_val = predict_flows(nets, clips, val) if val else None
        last_train: list[float] = []

        def batches(ep: int) -> Iterable[np.ndarray]:
            return _batches(len(train), batch, rng)

        def loss_fn(idx: np.ndarray) -> torch.Tensor:
            x = x_train[idx]
            if x_flip is not None:
                flip = torch.from_numpy(rng.random(len(idx)) < 0.5)
                x = torch.where(flip.view(-1, 1, 1, 1), x_flip[idx], x)
            (x,) = random_crop([x], crop, rng)
            loss = str_loss(nets.str(x), x, lambda_d, lambda_tv)  # eq. (str-objective)
            last_train.append(float(loss.detach()))
            return loss

        def validate() -> float:
            if x_val is None:
                return float(np.mean(last_train)) if last_train else math.inf
            return float(torch.cat([str_loss(nets.str(x_val[i:i + 8]), x_val[i:i + 8], lambda_d, lambda_tv,
                                             reduction="none") for i in range(0, len(x_val), 8)]).mean())

        def on_epoch(ep: int, rec: dict[str, Any]) -> None:
            last_train.clear()
            if log:
                log(f"str epoch {ep + 1}/{epochs}: train {rec['train_loss']:.4f} val {rec['loss']:.4f}")

        return fit(nets.str, loss_fn, batches, validate, epochs=epochs, lr=lr,
                   steps_per_epoch=math.ceil(len(train) / batch), max_steps=max_steps, desc="str",
                   progress=progress, on_epoch=on_epoch)
    finally:
        for p in nets.ofp.parameters():
            p.requires_grad_(True)


def scene_config(profile: SceneProfile, flow: FlowProvider, depth: DepthProvider,
                 size: tuple[int, int] = SCENE_SIZE, model_rate_hz: float = MODEL_RATE_HZ,
                 residual: bool = True) -> dict[str, Any]:
    """The checkpoint config: everything :func:`~xen_core.experts.scene.scorer.build_nets` and the scorer need."""
    return {
        "model": "xen-scene",
        "profile": profile.to_dict(),
        "size": [int(size[0]), int(size[1])],
        "t_ffp": T_FFP,
        "model_rate_hz": float(model_rate_hz),
        "flow_scale": 10.0,
        "flow": flow.config(),
        "depth": depth.config(),
        "lambda_d": LAMBDA_D,
        "lambda_tv": LAMBDA_TV,
        "loss_reduction": "pixel",  # losses.py: the paper's sums / (H W), s_str included
        "residual": bool(residual),  # D-residual (model.py); a config without the key: the paper's outputs
        "deviations": [
            "D-residual: OFP predicts f_{t-1} + a correction and FFP I_t backward-warped by f^_t + a correction "
            "(last convs zero-initialised, clipped to [-1, 1], no tanh)" if residual else None,
            "flow: OpenCV DIS instead of RAFT" if flow.name == "dis" else None,
            "disparity: inverse time-to-contact from flow divergence instead of MiDaS" if depth.name == "expansion"
            else None,
        ],
    }


def training_deviations(lr: float, crop: int | None, hflip: bool) -> list[str]:
    """The named deviations of a training run from Sec. 6 / Table 8 (for the checkpoint config)."""
    out = []
    if not math.isclose(lr, SCENE_DEFAULTS.lr):
        out.append(f"D-lr: Adam lr {lr:g} instead of Table 8's {SCENE_DEFAULTS.lr:g} (more progress per CPU minute)")
    if crop is not None:
        out.append(f"D-crop: trained on random {crop}x{crop} windows (scored on whole frames)")
    if hflip:
        out.append("D-flip: random horizontal flips (u negated)")
    return out


def calibration_scores(scorer: SceneScorer, clip: ClipData) -> ClipScores:
    """Stream a precomputed clip through ``scorer.step`` (the ``xen score scene`` code path)."""
    scorer.reset()
    ffp, strs = [], []
    flows = [None] + list(clip.flows)
    for j in range(len(clip)):
        s = scorer.step(clip.images[j], flows[j], clip.disps[j])
        ffp.append(np.nan if s["ffp"] is None else s["ffp"])
        strs.append(np.nan if s["str"] is None else s["str"])
    return ClipScores(clip.numbers.copy(), {"ffp": np.array(ffp), "str": np.array(strs)})


def split_samples(clips: Sequence[ClipData], val_names: Sequence[str], indices: Callable[[ClipData], list[int]],
                  val_fraction: float = 0.15) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """Training and validation samples: whole clips in ``val_names`` are validation.

    With no validation clip and a single clip, the last ``val_fraction`` of
    its samples (in time) are validation, less the ``T_ffp`` samples that
    share frames with the training part.
    """
    train, val = [], []
    for c, clip in enumerate(clips):
        idx = indices(clip)
        if clip.name in val_names:
            val += [(c, t) for t in idx]
        else:
            train += [(c, t) for t in idx]
    if not val_names and len(clips) == 1 and train:
        n = len(train)
        cut = int(round(n * (1 - val_fraction)))
        val = train[cut + T_FFP:]
        train = train[:cut]
    return train, val


def train_scene(sources: Sequence[Any], profile: SceneProfile, options: TrainOptions | None = None, *,
                val_clips: Sequence[str] | None = None, epochs_str: int = SCENE_EPOCHS_STR,
                flow: FlowProvider | None = None, depth: DepthProvider | None = None,
                size: tuple[int, int] = SCENE_SIZE, hflip: bool = True, log: Callable[[str], None] | None = print,
                cache_dir: str | Path | None = None, crop: int | None = None, residual: bool = True,
                require_reference: bool | None = None, **train_options: Any) -> tuple[Checkpoint, dict]:
    """Train FFP+OFP, then STR, calibrate, and return the checkpoint (not yet saved) and its history.

    Args:
        sources: :class:`xen_core.inputs.video.Source` objects (or specs) of normal driving.
        profile: The config: channel widths.
        options: :class:`~xen_core.train_options.TrainOptions` (defaults:
            :data:`~xen_core.train_options.SCENE_DEFAULTS`, Table 8's batch 4 and lr 2e-4, 6 epochs of the FFP
            stage, the model rate :data:`xen_core.MODEL_RATE_HZ`; ``max_steps`` caps each stage; ``seed`` seeds
            torch and the sample shuffling); ``train_options``: the same fields as keywords, which win.
        val_clips: Clip names held out for validation. Default: the last source when
            there are two or more, else the last 15% of the only clip.
        epochs_str: Epochs of the STR stage.
        flow: Flow provider (default: DIS with the profile's preset).
        depth: Disparity provider (default: the flow-expansion substitute).
        size: Scene resolution.
        hflip: Random horizontal-flip augmentation.
        log: Line logger.
        cache_dir: Folder for the per-clip flow/disparity cache (:func:`~xen_core.experts.scene.clips.cached_clip`);
            None: no cache.
        crop: Train both stages on random ``crop`` x ``crop`` windows (a multiple of 8), ~(size/crop)^2
            times cheaper per step; validation, calibration and scoring use whole frames. None: whole frames.
        residual: D-residual networks (``model.py``); False: the paper's outputs.
        require_reference: Raise :class:`XenError` when the kept FFP epoch does not predict the validation
            frames better (lower mean -PSNR) than copying the last frame. None (default): raise unless
            ``max_steps`` caps the run (:func:`~xen_core.training.not_learned`; a smoke run: then one warning line, and ``meta["beats_copy"]`` False).

    Returns:
        ``(checkpoint, history)``; ``history["ffp"]`` and ``history["str"]`` hold each stage's per-epoch
        records of :func:`~xen_core.training.fit`, ``history["train_clips"]`` / ``["val_clips"]`` the split.
    """
    from xen_core.inputs.video import Source, parse_source

    o = TrainOptions.resolve(options, train_options, SCENE_DEFAULTS)
    model_rate_hz = o.model_rate_hz
    t0 = time.time()
    torch.set_flush_denormal(True)  # subnormals slow CPU convs 5-10x (see SceneScorer)
    torch.manual_seed(o.seed)
    rng = np.random.default_rng(o.seed)
    flow = flow or make_flow_provider({"name": "dis", "preset": profile.flow_preset})
    depth = depth or make_depth_provider(None)
    srcs = [s if isinstance(s, Source) else parse_source(s) for s in sources]
    if not srcs:
        raise XenError("no training clips given")
    names = [s.clip for s in srcs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise XenError(f"clip names must be unique (folder name / video stem); repeated: {','.join(dup)}")
    features = SceneFeatures(flow, depth, size)
    clips = []
    for s in tqdm(srcs, desc="clips", unit="clip", disable=not o.progress):
        clip = cached_clip(s, features, model_rate_hz, cache_dir, o.progress)
        if len(clip) < T_FFP + 1:
            raise XenError(f"{s}: {len(clip)} frame(s) at {model_rate_hz:g} Hz; FFP needs at least {T_FFP + 1}")
        clips.append(clip)
    val = val_clips
    if val is None:
        val = [names[-1]] if len(srcs) >= 2 else []
    unknown = [v for v in val if v not in names]
    if unknown:
        raise XenError(f"validation clip(s) {','.join(unknown)} not among the training clips {','.join(names)}")
    if val and len(val) == len(names):
        raise XenError("every clip is a validation clip; nothing left to train on")
    tr_f, va_f = split_samples(clips, val, ffp_indices)
    tr_s, va_s = split_samples(clips, val, str_indices)
    if not tr_f:
        raise XenError("no training sample (clips too short)")
    if log:
        log(f"{len(clips)} clip(s), {sum(len(c) for c in clips)} frames at {model_rate_hz:g} Hz; "
            f"FFP samples {len(tr_f)} train / {len(va_f)} val; validation: {','.join(val) or 'last 15% of the clip'}")
    nets = SceneNets(profile, residual=residual)
    r_ffp = train_ffp(nets, clips, tr_f, va_f, o.epochs, o.batch_size, o.lr, rng, hflip, o.max_steps, o.progress, log,
                      crop)
    best = r_ffp.history[r_ffp.best_epoch] if r_ffp.history else {}
    if log and "copy_neg_psnr" in best:
        log(f"ffp kept epoch {r_ffp.best_epoch + 1}: validation PSNR {-best['neg_psnr']:.2f} dB, copying the last "
            f"frame {-best['copy_neg_psnr']:.2f} dB")
    beats_copy = best["neg_psnr"] < best["copy_neg_psnr"] if "copy_neg_psnr" in best else None
    if beats_copy is False:
        why = (f"FFP did not learn: validation PSNR {-best['neg_psnr']:.2f} dB (epoch {r_ffp.best_epoch + 1}) does "
               f"not beat copying the last frame, {-best['copy_neg_psnr']:.2f} dB")
        not_learned(why, o.max_steps, require_reference)
    r_str = train_str(nets, clips, tr_s, va_s, epochs_str, o.batch_size, o.lr, rng=rng, hflip=hflip,
                      max_steps=o.max_steps, progress=o.progress, log=log, crop=crop)
    config = scene_config(profile, flow, depth, size, model_rate_hz, residual)
    config["deviations"] = [d for d in config["deviations"] if d] + training_deviations(o.lr, crop, hflip)
    nets.eval()
    scorer = SceneScorer(nets, config, None, flow, depth)
    train_names = [c.name for c in clips if c.name not in val] or [c.name for c in clips]
    scores = {c.name: calibration_scores(scorer, c) for c in clips if c.name in train_names}
    calibration = calibrate_clips(scores, support=DEFAULT_SUPPORT, model_rate_hz=model_rate_hz, columns=["ffp", "str"])
    info = {
        "clips": {c.name: {"source": str(s), "frames": len(c), "first": int(c.numbers[0]), "last": int(c.numbers[-1]),
                           "role": "validation" if c.name in val else "train"} for s, c in zip(srcs, clips)},
        "frames_train": int(sum(len(c) for c in clips if c.name not in val)),
        "frames_val": int(sum(len(c) for c in clips if c.name in val)),
        "samples": {"ffp_train": len(tr_f), "ffp_val": len(va_f), "str_train": len(tr_s), "str_val": len(va_s)},
        "epochs": {"ffp": o.epochs, "str": epochs_str}, "beats_copy": beats_copy, "batch": o.batch_size, "lr": o.lr,
        "seed": o.seed, "hflip": hflip, "crop": crop,
        "ffp": _history(r_ffp),
        "str": _history(r_str),
        "max_steps": o.max_steps,
        "train_seconds": round(time.time() - t0, 1),
        **(o.meta or {}),
    }
    state = {k: v.detach().clone() for k, v in nets.state_dict().items()}
    hist = {"ffp": r_ffp.history, "str": r_str.history, "train_clips": train_names, "val_clips": list(val)}
    return Checkpoint("scene", config, state, calibration, info), hist
