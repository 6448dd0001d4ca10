"""``xen train scene`` and the flags of ``xen score scene`` (:mod:`xen_core.cli.score`): the scene expert
(FFP + STR) on frame folders or videos."""
from __future__ import annotations

import argparse
from pathlib import Path

from xen_core.cli import add_command, save_trained, set_threads
from xen_core.cli.options import add_frames, add_progress, add_threads, command_line, parse_sources
from xen_core.errors import XenError
from xen_core.train_options import SCENE_DEFAULTS, SCENE_EPOCHS_STR, TrainOptions


def add_train(sub: argparse._SubParsersAction) -> None:
    """Register ``xen train scene``."""
    p = add_command(
        sub, "scene", help="train the scene expert (OFP+FFP, then STR) on normal driving",
        description="Train the scene expert of Sec. 4.1 on normal driving: OFP and FFP jointly "
                    "(L2 + gradient + smooth-L1 flow loss), then STR with OFP frozen (eq. str-objective, "
                    "lambda_d=100, lambda_tv=0.1); Adam, batch 4, lr 2e-4. Frames are resampled to the model "
                    "rate; flows are computed once per clip. One clip is kept out for validation (default: the "
                    "last one given). The checkpoint carries weights, config and the calibration of ffp and str "
                    "on the training clips.\n\n"
                    "example:\n  xen train scene --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    "../shared/data/normal_driving/kitti_raw_2011_09_26_10fps@10 -o scene.pt")
    add_frames(p, fps_help="frame rate of frame folders without @FPS (a video's own rate wins)")
    p.add_argument("--profile", choices=["edge", "mid", "paper"], default="edge",
                   help="channel widths (xen_core/experts/scene/model.py PROFILES)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    p.add_argument("--val", nargs="*", default=None, metavar="CLIP",
                   help="clip names (folder name / video stem) held out for validation; default: the last "
                        "source, or the last 15%% of the only clip")
    p.add_argument("--epochs-ffp", type=int, default=SCENE_DEFAULTS.epochs, help="epochs of the OFP+FFP stage")
    p.add_argument("--epochs-str", type=int, default=SCENE_EPOCHS_STR, help="epochs of the STR stage")
    p.add_argument("--batch", type=int, default=SCENE_DEFAULTS.batch_size, help="batch size (Table 8)")
    p.add_argument("--lr", type=float, default=SCENE_DEFAULTS.lr, help="Adam learning rate (Table 8)")
    p.add_argument("--seed", type=int, default=SCENE_DEFAULTS.seed, help="random seed")
    p.add_argument("--model-rate-hz", type=float, default=SCENE_DEFAULTS.model_rate_hz, help="model rate in Hz")
    p.add_argument("--size", type=int, nargs=2, default=[256, 256], metavar=("H", "W"),
                   help="scene resolution (the paper: 256 256)")
    p.add_argument("--flow", choices=["dis", "raft"], default="dis", help="flow provider")
    p.add_argument("--dis-preset", choices=["ultrafast", "fast", "medium"], default=None,
                   help="DIS preset (default: the profile's: edge fast, paper medium)")
    p.add_argument("--raft-weights", type=Path, default=None, help="local torchvision RAFT state dict")
    p.add_argument("--raft-small", action="store_true", help="the weights are raft_small")
    p.add_argument("--depth", choices=["expansion", "midas"], default="expansion",
                   help="disparity provider: the weight-free flow-expansion substitute, or MiDaS")
    p.add_argument("--midas-weights", type=Path, default=None, help="local TorchScript MiDaS file")
    p.add_argument("--no-hflip", action="store_true", help="no horizontal-flip augmentation")
    p.add_argument("--max-steps", type=int, default=SCENE_DEFAULTS.max_steps,
                   help="cap optimiser steps per stage (smoke runs)")
    p.add_argument("--crop", type=int, default=None, metavar="PX",
                   help="train on random PXxPX windows (a multiple of 8; cheaper steps on a CPU); validation, "
                        "calibration and scoring use whole frames")
    p.add_argument("--no-residual", action="store_true",
                   help="the paper's network outputs instead of D-residual (OFP: f_{t-1} + correction, FFP: I_t "
                        "warped by f^_t + correction; docs/scene.md)")
    p.add_argument("--cache", type=Path, default=None, metavar="DIR",
                   help="cache each clip's flow/disparity here (keyed by source, providers, size, model rate) and "
                        "reuse it in later runs")
    add_threads(p)
    add_progress(p)
    p.set_defaults(func=run_train)


def run_train(args: argparse.Namespace) -> int:
    from xen_core.inputs.depth import make_depth_provider
    from xen_core.inputs.flow import make_flow_provider
    from xen_core.experts.scene.model import get_profile
    from xen_core.experts.scene.train import train_scene

    set_threads(args.threads)
    for name in ("epochs_ffp", "epochs_str", "batch"):
        if getattr(args, name) < 1:
            raise XenError(f"--{name.replace('_', '-')} must be >= 1")
    profile = get_profile(args.profile)
    if args.flow == "dis":
        flow = make_flow_provider({"name": "dis", "preset": args.dis_preset or profile.flow_preset})
    else:
        flow = make_flow_provider({"name": "raft", "small": args.raft_small}, args.raft_weights)
    depth = make_depth_provider({"name": args.depth}, args.midas_weights)
    sources = parse_sources(args.frames, args.fps, check=False)
    command = command_line()
    options = TrainOptions(epochs=args.epochs_ffp, max_steps=args.max_steps, batch_size=args.batch, lr=args.lr,
                           seed=args.seed, model_rate_hz=args.model_rate_hz, progress=not args.no_progress,
                           meta={"command": command})
    ckpt, _ = train_scene(sources, profile, options, val_clips=args.val, epochs_str=args.epochs_str, flow=flow,
                          depth=depth, size=tuple(args.size), hflip=not args.no_hflip,
                          log=lambda s: print(s, flush=True), cache_dir=args.cache, crop=args.crop,
                          residual=not args.no_residual)
    m = ckpt.meta
    save_trained(ckpt, args.output, f"profile {args.profile}, {m['frames_train']} train / {m['frames_val']} val "
                 f"frames, val L_ffp {min(m['ffp']['val_loss']):.4f}, val L_str {min(m['str']['val_loss']):.4f}, "
                 f"{m['train_seconds']:.0f} s")
    return 0


def score_options(p: argparse.ArgumentParser, spec) -> None:
    """``xen score scene``'s own flags: the local weights of a RAFT- or MiDaS-trained checkpoint."""
    p.add_argument("--raft-weights", type=Path, default=None, help="local RAFT weights (RAFT-trained checkpoints)")
    p.add_argument("--midas-weights", type=Path, default=None, help="local MiDaS file (MiDaS-trained checkpoints)")


def score_kwargs(args: argparse.Namespace) -> dict:
    """``SceneScorer.from_checkpoint`` keywords of :func:`score_options`."""
    return {"raft_weights": args.raft_weights, "midas_weights": args.midas_weights}
