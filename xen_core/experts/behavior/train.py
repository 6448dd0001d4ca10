"""Training of the behavior expert on normal tracks (Sec. 4.3, Table 8).

Each track is cut into contiguous runs at the model rate (a tracker gap ends a run). A training
window starts at the run's first step with zero hidden states, as in the stream, or further on
with a burn-in of ``BURN_IN`` steps whose outputs carry no loss (the GRU state since the first
appearance is approximated by the last ``BURN_IN`` steps; this keeps long parked-car tracks
affordable). At every loss step t the decoder predicts t+1 .. t+delta from the anchor X_t and
the loss is the MSE against the future boxes of the track that exist (Sec. 4.3: "We train the
behavior expert with the mean squared error"). Adam without weight decay, batch 16, learning
rate 5e-4 (Table 8, :data:`~xen_core.train_options.BEHAVIOR_DEFAULTS`), constant; the weights with the
lowest validation loss are kept.

Flow / image need frames (``frames`` maps a clip to a :class:`~xen_core.inputs.frames.FrameSource`).
Flow features and MobileNetV2 trunk outputs are computed once per kept frame, exactly as the
scorer does online (DIS flow from the previous kept frame; zeros on a clip's first frame).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np
import torch
from tqdm import tqdm

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.inputs.flow import DISFlow, FlowStream
from xen_core.inputs.frames import FrameSource, with_images
from xen_core.experts.behavior.model import BehaviorConfig, BehaviorModel, constant_velocity_boxes
from xen_core.experts.behavior.scorer import BehaviorScorer, flow_features
from xen_core.experts import get
from xen_core.scores.calibration import calibrate_clips
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.inputs.tracks import TrackClip, sanitize_boxes, split_clips
from xen_core.train_options import BEHAVIOR_DEFAULTS, TrainOptions
from xen_core.training import fit, shuffled_batches

WINDOW = 48
BURN_IN = 16
POSITIONS = 12  # decoded loss steps per training window (of up to WINDOW - BURN_IN = 32)


@dataclass
class Run:
    """One contiguous run of a track: boxes (L, 4), flow features (L, 50) or None, image rows (L,) or None."""

    clip: str
    boxes: np.ndarray
    flow: np.ndarray | None
    image_idx: np.ndarray | None


def prepare_runs(clips: Mapping[str, TrackClip], config: BehaviorConfig, model_rate_hz: float = MODEL_RATE_HZ,
                 fps: float | None = None, frames: Mapping[str, FrameSource] | None = None,
                 backbone: torch.nn.Module | None = None, progress: bool = False
                 ) -> tuple[list[Run], torch.Tensor | None]:
    """Cut tracks into runs and precompute their flow features and trunk outputs.

    Returns:
        ``(runs, trunk)``: ``trunk`` is (F, 320, h, w) for the image modality (rows indexed by
        ``Run.image_idx``), else None.
    """
    need = [m for m in config.inputs if m != "box"]
    frames = frames or {}
    if need:
        missing = [c for c in clips if c not in frames]
        if missing:
            raise XenError(f"--inputs {','.join(config.inputs)} needs frames for every clip; none for "
                           f"{','.join(missing[:3])} (give --frames)")
    from xen_core.experts.behavior.backbone import preprocess

    runs: list[Run] = []
    trunk_rows: list[torch.Tensor] = []
    for name, clip in tqdm(clips.items(), desc="prepare tracks", unit="clip", disable=not progress):
        flows = FlowStream(DISFlow()) if "flow" in config.inputs else None
        open_runs: dict[int, dict] = {}
        step = -1
        for fr in with_images(clip.frames(fps or clip.fps, model_rate_hz), frames[name] if need else None):
            boxes = fr.boxes
            step += 1
            clean, _ = sanitize_boxes(boxes)
            extra = {"flow": flows.update(fr.image) if flows is not None else None, "image": fr.image}
            ids = sorted(clean)
            feats = None
            if "flow" in config.inputs and ids:
                fl = extra.get("flow")
                feats = (np.zeros((len(ids), config.flow_dim), np.float32) if fl is None else
                         flow_features(fl, np.stack([clean[i] for i in ids]), config.roi).numpy())
            img_row = -1
            if "image" in config.inputs and extra.get("image") is not None:
                with torch.no_grad():
                    trunk_rows.append(backbone(preprocess(extra["image"], config.image_size))[0])
                img_row = len(trunk_rows) - 1
            for n, i in enumerate(ids):
                r = open_runs.get(i)
                if r is None or r["last"] != step - 1:
                    if r is not None:
                        runs.append(_close(name, r))
                    r = open_runs[i] = {"boxes": [], "flow": [], "img": []}
                r["last"] = step
                r["boxes"].append(clean[i])
                r["flow"].append(feats[n] if feats is not None else None)
                r["img"].append(img_row)
        runs += [_close(name, r) for r in open_runs.values()]
    runs = [r for r in runs if len(r.boxes) >= 2]
    if "image" in config.inputs:
        if not trunk_rows:
            raise XenError("no frame could be read for the image modality")
        # a frame without an image uses the zero embedding, as the scorer does: row -1 -> a zero-trunk row
        trunk_rows.append(torch.zeros_like(trunk_rows[0]))
        trunk = torch.stack(trunk_rows)
        return runs, trunk
    return runs, None


def _close(name: str, r: dict) -> Run:
    flow = np.stack(r["flow"]).astype(np.float32) if r["flow"] and r["flow"][0] is not None else None
    img = np.array(r["img"], dtype=np.int64) if any(v != -1 for v in r["img"]) or r["img"] else None
    return Run(name, np.stack(r["boxes"]).astype(np.float32), flow, img)


def windows(runs: list[Run], window: int = WINDOW, burn_in: int = BURN_IN) -> list[tuple[int, int, int, int]]:
    """``(run, start, stop, first_loss_step)`` windows covering every step of every run once with a loss."""
    out = []
    for n, r in enumerate(runs):
        L = len(r.boxes)
        a = 0
        while True:
            stop = min(L, a + window)
            first = a if a == 0 else a + burn_in
            if first < stop - 1:  # at least one loss step with a future box
                out.append((n, a, stop, first))
            if stop >= L:
                break
            a = stop - burn_in
    return out


def _gather(model: BehaviorModel, runs: list[Run], wins: list[tuple[int, int, int, int]],
            trunk: torch.Tensor | None, positions: int | None = None, rng: np.random.Generator | None = None
            ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
    """Run the encoders over a batch of windows and decode at the loss steps.

    Returns:
        ``(pred, target, mask, anchor, previous)``: (S, delta, 4) predictions, future boxes and their
        (S, delta, 1) existence mask, and the (S, 4) boxes X_t and X_{t-1} of each loss step (X_t when the
        run starts at t), for the references.
    """
    c = model.config
    B = len(wins)
    T = max(stop - a for _, a, stop, _ in wins)
    box = torch.zeros(B, T, 4)
    before = torch.zeros(B, 4)  # X_{a-1} of each window (X_a at a run's first step), for box_features
    flow = torch.zeros(B, T, c.flow_dim) if model.use_flow else None
    img = torch.full((B, T), -1, dtype=torch.long) if model.use_image else None
    for b, (n, a, stop, _) in enumerate(wins):
        r = runs[n]
        box[b, :stop - a] = torch.from_numpy(r.boxes[a:stop])
        before[b] = torch.from_numpy(r.boxes[max(a - 1, 0)])
        if flow is not None:
            flow[b, :stop - a] = torch.from_numpy(r.flow[a:stop])
        if img is not None:
            img[b, :stop - a] = torch.from_numpy(r.image_idx[a:stop])
    hb, hf = model.init_state(B)
    hs_b, hs_f = [], []
    for k in range(T):
        prev_k = box[:, k - 1] if k else before
        hb, hf = model.encode(model.box_features(box[:, k], prev_k), flow[:, k] if flow is not None else None, hb, hf)
        hs_b.append(hb)
        hs_f.append(hf)
    sel_b, sel_k, targets, masks, prev = [], [], [], [], []
    for b, (n, a, stop, first) in enumerate(wins):
        r = runs[n]
        L = len(r.boxes)
        steps = [t for t in range(first, stop) if t < L - 1]
        if positions and rng is not None and len(steps) > positions:
            steps = sorted(rng.choice(steps, positions, replace=False).tolist())
        for t in steps:
            fut = np.zeros((c.delta, 4), np.float32)
            m = np.zeros((c.delta, 1), np.float32)
            kmax = min(c.delta, L - 1 - t)
            if kmax <= 0:
                continue
            fut[:kmax] = r.boxes[t + 1:t + 1 + kmax]
            m[:kmax] = 1
            sel_b.append(b)
            sel_k.append(t - a)
            targets.append(fut)
            masks.append(m)
            prev.append(r.boxes[max(t - 1, 0)])
    sb, sk = torch.tensor(sel_b), torch.tensor(sel_k)
    Hb = torch.stack(hs_b, 1)[sb, sk]
    Hf = torch.stack(hs_f, 1)[sb, sk] if model.use_flow else None
    E = None
    if model.use_image:
        rows = img[sb, sk]
        E = model.embed_image(trunk[rows])  # row -1 is the zero-trunk row
    anchor = box[sb, sk]
    previous = torch.from_numpy(np.stack(prev))
    pred = model.decode(anchor, Hb, Hf, E, previous)
    tgt, msk = torch.from_numpy(np.stack(targets)), torch.from_numpy(np.stack(masks))
    return pred, tgt, msk, anchor, previous


def split_windows(runs: list[Run], val_fraction: float, seed: int, rng: np.random.Generator,
                  val_clips: Sequence[str] | None = None) -> tuple[list[str], list[str], list, list]:
    """``(train clips, validation clips, train windows, validation windows)``: the given ``val_clips``, else a
    clip split when there are enough clips (:func:`split_clips`), else a random window split, else none."""
    names = sorted({r.clip for r in runs})
    if val_clips is not None:
        val_names = [n for n in names if n in set(val_clips)]
        train_names = [n for n in names if n not in set(val_clips)]
    else:
        train_names, val_names = split_clips(names, val_fraction, seed)
    all_w = windows(runs)
    if val_names:
        w_train = [w for w in all_w if runs[w[0]].clip in train_names]
        w_val = [w for w in all_w if runs[w[0]].clip in val_names]
    elif val_fraction > 0 and len(all_w) >= 10:
        perm = rng.permutation(len(all_w))
        n_val = max(1, int(round(val_fraction * len(all_w))))
        w_val = [all_w[i] for i in sorted(perm[:n_val])]
        w_train = [all_w[i] for i in sorted(perm[n_val:])]
    else:
        w_train, w_val = all_w, []
    return train_names, val_names, w_train, w_val


def batch_loss(model: BehaviorModel, runs: list[Run], wins: list[tuple[int, int, int, int]],
               trunk: torch.Tensor | None, positions: int | None = None,
               rng: np.random.Generator | None = None,
               horizon_weights: torch.Tensor | None = None) -> tuple[torch.Tensor, int]:
    """Summed squared error and number of (step, k, coordinate) terms of a batch of windows.

    ``positions``: decode at most this many random loss steps per window (training only: the decoder's
    delta steps dominate the cost, and neighbouring steps carry nearly the same gradient).
    ``horizon_weights``: (delta,) weight of each horizon's squared error (None: all 1, the paper's MSE).
    """
    pred, tgt, msk, _, _ = _gather(model, runs, wins, trunk, positions, rng)
    sq = (pred - tgt) ** 2 * msk
    if horizon_weights is not None:
        sq = sq * horizon_weights[None, :, None]
    return sq.sum(), int(msk.sum().item() * 4)


def constant_velocity(anchor: torch.Tensor, previous: torch.Tensor, delta: int) -> torch.Tensor:
    r"""The constant-velocity reference: :math:`\hat X_{t+k} = X_t + k (X_t - X_{t-1})`, k = 1..delta, per
    coordinate ``[cx, cy, w, h]`` (a copy of X_t when the run starts at t), sizes kept >= 1/4 of X_t's
    (:func:`~xen_core.experts.behavior.model.constant_velocity_boxes`). (S, 4) x2 -> (S, delta, 4)."""
    return constant_velocity_boxes(anchor, previous, delta)


@torch.no_grad()
def horizon_errors(model: BehaviorModel, runs: list[Run], wins: list, trunk, batch: int = 64) -> dict[str, Any]:
    """Held-out prediction error of the model next to two references, overall and per horizon k.

    Returns:
        ``{"loss": model MSE, "cv": constant-velocity MSE, "copy": copy-the-last-box MSE,
        "per_horizon": {"model": [...], "cv": [...], "copy": [...]}}``: MSE of the normalised boxes over
        the existing future boxes (all loss steps of ``wins``, as the training loss), per k = 1..delta.
    """
    model.eval()
    d = model.config.delta
    sse = {name: torch.zeros(d, dtype=torch.float64) for name in ("model", "cv", "copy")}
    cnt = torch.zeros(d, dtype=torch.float64)
    for s in range(0, len(wins), batch):
        pred, tgt, msk, anchor, prev = _gather(model, runs, wins[s:s + batch], trunk)
        refs = {"model": pred, "cv": constant_velocity(anchor, prev, d), "copy": anchor[:, None].expand_as(tgt)}
        for name, p in refs.items():
            sse[name] += (((p - tgt) ** 2) * msk).sum(dim=(0, 2)).double()
        cnt += msk.sum(dim=(0, 2)).double() * 4
    mse = {name: float(v.sum() / max(1.0, float(cnt.sum()))) for name, v in sse.items()}
    per = {name: (v / cnt.clamp(min=1)).tolist() for name, v in sse.items()}
    return {"loss": mse["model"], "cv": mse["cv"], "copy": mse["copy"], "per_horizon": per}


@torch.no_grad()
def evaluate(model: BehaviorModel, runs: list[Run], wins: list, trunk, batch: int = 64) -> float:
    """Held-out MSE (the training loss) over all loss steps of ``wins``."""
    return horizon_errors(model, runs, wins, trunk, batch)["loss"]


def check_beats_constant_velocity(errors: Mapping[str, Any]) -> None:
    """XenError unless the model's held-out MSE is below constant velocity's (the trivial reference), overall
    and at every horizon k = 1..delta."""
    model, cv = errors["per_horizon"]["model"], errors["per_horizon"]["cv"]
    worse = [k + 1 for k, (m, c) in enumerate(zip(model, cv)) if not m < c]
    if not errors["loss"] < errors["cv"] or worse:
        raise XenError(f"the behavior model does not beat constant-velocity extrapolation on the validation "
                       f"windows (MSE {errors['loss']:.3g} vs {errors['cv']:.3g}; worse at horizon(s) "
                       f"{','.join(map(str, worse)) or '-'}): train longer or check the data")


def cv_horizon_weights(runs: list[Run], wins: list, delta: int, batch: int = 256) -> torch.Tensor:
    """(delta,) weights 1 / MSE_k of constant velocity on ``wins``, scaled to mean 1: every horizon counts
    alike in the loss, relative to how hard it is (the raw MSE is dominated by the far horizons)."""
    sse = torch.zeros(delta, dtype=torch.float64)
    cnt = torch.zeros(delta, dtype=torch.float64)
    for s in range(0, len(wins), batch):
        for n, a, stop, first in wins[s:s + batch]:
            b = torch.from_numpy(runs[n].boxes)
            L = len(b)
            for t in range(max(first, 1), min(stop, L - 1)):
                kmax = min(delta, L - 1 - t)
                cv = constant_velocity(b[t:t + 1], b[t - 1:t], delta)[0, :kmax]
                sse[:kmax] += ((cv - b[t + 1:t + 1 + kmax]) ** 2).sum(-1).double()
                cnt[:kmax] += 4
    mse = sse / cnt.clamp(min=1)
    w = torch.where(mse > 0, 1.0 / mse.clamp(min=1e-30), torch.zeros_like(mse))
    return (w / w[w > 0].mean()).float() if (w > 0).any() else torch.ones(delta)


def train_behavior(
    clips: Mapping[str, TrackClip],
    config: BehaviorConfig | None = None,
    options: TrainOptions | None = None,
    *,
    frames: Mapping[str, FrameSource] | None = None,
    backbone: torch.nn.Module | None = None,
    positions: int | None = POSITIONS,
    check: bool = True,
    val_clips: Sequence[str] | None = None,
    calibration_clips: Mapping[str, TrackClip] | None = None,
    horizon_weighting: bool = False,
    **train_options: Any,
) -> tuple[Checkpoint, dict]:
    """Train the behavior model, calibrate its scores on the training clips, return the checkpoint.

    Args:
        clips: Normal-traffic clips.
        config: Model config; ``config.inputs`` picks the modalities.
        options: :class:`~xen_core.train_options.TrainOptions` (defaults:
            :data:`~xen_core.train_options.BEHAVIOR_DEFAULTS`, 5 epochs, Table 8's batch size and learning rate;
            ``model_rate_hz`` None: ``config.model_rate_hz``); ``train_options``: the same fields as keywords,
            which win.
        frames: ``{clip: FrameSource}`` for flow / image.
        backbone: Frozen MobileNetV2 trunk (loaded from the local weights file when needed).
        positions: Loss steps decoded per training window (None: all); validation uses all.
        check: Raise :class:`XenError` when the kept model does not beat constant-velocity extrapolation
            on the validation windows, overall and at every horizon (off only for smoke runs of a few steps).
        val_clips: Names of the clips to validate on (instead of a seeded ``val_fraction`` split).
        calibration_clips: Normal box-only clips to calibrate on (default: ``clips``), e.g. tracker boxes
            when the model trains on ground truth but runs on a tracker's boxes.
        horizon_weighting: Weight each horizon's squared error by 1 / (constant velocity's MSE there) on the
            training windows (a deviation from the paper's plain MSE: without it the far horizons dominate
            and the near ones end up worse than constant velocity).

    Returns:
        ``(checkpoint, history)``; ``history["epochs"]`` holds, per epoch, the validation MSE next to
        constant velocity and copy-the-last-box, overall and per horizon.
    """
    config = config or BehaviorConfig()
    o = TrainOptions.resolve(options, train_options, BEHAVIOR_DEFAULTS)
    if o.model_rate_hz is not None:
        config.model_rate_hz = float(o.model_rate_hz)
    o.model_rate_hz = config.model_rate_hz
    torch.manual_seed(o.seed)
    rng = np.random.default_rng(o.seed)
    if "image" in config.inputs and backbone is None:
        from xen_core.experts.behavior.backbone import load_backbone

        backbone = load_backbone()
    runs, trunk = prepare_runs(clips, config, o.model_rate_hz, o.fps, frames, backbone, o.progress)
    if not runs:
        raise XenError("no track of the training clips is seen on two consecutive model-rate frames")
    train_names, val_names, w_train, w_val = split_windows(runs, o.val_fraction, o.seed, rng, val_clips)
    weights = cv_horizon_weights(runs, w_train, config.delta) if horizon_weighting else None
    w_check = w_val or w_train  # without a validation split the check uses the training windows
    model = BehaviorModel(config)
    train_loss: list[float] = []

    def batches(_epoch: int):
        return shuffled_batches(w_train, o.batch_size, rng)

    def loss_fn(wins) -> torch.Tensor:
        sq, n = batch_loss(model, runs, wins, trunk, positions, rng, weights)
        loss = sq / max(1, n)  # MSE
        train_loss.append(float(loss.detach()))
        return loss

    def validate() -> dict[str, Any]:
        return horizon_errors(model, runs, w_check, trunk)

    def on_epoch(epoch: int, rec: dict[str, Any]) -> None:
        if o.progress:
            tqdm.write(f"epoch {epoch + 1}: validation MSE {rec['loss']:.3g} | constant velocity {rec['cv']:.3g} "
                       f"| copy last box {rec['copy']:.3g}")

    res = fit(model, loss_fn, batches, validate, epochs=o.epochs, lr=o.lr,
              steps_per_epoch=math.ceil(len(w_train) / o.batch_size), max_steps=o.max_steps,
              desc="train behavior", progress=o.progress, on_epoch=on_epoch)
    best = res.history[res.best_epoch]
    if check:
        check_beats_constant_velocity(best)
    hist: dict = {"train_loss": train_loss, "val_loss": [r["loss"] for r in res.history], "epochs": res.history,
                  "train_clips": train_names, "val_clips": val_names, "n_train": len(w_train), "n_val": len(w_val),
                  "best_val_loss": res.best_val, "best": best, "steps": res.steps, "train_seconds": res.seconds}

    # Calibrate on the model's own raw scores on its training clips, streamed exactly as online.
    scorer = BehaviorScorer(model, backbone=backbone)
    if calibration_clips is not None:
        modes = score_modes(scorer, calibration_clips, o.model_rate_hz, None, None, o.progress)
    else:
        modes = score_modes(scorer, clips, o.model_rate_hz, o.fps,
                            dict(frames or {}) if len(config.inputs) > 1 else None, o.progress)
    other = "unscaled" if config.score == "scaled" else "scaled"
    spec = get("behavior")
    cal, cal_other = (calibrate_clips(modes[m], support=DEFAULT_SUPPORT, model_rate_hz=o.model_rate_hz,
                                      columns=["beh"], lowpass=spec.lowpass, novelty=spec.novelty)
                      for m in (config.score, other))
    m = {"validation_loss": res.best_val, "validation_loss_kind": "MSE of normalised boxes over the delta horizon",
         "validation_constant_velocity": best["cv"], "validation_copy_last_box": best["copy"],
         "validation_per_horizon": best["per_horizon"], "beats_constant_velocity": best["loss"] < best["cv"],
         "validation_split": "clips" if val_names else ("windows" if w_val else "none (training windows)"),
         "train_clips": train_names, "val_clips": val_names, "n_train_windows": len(w_train),
         "n_val_windows": len(w_val), "epochs": len(res.history), "best_epoch": res.best_epoch + 1,
         "val_loss_per_epoch": hist["val_loss"], "steps": res.steps, "seed": o.seed, "batch_size": o.batch_size,
         "lr": o.lr,
         "optimizer": "Adam (no weight decay)", "model_rate_hz": o.model_rate_hz, "inputs": list(config.inputs),
         "window": WINDOW, "burn_in": BURN_IN, "positions_per_window": positions,
         "horizon_weights": None if weights is None else weights.tolist(),
         f"calibration_{other}": cal_other.to_dict(), "bad_boxes_in_calibration": scorer.bad_boxes,
         **(o.meta or {})}
    ck = Checkpoint("behavior", config.to_dict(), model.state_dict(), cal, m)
    return ck, hist


def score_modes(scorer: BehaviorScorer, clips: Mapping[str, TrackClip], model_rate_hz: float, fps: float | None,
                frames: Mapping[str, FrameSource] | None = None, progress: bool = False) -> dict[str, dict]:
    """Stream clips through the scorer (``update(frame)``, images from ``frames`` when the model needs them) and
    keep both score modes: ``{"scaled": {clip: ClipScores}, "unscaled": ...}``."""
    from xen_core.scores.io import ClipScores

    out: dict[str, dict] = {"scaled": {}, "unscaled": {}}
    for name, clip in tqdm(clips.items(), desc="score beh", unit="clip", disable=not progress):
        scorer.reset()
        numbers, vals = [], {"scaled": [], "unscaled": []}
        for fr in with_images(clip.frames(fps or clip.fps, model_rate_hz), (frames or {}).get(name)):
            s = scorer.update(fr)["beh"]
            numbers.append(fr.index)
            for mode in vals:
                vals[mode].append(np.nan if s is None else scorer.last_scores[mode])
        for mode in vals:
            out[mode][name] = ClipScores(np.array(numbers, np.int64), {"beh": np.array(vals[mode], float)})
    return out
