r"""FOL baseline (Yao et al. 2019, "Unsupervised traffic accident detection in first-person videos").

FOL is a recurrent encoder-decoder over an object's past boxes and RoIAlign flow features that
predicts its next :math:`\delta = 10` boxes; the anomaly score is the prediction-consistency STD
eq. (fol-anomaly-score), *unscaled* (no division by the box height, unlike Xen's behavior expert).

We do not re-implement it: the behavior expert (:mod:`xen_core.experts.behavior`) is FOL-style by design
(Sec. 4.3: box and flow GRU encoders, AvgPool fusion, autoregressive decoder from the anchor box).
FOL here is a :class:`~xen_core.experts.behavior.model.BehaviorModel` with ``inputs = ("box", "flow")`` (no
image pipeline) and ``score = "unscaled"``, trained with the behavior expert's trainer
(:func:`xen_core.experts.behavior.train.train_behavior`: MSE on future boxes, Adam, batch 16, lr 5e-4), in a
checkpoint of its own (``expert = "fol"``) calibrated on its own raw (not low-passed) unscaled scores.

Deviations from the original FOL, named in ``docs/baselines.md``:

* no ego-motion encoder / predictor (odometry is not in the data; the brief and the behavior expert
  drop it too): 3.21M parameters and 10.5M MACs per object-step at the paper sizes vs Table 7's
  5.2M / 32.8M, which include the ego-motion branch;
* the flow is OpenCV DIS (the toolkit's flow provider), not FlowNet2/RAFT;
* the shipped ``edge`` profile halves the GRU / FC widths (512 -> 256) so the checkpoint is < 10 MB.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Mapping, Sequence

from xen_core import MODEL_RATE_HZ
from xen_core.experts.behavior.model import BehaviorConfig, BehaviorModel, count_macs, parse_inputs
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError

#: Table 7.
PAPER_PARAMS = 5.2e6
PAPER_FLOPS = 32.8e6

PROFILES = {
    "paper": dict(hidden=512, box_fc=(512, 64), flow_fc=(512, 64), fusion_fc=(512, 512)),
    "edge": dict(hidden=256, box_fc=(256, 64), flow_fc=(256, 64), fusion_fc=(256, 256)),
}


def fol_config(profile: str = "edge", inputs: str | Sequence[str] = ("box", "flow")) -> BehaviorConfig:
    """The behavior-model config of FOL: ``delta = 10``, unscaled score, no image pipeline."""
    if profile not in PROFILES:
        raise XenError(f"unknown fol profile {profile!r}; expected one of {','.join(PROFILES)}")
    inp = parse_inputs(inputs)
    if "image" in inp:
        raise XenError("FOL has no image input (its inputs are box or box,flow)")
    return BehaviorConfig(inputs=inp, score="unscaled", **PROFILES[profile])


def model_from_config(config: Mapping, state_dict: Mapping | None = None, where: str = "checkpoint") -> BehaviorModel:
    """Rebuild the FOL network (a behavior model) from its config and, when given, its weights."""
    try:
        model = BehaviorModel(BehaviorConfig.from_dict(dict(config)))
        if state_dict is not None:
            model.load_state_dict(dict(state_dict))
    except (TypeError, RuntimeError, KeyError) as e:
        raise XenError(f"{where}: weights do not fit the FOL model ({str(e).splitlines()[0][:200]})") from None
    if model.config.score != "unscaled":
        raise XenError(f"{where}: a FOL config must have score 'unscaled', got {model.config.score!r}")
    return model.eval()


def restrict_tracks(clip, first: int | None, last: int | None, name: str):
    """A copy of a :class:`~xen_core.inputs.tracks.TrackClip` kept to frames ``first..last``, renamed.

    Frames ``first`` and ``last`` are made present (possibly empty) so that the clip's frame range,
    and so the model-rate grid of :meth:`TrackClip.iter_frames`, matches the frames of the source.
    """
    from xen_core.inputs.tracks import TrackClip

    lo = clip.first_frame if first is None else first
    hi = clip.last_frame if last is None else last
    boxes = {f: b for f, b in clip.boxes.items() if lo <= f <= hi}
    if not any(boxes.values()):
        raise XenError(f"{clip.source}: no box in frames {lo}-{hi}")
    boxes.setdefault(lo, {})
    boxes.setdefault(hi, {})
    return TrackClip(name, dict(sorted(boxes.items())), clip.image_size, clip.fps, clip.labels, clip.source,
                     first_image=lo)


def train_fol(
    tracks: Mapping[str, "object"],
    frames: Mapping[str, Path] | None = None,
    profile: str = "edge",
    inputs: str | Sequence[str] = ("box", "flow"),
    epochs: int = 5,
    max_steps: int | None = None,
    batch_size: int = 16,
    lr: float = 5e-4,
    val_fraction: float = 0.15,
    seed: int = 0,
    rate_hz: float = MODEL_RATE_HZ,
    sources: Mapping[str, "object"] | None = None,
    progress: bool = True,
    meta: dict | None = None,
) -> tuple[Checkpoint, dict]:
    """Train FOL on normal tracks with the behavior expert's trainer and calibrate its ``fol`` score.

    Args:
        tracks: ``{clip: TrackClip}`` of normal traffic (fps set).
        frames: ``{clip: frames folder or video}`` (frame numbers as in the tracks; needed for flow).
        profile: ``edge`` or ``paper`` widths.
        inputs: ``box,flow`` (FOL) or ``box`` (when no frames exist, e.g. KITTI labels).
        epochs, max_steps, batch_size, lr, val_fraction, seed, rate_hz: as for ``train_behavior``.
        sources: ``{clip: video.Source}``; when given, the calibration streams the frames with
            :func:`xen_core.baselines.scorers.score_source` (frame-driven, as ``xen score fol`` and
            ``xen evaluate`` do); otherwise it is track-driven.
        progress: tqdm bars.
        meta: Extra checkpoint meta (command, data, licence).
    """
    from xen_core.baselines.scorers import FOLScorer, score_source
    from xen_core.inputs.frames import FrameSource
    from xen_core.experts.behavior.train import train_behavior
    from xen_core.scores.calibration import calibrate_clips
    from xen_core.scores.io import ClipScores
    from xen_core.inputs.tracks import score_clips

    config = fol_config(profile, inputs)
    frame_sources = None
    if "flow" in config.inputs:
        if not frames:
            raise XenError("FOL with flow needs the frames of every tracks clip (--frames); use --inputs box "
                           "for tracks without frames (e.g. KITTI labels)")
        missing = [c for c in tracks if c not in frames]
        if missing:
            raise XenError(f"no frames for tracks clip(s) {','.join(missing[:3])}")
        frame_sources = {c: FrameSource(frames[c], frame_base=1) for c in tracks}
    t0 = time.time()
    ck_beh, hist = train_behavior(dict(tracks), config, frame_sources, epochs=epochs, max_steps=max_steps,
                                  batch_size=batch_size, lr=lr, val_fraction=val_fraction, seed=seed,
                                  model_rate_hz=rate_hz, progress=progress, check=False)
    model = model_from_config(ck_beh.config, ck_beh.state_dict)
    scorer = FOLScorer(model)
    if sources is not None and "flow" in config.inputs:
        clips = {c: score_source(scorer, sources[c], tracks[c].boxes, rate_hz, progress=progress) for c in tracks}
    else:
        raw = score_clips(_BoxOnly(scorer), dict(tracks), "fol", rate_hz, progress=progress)
        clips = {c: ClipScores(s.frames, s.columns) for c, s in raw.items()}
    cal = calibrate_clips(clips, fs=rate_hz, experts=["fol"])
    m = {"validation_loss": hist["best_val_loss"],
         "validation_loss_kind": "MSE of normalised boxes over the delta=10 horizon",
         "train_clips": hist["train_clips"], "val_clips": hist["val_clips"], "steps": hist["steps"],
         "epochs": len(hist["val_loss"]), "batch_size": batch_size, "lr": lr, "optimizer": "Adam (no weight decay)",
         "seed": seed, "rate_hz": rate_hz, "inputs": list(config.inputs), "profile": profile,
         "trainer": "xen_core.experts.behavior.train.train_behavior", "calibration_clips": sorted(clips),
         "train_loss_first10": float(sum(hist["train_loss"][:10]) / max(1, len(hist["train_loss"][:10]))),
         "train_loss_last10": float(sum(hist["train_loss"][-10:]) / max(1, len(hist["train_loss"][-10:]))),
         "val_loss_per_epoch": list(hist["val_loss"]), "train_seconds": time.time() - t0, **(meta or {})}
    cfg = {**config.to_dict(), "profile": profile}
    return Checkpoint("fol", cfg, model.state_dict(), cal, m), hist


class _BoxOnly:
    """Adapter: ``update(boxes)`` -> ``FOLScorer.update(None, boxes)`` for track-driven scoring."""

    def __init__(self, scorer) -> None:
        self.scorer = scorer

    def reset(self) -> None:
        self.scorer.reset()

    def update(self, boxes, **kw):
        return self.scorer.update(None, boxes, **kw)


def describe_profile(profile: str, inputs: Sequence[str] = ("box", "flow")) -> dict:
    """Params and MACs per object-step (behavior expert's convention, which reproduces Table 7)."""
    cfg = fol_config(profile, inputs)
    params = sum(p.numel() for p in BehaviorModel(cfg).parameters())
    macs = sum(count_macs(cfg).values())
    return {"model": "fol", "profile": profile, "params": int(params), "flops": float(macs),
            "paper_params": PAPER_PARAMS, "paper_flops": PAPER_FLOPS,
            "note": (f"behavior model, inputs {'+'.join(cfg.inputs)}, hidden {cfg.hidden}, unscaled STD score; "
                     f"flops = MACs per tracked object and step. No ego-motion branch (Table 7's FOL has one).")}
