"""``xen train behavior`` (Sec. 4.3) and the flags of ``xen score behavior`` (:mod:`xen_core.cli.score`)."""
from __future__ import annotations

import argparse

from xen_core.cli import save_trained, set_threads
from xen_core.cli.options import add_box_trainer, box_train_options, load_clips
from xen_core.errors import XenError
from xen_core.train_options import BEHAVIOR_DEFAULTS

FRAMES_HELP = """\
Frames (--frames, one per --tracks file, same order): a folder of images whose stem is the
frame number (DAD: 001.jpg ..), or a video whose k-th frame (0-based) is frame k+1 for csv
tracks and frame k for kitti/dota. Needed for the flow and image modalities only; flow is
OpenCV DIS at 384x672 between consecutive model-rate frames (xen_core.inputs.flow)."""


def _frames(args: argparse.Namespace, clips) -> dict:
    from xen_core.inputs.frames import FrameSource

    if not args.frames:
        return {}
    if args.format == "mixed":
        raise XenError("--frames needs tracks of one format (give --format)")
    if len(args.frames) != len(clips):
        raise XenError(f"--frames needs one folder or video per tracks file: {len(args.frames)} for {len(clips)}")
    base = 1 if args.format == "csv" else 0
    return {name: FrameSource(path, base) for name, path in zip(clips, args.frames)}


def _train(args: argparse.Namespace) -> int:
    from xen_core.experts.behavior.model import BehaviorConfig, parse_inputs
    from xen_core.experts.behavior.train import train_behavior

    set_threads(args.threads)
    inputs = parse_inputs(args.inputs)
    clips = load_clips(args, allow_mixed=True)
    frames = _frames(args, clips)
    if len(inputs) > 1 and not frames:
        raise XenError(f"--inputs {','.join(inputs)} needs --frames (KITTI labels have no frames: use --inputs box)")
    cfg = BehaviorConfig(inputs=inputs, score=args.score, velocity_prior=args.velocity_prior)
    ck, hist = train_behavior(clips, cfg, box_train_options(args, clips), frames=frames)
    best = hist["best"]
    save_trained(ck, args.output, f"inputs {'+'.join(inputs)}, {args.score} score, {hist['n_train']} train / "
                 f"{hist['n_val']} val windows, {hist['steps']} steps, best validation MSE "
                 f"{hist['best_val_loss']:.3g} (constant velocity {best['cv']:.3g}, copy last box {best['copy']:.3g})")
    return 0


def add_train(sub: argparse._SubParsersAction) -> None:
    p = add_box_trainer(sub, "behavior", "train the behavior expert (FOL-style, Sec. 4.3) on normal tracks",
                        "Train the behavior expert's future-object-localisation network on normal tracks and store "
                        "its calibration.", BEHAVIOR_DEFAULTS, notes=(FRAMES_HELP,))
    p.add_argument("--inputs", default="box", help="modalities: box | box,flow | box,flow,image (Table 6)")
    p.add_argument("--frames", nargs="+", default=None, metavar="PATH", help="frames per tracks file (flow/image)")
    p.add_argument("--score", choices=["scaled", "unscaled"], default="scaled",
                   help="score the checkpoint defaults to: scaled by the predicted height (Xen) or FOL's unscaled")
    p.add_argument("--velocity-prior", action=argparse.BooleanOptionalAction, default=True,
                   help="decode a residual over constant velocity (docs/behavior.md; --no-velocity-prior: the paper's "
                        "decoder from P_t|t = 0 alone)")
    p.set_defaults(func=_train)


def score_options(p: argparse.ArgumentParser, spec) -> None:
    """``xen score behavior``'s own flag (which of the two scores) and its thread default (one: small recurrent
    ops run fastest on one core)."""
    p.add_argument("--score", choices=["scaled", "unscaled"], default=None,
                   help="scaled (Xen) or unscaled (FOL) score (default: the checkpoint's)")
    p.set_defaults(threads=1)


def score_kwargs(args: argparse.Namespace) -> dict:
    """``BehaviorScorer.from_checkpoint`` keywords of :func:`score_options`."""
    return {"score": args.score}
