"""``xen train`` for the paper's baselines: conv-ae, anopred, fol, fol-ensemble (Table 2), and the check of
``xen score fol`` (the generic :mod:`xen_core.cli.score`).

The project modules that pull in torch are imported inside the ``run_*`` functions: the CLI imports every
command module to build its parser, and ``xen --help`` must not pay for torch.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from xen_core.cli import add_command, save_trained, set_threads
from xen_core.cli.options import SOURCE_HELP, add_frames, add_train_tail
from xen_core.cli.options import command_line as _command
from xen_core.cli.options import paired_tracks as _paired_tracks
from xen_core.cli.options import parse_sources as _sources
from xen_core.errors import XenError
from xen_core.experts import REGISTRY
from xen_core.train_options import FOL_DEFAULTS, IMAGE_DEFAULTS, TrainOptions

TRACKS_HELP = ("tracks files, one per --frames source and in the same order ('none' for a clip without tracks); "
               "csv boxes are in pixels of that source's frames unless --image-size is given")
#: CLI name -> score column / checkpoint expert.
NAMES = {s.cli_name: s.name for s in REGISTRY.values() if s.cli == __name__}
DATA_NOTE = ("Train on normal driving only, e.g. ../shared/data/normal_driving/* (udacity_extra/* without the night "
             "clip) and udacity/solidWhiteRight.mp4. Never train on any frame of ../shared/data/dad/: it is the "
             "only real-crash evaluation.")


# ----------------------------------------------------------------------------------------------- train
def _add_options(p: argparse.ArgumentParser, defaults: TrainOptions, source: str = "",
                 val_fraction: bool = False) -> None:
    """The :class:`~xen_core.train_options.TrainOptions` flags of a baseline trainer, with its ``defaults``:
    ``--epochs``, ``--batch``, ``--lr`` (``source`` ends their help), ``--val-fraction`` when it reads one,
    ``--max-steps``, ``--seed``."""
    p.add_argument("--epochs", type=int, default=defaults.epochs, help="epochs")
    p.add_argument("--batch", type=int, default=defaults.batch_size, help="batch size" + source)
    p.add_argument("--lr", type=float, default=defaults.lr, help="Adam learning rate" + source)
    if val_fraction:
        p.add_argument("--val-fraction", type=float, default=defaults.val_fraction,
                       help="fraction of clips held out for validation")
    p.add_argument("--max-steps", type=int, default=defaults.max_steps, help="cap the optimiser steps (smoke runs)")
    p.add_argument("--seed", type=int, default=defaults.seed, help="random seed")


def _add_image_train(sub, name: str, what: str, extra: str) -> None:
    p = add_command(
        sub, name, help=f"train the {what} baseline on normal frames",
        description=f"Train the {what} baseline (paper Sec. 6.1) on normal frames, read at the model rate. {extra} "
                    "Adam (no weight decay), batch 4, lr 2e-4; one clip is held out for validation (default: the "
                    "last source) and the epoch with the lowest validation loss is kept. The checkpoint carries "
                    "weights, config and the calibration of its score on the training clips.\n\n" + DATA_NOTE +
                    f"\n\nexample:\n  xen train {name} --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    f"../shared/data/normal_driving/kitti_raw_2011_09_26_10fps@10 -o {NAMES[name]}.pt")
    add_frames(p, fps_help="frame rate of frame folders without @FPS")
    p.add_argument("--profile", choices=["edge", "paper"], default="edge",
                   help="edge: small image and widths (shipped); paper: the original sizes (Table 7)")
    p.add_argument("--size", type=int, nargs=2, default=None, metavar=("H", "W"),
                   help="input resolution (default: the profile's)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    p.add_argument("--val", nargs="*", default=None, metavar="CLIP",
                   help="clip names held out for validation; default: the last source")
    _add_options(p, IMAGE_DEFAULTS)
    p.add_argument("--no-hflip", action="store_true", help="no horizontal-flip augmentation")
    add_train_tail(p)
    if name == "anopred":
        p.add_argument("--no-residual", action="store_true",
                       help="Liu et al.'s tanh output instead of D-residual (the last frame + a correction)")
    p.set_defaults(func=run_train_image, baseline=NAMES[name])


def run_train_image(args: argparse.Namespace) -> int:
    from xen_core.baselines import anopred, conv_ae
    from xen_core.baselines.train import train_image_baseline

    set_threads(args.threads)
    if args.max_steps is not None and args.max_steps < 1:
        raise XenError("--max-steps must be >= 1")
    if args.model_rate_hz <= 0:
        raise XenError("--model-rate-hz must be > 0")
    mod = conv_ae if args.baseline == "conv_ae" else anopred
    config = mod.get_profile(args.profile)
    if getattr(args, "no_residual", False):
        config.residual = False
    if args.size is not None:
        if min(args.size) < 16:
            raise XenError(f"--size must be >= 16 per side, got {args.size}")
        config.size = (int(args.size[0]), int(args.size[1]))
    try:
        mod.ConvAE(config) if args.baseline == "conv_ae" else mod.UNet(config)
    except XenError as e:
        raise XenError(f"--size: {e}") from None
    sources = _sources(args.frames, args.fps)
    meta = {"command": _command(), "data": [str(s) for s in sources], "profile": args.profile,
            "licence": args.licence}
    options = _train_options(args, meta)
    ckpt, hist = train_image_baseline(args.baseline, sources, config, options, val_clips=args.val,
                                      hflip=not args.no_hflip, log=None if args.no_progress else print)
    m = ckpt.meta
    save_trained(ckpt, args.output, f"{args.baseline} profile {args.profile}, {m['frames_train']} train / "
                 f"{m['frames_val']} val frames, {m['steps']} steps, val loss {m['validation_loss']:.5f}, "
                 f"{m['train_seconds']:.0f} s")
    return 0


def _train_options(args: argparse.Namespace, meta: dict, **extra) -> TrainOptions:
    """The :class:`~xen_core.train_options.TrainOptions` of a baseline's ``xen train`` flags (:func:`_add_options`)."""
    return TrainOptions(epochs=args.epochs, max_steps=args.max_steps, batch_size=args.batch, lr=args.lr,
                        seed=args.seed, model_rate_hz=args.model_rate_hz, progress=not args.no_progress, meta=meta,
                        **extra)


def _add_fol_train(sub) -> None:
    p = add_command(
        sub, "fol", help="train the FOL baseline on normal tracks (+ DIS flow)",
        description="Train FOL (Yao et al. 2019; paper Sec. 6.1) with the behavior expert's network and samples, through the one training loop: "
                    "box and flow GRU encoders, delta=10 decoder, MSE on future boxes, Adam, batch 16, lr 5e-4; no "
                    "ego motion. Its score is the unscaled prediction-consistency STD (eq. fol-anomaly-score). "
                    "With --inputs box,flow (default) every --tracks file needs its --frames source (same order) "
                    "for the DIS flow; --inputs box trains from tracks alone (e.g. KITTI labels). The checkpoint "
                    "is calibrated on its raw fol scores on the training clips.\n\n"
                    "Tracks without frames (e.g. KITTI labels) go to --box-tracks and need --inputs box: the "
                    "shipped fol.pt is such a box-only FOL, trained on KITTI label_02 and the Udacity tracks.\n\n"
                    + DATA_NOTE + "\n\nexample:\n  xen train fol --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    "--tracks ../shared/data/udacity/solidWhiteRight.tracks.csv -o fol.pt --val-fraction 0\n"
                    "  xen train fol --inputs box --frames ../shared/data/udacity/solidWhiteRight.mp4 --tracks "
                    "../shared/data/udacity/solidWhiteRight.tracks.csv --box-tracks "
                    "../shared/data/kitti_tracking/label_02/*.txt --box-tracks-format kitti -o fol_box.pt")
    p.add_argument("--tracks", nargs="*", default=[], metavar="FILE", help=TRACKS_HELP)
    p.add_argument("--frames", nargs="*", default=None, metavar="SRC", help=SOURCE_HELP + "; needed for flow")
    p.add_argument("--box-tracks", nargs="*", default=[], metavar="FILE",
                   help="more tracks files without frames (box-only FOL, --inputs box), e.g. KITTI label_02")
    p.add_argument("--box-tracks-format", choices=["csv", "kitti", "dota"], default="kitti",
                   help="format of the --box-tracks files (csv needs --image-size)")
    p.add_argument("--tracks-format", choices=["csv", "kitti", "dota"], default="csv", help="tracks file format")
    p.add_argument("--image-size", default=None, metavar="WxH",
                   help="image size of the track boxes (default: the frames' size for csv, the format's otherwise)")
    p.add_argument("--fps", type=float, default=None,
                   help="frame rate of frame folders without @FPS / of csv tracks without frames")
    p.add_argument("--inputs", default="box,flow", help="box,flow (FOL) or box")
    p.add_argument("--profile", choices=["edge", "paper"], default="edge",
                   help="edge: GRU/FC width 256 (shipped); paper: 512 (behavior expert sizes)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    _add_options(p, FOL_DEFAULTS, " (Table 8, behavior expert)", val_fraction=True)
    add_train_tail(p)
    p.set_defaults(func=run_train_fol)


def run_train_fol(args: argparse.Namespace) -> int:
    from xen_core.baselines.fol import fol_config, train_fol
    from xen_core.inputs.tracks import read_tracks

    set_threads(args.threads)
    config = fol_config(args.profile, args.inputs)
    if args.epochs < 1 or args.batch < 1 or not args.lr > 0:
        raise XenError("--epochs and --batch must be >= 1 and --lr > 0")
    if not 0 <= args.val_fraction < 1:
        raise XenError(f"--val-fraction must be in [0, 1), got {args.val_fraction}")
    if not args.tracks and not args.box_tracks:
        raise XenError("give --tracks (with --frames) and/or --box-tracks")
    sources = None
    frames = None
    tracks: dict = {}
    if args.frames:
        srcs = _sources(args.frames, args.fps)
        paired = _paired_tracks(srcs, args.tracks, args.tracks_format, args.image_size)
        tracks = {c: t for c, t in paired.items() if t is not None}
        sources = {s.clip: s for s in srcs if s.clip in tracks}
        frames = {c: s.path for c, s in sources.items()}
    elif args.tracks:
        if "flow" in config.inputs:
            raise XenError("--inputs box,flow needs --frames (one source per tracks file) for the DIS flow; "
                           "use --inputs box for tracks without frames")
        if args.tracks_format == "csv" and not args.image_size:
            raise XenError("csv tracks without --frames need --image-size WxH")
        tracks = read_tracks(args.tracks, args.tracks_format, args.image_size, args.fps)
    if args.box_tracks:
        if "flow" in config.inputs:
            raise XenError("--box-tracks have no frames, so no flow: use --inputs box")
        if args.box_tracks_format == "csv" and not args.image_size:
            raise XenError("csv --box-tracks need --image-size WxH")
        extra = read_tracks(args.box_tracks, args.box_tracks_format,
                            args.image_size if args.box_tracks_format == "csv" else None,
                            args.fps if args.box_tracks_format == "csv" else None)
        dup = sorted(set(extra) & set(tracks))
        if dup:
            raise XenError(f"two tracks clips are named {dup[0]!r}")
        tracks.update(extra)
    if not tracks:
        raise XenError("no tracks to train on")
    meta = {"command": _command(), "data": [str(t) for t in [*args.tracks, *args.box_tracks]]
            + [str(f) for f in (args.frames or [])], "licence": args.licence}
    options = _train_options(args, meta, val_fraction=args.val_fraction)
    ckpt, hist = train_fol(tracks, args.profile, options, inputs=config.inputs, frames=frames, sources=sources)
    m = ckpt.meta
    save_trained(ckpt, args.output, f"fol profile {args.profile}, inputs {'+'.join(config.inputs)}, "
                 f"{len(tracks)} clip(s), {m['steps']} steps, val MSE {m['validation_loss']:.6f}, "
                 f"{m['train_seconds']:.0f} s")
    return 0


def _add_ensemble_train(sub) -> None:
    p = add_command(
        sub, "fol-ensemble", help="bundle AnoPred + FOL into FOL-Ensemble and calibrate it on normal clips",
        description="FOL-Ensemble (Yao et al. 2022; paper Sec. 6.1) has no weights of its own: it averages "
                    "AnoPred's per-pixel error map with a map of FOL's object scores (a Gaussian at each box "
                    "centre); the score is the fused map's mean. This command bundles an AnoPred and a FOL "
                    "checkpoint, measures the two maps' scales on the normal clips given (kappa_E, kappa_M) and "
                    "calibrates the score there.\n\n" + DATA_NOTE +
                    "\n\nexample:\n  xen train fol-ensemble --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    "../shared/data/normal_driving/camvid_0016E5_15fps@15 --tracks "
                    "../shared/data/udacity/solidWhiteRight.tracks.csv none -o fol_ensemble.pt")
    p.add_argument("--frames", nargs="+", required=True, metavar="SRC", help=SOURCE_HELP)
    p.add_argument("--tracks", nargs="*", default=None, metavar="FILE", help=TRACKS_HELP)
    p.add_argument("--tracks-format", choices=["csv", "kitti", "dota"], default="csv", help="tracks file format")
    p.add_argument("--image-size", default=None, metavar="WxH", help="image size of the track boxes")
    p.add_argument("--fps", type=float, default=None, help="frame rate of frame folders without @FPS")
    p.add_argument("--anopred", type=Path, default=None,
                   help="AnoPred checkpoint (default: the shipped xen_core/weights/anopred.pt)")
    p.add_argument("--fol", type=Path, default=None, help="FOL checkpoint (default: the shipped xen_core/weights/fol.pt)")
    p.add_argument("--sigma-scale", type=float, default=0.25, help="Gaussian sigma as a fraction of the box size")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    add_train_tail(p)
    p.set_defaults(func=run_train_ensemble)


def run_train_ensemble(args: argparse.Namespace) -> int:
    from xen_core.baselines.fol_ensemble import build_fol_ensemble
    from xen_core.checkpoint import resolve_checkpoint

    set_threads(args.threads)
    ap = resolve_checkpoint(args.anopred, "anopred")
    fol = resolve_checkpoint(args.fol, "fol")
    srcs = _sources(args.frames, args.fps)
    paired = _paired_tracks(srcs, args.tracks, args.tracks_format, args.image_size)
    tracks = {c: (t.boxes if t is not None else None) for c, t in paired.items()}
    meta = {"command": _command(), "data": [str(s) for s in srcs] + [str(t) for t in (args.tracks or [])],
            "model_rate_hz": args.model_rate_hz, "licence": args.licence}
    ckpt = build_fol_ensemble(ap, fol, {s.clip: s for s in srcs}, tracks, args.model_rate_hz, args.sigma_scale,
                              progress=not args.no_progress, meta=meta)
    sc = ckpt.meta["scales"]
    save_trained(ckpt, args.output, f"fol_ensemble, kappa_E {sc['kappa_err']:.5g} over {sc['frames']} frames, "
                 f"kappa_M {sc['kappa_obj']:.5g} over {sc['objects']} object scores, {len(srcs)} clip(s)")
    return 0


def add_train(sub: argparse._SubParsersAction) -> None:
    """Register ``xen train conv-ae|anopred|fol|fol-ensemble``."""
    _add_image_train(sub, "conv-ae", "Conv-AE",
                     "Conv-AE (Hasan et al. 2016) reconstructs a stack of 10 RGB frames; loss: MSE of the stack.")
    _add_image_train(sub, "anopred", "AnoPred",
                     "AnoPred (Liu et al. 2018) is a u-net that predicts frame t from frames t-4..t-1; loss: "
                     "intensity (L2) + gradient (the original's flow and adversarial terms are not used).")
    _add_fol_train(sub)
    _add_ensemble_train(sub)


# ----------------------------------------------------------------------------------------------- score
def check_score(args: argparse.Namespace, spec) -> None:
    """``xen score fol`` scores tracked objects: frames without tracks would score 0 everywhere."""
    if spec.name == NAMES["fol"] and args.frames and not args.tracks:
        raise XenError("fol scores tracked objects: give --tracks (one file per --frames source)")
