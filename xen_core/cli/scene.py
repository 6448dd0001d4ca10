"""``xen train scene`` and ``xen score scene``: the scene expert (FFP + STR) on frame folders or videos."""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from xen_core import MODEL_RATE_HZ
from xen_core.cli import HelpFormatter, set_threads
from xen_core.errors import XenError

SOURCE_HELP = ("frame folders or videos; PATH[@FPS][:FIRST-LAST] gives a folder's frame rate and keeps input "
               "frames FIRST..LAST (e.g. dad/000478@20:1-60)")


def _sources(specs: list[str], fps: float | None):
    from xen_core.inputs.video import parse_source

    if fps is not None and not fps > 0:
        raise XenError(f"--fps must be > 0, got {fps}")
    return [parse_source(s, fps) for s in specs]


def add_train(sub: argparse._SubParsersAction) -> None:
    """Register ``xen train scene``."""
    p = sub.add_parser(
        "scene", help="train the scene expert (OFP+FFP, then STR) on normal driving",
        formatter_class=HelpFormatter,
        description="Train the scene expert of Sec. 4.1 on normal driving: OFP and FFP jointly "
                    "(L2 + gradient + smooth-L1 flow loss), then STR with OFP frozen (eq. str-objective, "
                    "lambda_d=100, lambda_tv=0.1); Adam, batch 4, lr 2e-4. Frames are resampled to the model "
                    "rate; flows are computed once per clip. One clip is kept out for validation (default: the "
                    "last one given). The checkpoint carries weights, config and the calibration of ffp and str "
                    "on the training clips.\n\n"
                    "example:\n  xen train scene --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    "../shared/data/normal_driving/kitti_raw_2011_09_26_10fps@10 -o scene.pt")
    p.add_argument("--frames", nargs="+", required=True, metavar="SRC", help=SOURCE_HELP)
    p.add_argument("--fps", type=float, default=None,
                   help="frame rate of frame folders without @FPS (a video's own rate wins)")
    p.add_argument("--profile", choices=["edge", "mid", "paper"], default="edge",
                   help="channel widths (xen_core/experts/scene/model.py PROFILES)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    p.add_argument("--val", nargs="*", default=None, metavar="CLIP",
                   help="clip names (folder name / video stem) held out for validation; default: the last "
                        "source, or the last 15%% of the only clip")
    p.add_argument("--epochs-ffp", type=int, default=6, help="epochs of the OFP+FFP stage")
    p.add_argument("--epochs-str", type=int, default=10, help="epochs of the STR stage")
    p.add_argument("--batch", type=int, default=4, help="batch size (Table 8)")
    p.add_argument("--lr", type=float, default=2e-4, help="Adam learning rate (Table 8)")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.add_argument("--rate", type=float, default=MODEL_RATE_HZ, help="model rate in Hz")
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
    p.add_argument("--max-steps", type=int, default=None, help="cap optimiser steps per stage (smoke runs)")
    p.add_argument("--crop", type=int, default=None, metavar="PX",
                   help="train on random PXxPX windows (a multiple of 8; cheaper steps on a CPU); validation, "
                        "calibration and scoring use whole frames")
    p.add_argument("--no-residual", action="store_true",
                   help="the paper's network outputs instead of D-residual (OFP: f_{t-1} + correction, FFP: I_t "
                        "warped by f^_t + correction; docs/scene.md)")
    p.add_argument("--cache", type=Path, default=None, metavar="DIR",
                   help="cache each clip's flow/disparity here (keyed by source, providers, size, rate) and "
                        "reuse it in later runs")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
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
    sources = _sources(args.frames, args.fps)
    command = "xen " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    ckpt = train_scene(sources, profile, val=args.val, epochs_ffp=args.epochs_ffp, epochs_str=args.epochs_str,
                       batch=args.batch, lr=args.lr, seed=args.seed, flow=flow, depth=depth,
                       size=tuple(args.size), rate=args.rate, hflip=not args.no_hflip, max_steps=args.max_steps,
                       progress=not args.quiet, log=lambda s: print(s, flush=True), meta={"command": command},
                       cache_dir=args.cache, crop=args.crop, residual=not args.no_residual)
    ckpt.save(args.output)
    m = ckpt.meta
    print(f"wrote {args.output}: profile {args.profile}, {m['frames_train']} train / {m['frames_val']} val frames, "
          f"val L_ffp {min(m['ffp']['val_loss']):.4f}, val L_str {min(m['str']['val_loss']):.4f}, "
          f"{m['train_seconds']:.0f} s")
    return 0


def add_score(sub: argparse._SubParsersAction) -> None:
    """Register ``xen score scene``."""
    p = sub.add_parser(
        "scene", help="score clips with the scene expert (ffp, str)", formatter_class=HelpFormatter,
        description="Score frame folders or videos with the scene expert, frame by frame with the same "
                    "streaming scorer as the ROS node, and write the scores CSV (clip,frame,ffp,str). Frames "
                    "are resampled to the model rate; 'frame' keeps the input's frame numbers (file numbers "
                    "for folders, 1-based positions for videos); 'clip' is the folder name or video stem. "
                    "str starts at the 4th frame at the model rate (T_ffp), ffp at the 5th.\n\n"
                    "example:\n  xen score scene --frames ../shared/data/dad/000478 --fps 20 -o scores.csv")
    p.add_argument("--frames", nargs="+", required=True, metavar="SRC", help=SOURCE_HELP)
    p.add_argument("--fps", type=float, default=None,
                   help="the input's frame rate (a video's own rate is used when it has one)")
    p.add_argument("--checkpoint", type=Path, default=None,
                   help="scene checkpoint (default: the shipped xen_core/weights/scene.pt)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CSV", help="scores CSV to write")
    p.add_argument("--raft-weights", type=Path, default=None, help="local RAFT weights (RAFT-trained checkpoints)")
    p.add_argument("--midas-weights", type=Path, default=None, help="local MiDaS file (MiDaS-trained checkpoints)")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run_score)


def score_clips(scorer, sources, progress: bool = True) -> dict:
    """``{clip: ClipScores}`` of ``sources``, streamed frame by frame through ``scorer``."""
    from xen_core.experts.offline import score_frames
    from xen_core.inputs.video import iter_frames

    out = {}
    for src in sources:
        if src.clip in out:
            raise XenError(f"two sources have the clip name {src.clip!r}")
        out[src.clip] = score_frames({"scene": scorer}, iter_frames(src, rate=scorer.rate), progress=progress,
                                     desc=f"score {src.clip}")
    return out


def run_score(args: argparse.Namespace) -> int:
    from xen_core.experts.scene import SceneScorer
    from xen_core.scores.io import write_scores_csv

    set_threads(args.threads)
    sources = _sources(args.frames, args.fps)
    scorer = SceneScorer.from_checkpoint(args.checkpoint, args.raft_weights, args.midas_weights)
    clips = score_clips(scorer, sources, progress=not args.quiet)
    write_scores_csv(args.output, clips, ["ffp", "str"])
    n = sum(len(c) for c in clips.values())
    print(f"wrote {args.output}: {len(clips)} clip(s), {n} frames at {scorer.rate:g} Hz")
    return 0
