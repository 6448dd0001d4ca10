#!/usr/bin/env python3
"""Held-out comparison of the image predictors with copying the last frame (evaluation only).

For each held-out normal clip (never trained, validated or calibrated on) at 10 Hz:

* ``anopred``: the streamed AnoPred score (-PSNR of the predicted frame, dB) against the -PSNR of copying
  the last frame at the model's size, on the same frames;
* ``scene``: the streamed ``ffp`` score against copying the last frame at 256x256, and the streamed ``str``
  score against reconstructing ``[f^_t, d_t]`` by its per-channel mean;
* ``conv_ae``: the streamed score (MSE of the reconstruction of the newest frame) against the MSE of the mean
  training frame (recomputed from the checkpoint's training clips) taken as the reconstruction.

Lower is better for every number. Prints one JSON line per (model, clip) and a summary.

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/heldout_image_refs.py --models anopred scene
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch

REPO = Path(__file__).resolve().parents[1]
DATA = REPO.parent / "shared" / "data"
HELDOUT = ("udacity/solidWhiteRight.mp4", "normal_driving/driving_highway_640x360_24fps.mp4",
           "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4")


def neg_psnr(a: np.ndarray, b: np.ndarray) -> float:
    return float(10 * np.log10(max(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2), 1e-10)))


def eval_anopred(path, clip) -> dict:
    from xen_core.baselines.anopred import AnoPredScorer
    from xen_core.baselines.frames import resize_rgb
    from xen_core.inputs.video import iter_frames

    sc = AnoPredScorer.from_checkpoint(path)
    model, copy, prev = [], [], None
    for fr in iter_frames(DATA / clip, model_rate_hz=10.0):
        s = sc.score(fr.image)
        small = resize_rgb(fr.image, sc.config.size).astype(np.float64) / 255
        if s is not None:
            model.append(s)
            copy.append(neg_psnr(prev, small))
        prev = small
    return {"model": "anopred", "clip": clip, "n": len(model), "score": float(np.mean(model)),
            "copy_last_frame": float(np.mean(copy))}


def eval_conv_ae(path, clip) -> dict:
    from xen_core.baselines.image_training import load_sources, mean_frame
    from xen_core.baselines.conv_ae import ConvAEScorer
    from xen_core.baselines.frames import resize_rgb
    from xen_core.checkpoint import resolve_checkpoint
    from xen_core.inputs.video import iter_frames, parse_source

    ck = resolve_checkpoint(path, "conv_ae")
    sc = ConvAEScorer.from_checkpoint_obj(ck)
    train = [parse_source(d) for d in ck.meta["data"] if parse_source(d).clip in ck.meta["train_clips"]]
    mean = mean_frame(load_sources(train, tuple(sc.config.size))).permute(1, 2, 0).numpy().astype(np.float64)
    model, ref = [], []
    for fr in iter_frames(DATA / clip, model_rate_hz=10.0):
        s = sc.score(fr.image)
        if s is not None:
            model.append(s)
            ref.append(float(np.mean((resize_rgb(fr.image, sc.config.size).astype(np.float64) / 255 - mean) ** 2)))
    return {"model": "conv_ae", "clip": clip, "n": len(model), "score": float(np.mean(model)),
            "mean_training_frame": float(np.mean(ref))}


def eval_scene(path, clip, runtime: str = "torch") -> dict:
    from xen_core.experts.scene.losses import neg_psnr as t_neg_psnr, str_loss
    from xen_core.experts.scene.scorer import SceneScorer, flow_tensor, image_tensor
    from xen_core.experts.scene.clips import extract_clip
    from xen_core.experts.scene.train import calibration_scores
    from xen_core.inputs.video import iter_frames

    sc = SceneScorer.from_checkpoint(path, runtime=runtime, threads=1)
    c = extract_clip(Path(clip).stem, iter_frames(DATA / clip, model_rate_hz=10.0), sc.features)
    s = calibration_scores(sc, c)
    ffp, strs = s.columns["ffp"], s.columns["str"]
    imgs = (image_tensor(c.images) + 1) / 2
    copy = t_neg_psnr(imgs[:-1], imgs[1:]).numpy()
    k = np.where(~np.isnan(ffp))[0]
    triv = []
    with torch.inference_mode():
        for t in np.where(~np.isnan(strs))[0]:
            x = torch.cat([sc.nets.ofp(flow_tensor(c.flows[t - 3:t])),
                           torch.from_numpy(np.ascontiguousarray(c.disps[t]))[None, None]], 1)
            triv.append(float(str_loss(x.mean((2, 3), keepdim=True).expand_as(x), x, reduction="none")[0]))
    return {"model": "scene", "runtime": sc.runtime.name, "clip": clip, "n": int(len(k)), "ffp": float(np.mean(ffp[k])),
            "copy_last_frame": float(np.mean(copy[k - 1])), "str": float(np.nanmean(strs)),
            "str_channel_mean": float(np.mean(triv))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", default=["anopred", "scene"], choices=["anopred", "scene", "conv_ae"])
    ap.add_argument("--anopred", default=None, help="checkpoint (default: shipped)")
    ap.add_argument("--scene", default=None, help="checkpoint (default: shipped)")
    ap.add_argument("--conv-ae", default=None, help="checkpoint (default: shipped)")
    ap.add_argument("--scene-runtime", default="torch", help="runtime of the scene scorer (auto: INT8 where shipped)")
    ap.add_argument("--clips", nargs="+", default=list(HELDOUT))
    args = ap.parse_args()
    torch.set_num_threads(1)
    out = []
    for m in args.models:
        for clip in args.clips:
            r = {"anopred": lambda: eval_anopred(args.anopred, clip), "scene": lambda: eval_scene(args.scene, clip, args.scene_runtime),
                 "conv_ae": lambda: eval_conv_ae(args.conv_ae, clip)}[m]()
            print(json.dumps(r), flush=True)
            out.append(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
