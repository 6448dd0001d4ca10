"""``xen train`` / ``xen score`` for the paper's baselines: conv-ae, anopred, fol, fol-ensemble (Table 2).

The project modules that pull in torch are imported inside the ``run_*`` functions: the CLI imports every
command module to build its parser, and ``xen --help`` must not pay for torch.
"""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from xen_core import MODEL_RATE_HZ
from xen_core.cli import HelpFormatter, set_threads
from xen_core.errors import XenError

SOURCE_HELP = ("frame folders or videos; PATH[@FPS][:FIRST-LAST] gives a folder's frame rate and keeps input "
               "frames FIRST..LAST (e.g. normal_driving/camvid_0016E5_15fps@15:1-60)")
TRACKS_HELP = ("tracks files, one per --frames source and in the same order ('none' for a clip without tracks); "
               "csv boxes are in pixels of that source's frames unless --image-size is given")
#: CLI name -> score column / checkpoint expert.
NAMES = {"conv-ae": "conv_ae", "anopred": "anopred", "fol": "fol", "fol-ensemble": "fol_ensemble"}
DATA_NOTE = ("Train on normal driving only, e.g. ../shared/data/normal_driving/* (udacity_extra/* without the night "
             "clip) and udacity/solidWhiteRight.mp4. Never train on any frame of ../shared/data/dad/: it is the "
             "only real-crash evaluation.")


def _sources(specs: list[str], fps: float | None):
    from xen_core.inputs.video import parse_source, source_fps

    if fps is not None and not fps > 0:
        raise XenError(f"--fps must be > 0, got {fps}")
    out = [parse_source(s, fps) for s in specs]
    for s in out:
        source_fps(s)  # fail early: missing path, no frame rate
    names = [s.clip for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise XenError(f"two sources have the clip name {dup[0]!r}")
    return out


def _command() -> str | None:
    return "xen " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:2] in (["train"], ["score"]) else None


def _paired_tracks(sources, tracks: list[str] | None, fmt: str, image_size: str | None) -> dict:
    """``{clip: TrackClip restricted to the source's frame range, or None}`` for each source."""
    from xen_core.baselines.common import restrict_tracks
    from xen_core.inputs.tracks import parse_image_size, read_tracks
    from xen_core.inputs.video import iter_frames, source_fps

    if not tracks:
        return {s.clip: None for s in sources}
    if len(tracks) != len(sources):
        raise XenError(f"--tracks needs one file per --frames source ('none' for no tracks): got {len(tracks)} "
                       f"tracks for {len(sources)} sources")
    size = parse_image_size(image_size) if image_size else None
    out = {}
    for src, t in zip(sources, tracks):
        if t.lower() == "none":
            out[src.clip] = None
            continue
        sz = size
        if sz is None and fmt == "csv":
            first = next(iter(iter_frames(src, rate=None)))
            sz = (first.image.shape[1], first.image.shape[0])
        clip = next(iter(read_tracks(t, fmt, sz, source_fps(src)).values()))
        out[src.clip] = restrict_tracks(clip, src.first, src.last, src.clip)
    return out


# ----------------------------------------------------------------------------------------------- train
def _add_image_train(sub, name: str, what: str, extra: str) -> None:
    p = sub.add_parser(
        name, help=f"train the {what} baseline on normal frames", formatter_class=HelpFormatter,
        description=f"Train the {what} baseline (paper Sec. 6.1) on normal frames, read at the model rate. {extra} "
                    "Adam (no weight decay), batch 4, lr 2e-4; one clip is held out for validation (default: the "
                    "last source) and the epoch with the lowest validation loss is kept. The checkpoint carries "
                    "weights, config and the calibration of its score on the training clips.\n\n" + DATA_NOTE +
                    f"\n\nexample:\n  xen train {name} --frames ../shared/data/udacity/solidWhiteRight.mp4 "
                    f"../shared/data/normal_driving/kitti_raw_2011_09_26_10fps@10 -o {NAMES[name]}.pt")
    p.add_argument("--frames", nargs="+", required=True, metavar="SRC", help=SOURCE_HELP)
    p.add_argument("--fps", type=float, default=None, help="frame rate of frame folders without @FPS")
    p.add_argument("--profile", choices=["edge", "paper"], default="edge",
                   help="edge: small image and widths (shipped); paper: the original sizes (Table 7)")
    p.add_argument("--size", type=int, nargs=2, default=None, metavar=("H", "W"),
                   help="input resolution (default: the profile's)")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CHECKPOINT", help="checkpoint to write")
    p.add_argument("--val", nargs="*", default=None, metavar="CLIP",
                   help="clip names held out for validation; default: the last source")
    p.add_argument("--epochs", type=int, default=10, help="epochs")
    p.add_argument("--batch", type=int, default=4, help="batch size")
    p.add_argument("--lr", type=float, default=2e-4, help="Adam learning rate")
    p.add_argument("--max-steps", type=int, default=None, help="cap the optimiser steps (smoke runs)")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.add_argument("--rate", type=float, default=MODEL_RATE_HZ, help="model rate in Hz")
    p.add_argument("--no-hflip", action="store_true", help="no horizontal-flip augmentation")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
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
    if args.rate <= 0:
        raise XenError("--rate must be > 0")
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
    ckpt, hist = train_image_baseline(args.baseline, sources, config, val=args.val, epochs=args.epochs,
                                      batch=args.batch, lr=args.lr, max_steps=args.max_steps, seed=args.seed,
                                      rate=args.rate, hflip=not args.no_hflip, progress=not args.quiet,
                                      log=None if args.quiet else print, meta=meta)
    ckpt.save(args.output)
    m = ckpt.meta
    print(f"wrote {args.output}: {args.baseline} profile {args.profile}, {m['frames_train']} train / "
          f"{m['frames_val']} val frames, {m['steps']} steps, val loss {m['validation_loss']:.5f}, "
          f"{m['train_seconds']:.0f} s")
    return 0


def _add_fol_train(sub) -> None:
    p = sub.add_parser(
        "fol", help="train the FOL baseline on normal tracks (+ DIS flow)", formatter_class=HelpFormatter,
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
    p.add_argument("--epochs", type=int, default=5, help="epochs")
    p.add_argument("--batch", type=int, default=16, help="batch size (Table 8, behavior expert)")
    p.add_argument("--lr", type=float, default=5e-4, help="Adam learning rate (Table 8, behavior expert)")
    p.add_argument("--val-fraction", type=float, default=0.15, help="fraction of clips held out for validation")
    p.add_argument("--max-steps", type=int, default=None, help="cap the optimiser steps (smoke runs)")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.add_argument("--rate", type=float, default=MODEL_RATE_HZ, help="model rate in Hz")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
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
    ckpt, hist = train_fol(tracks, frames, args.profile, config.inputs, epochs=args.epochs, max_steps=args.max_steps,
                           batch_size=args.batch, lr=args.lr, val_fraction=args.val_fraction, seed=args.seed,
                           model_rate_hz=args.rate, sources=sources, progress=not args.quiet, meta=meta)
    ckpt.save(args.output)
    m = ckpt.meta
    print(f"wrote {args.output}: fol profile {args.profile}, inputs {'+'.join(config.inputs)}, {len(tracks)} clip(s), "
          f"{m['steps']} steps, val MSE {m['validation_loss']:.6f}, {m['train_seconds']:.0f} s")
    return 0


def _add_ensemble_train(sub) -> None:
    p = sub.add_parser(
        "fol-ensemble", help="bundle AnoPred + FOL into FOL-Ensemble and calibrate it on normal clips",
        formatter_class=HelpFormatter,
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
    p.add_argument("--rate", type=float, default=MODEL_RATE_HZ, help="model rate in Hz")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")
    p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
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
            "rate_hz": args.rate, "licence": args.licence}
    ckpt = build_fol_ensemble(ap, fol, {s.clip: s for s in srcs}, tracks, args.rate, args.sigma_scale,
                              progress=not args.quiet, meta=meta)
    ckpt.save(args.output)
    sc = ckpt.meta["scales"]
    print(f"wrote {args.output}: fol_ensemble, kappa_E {sc['kappa_err']:.5g} over {sc['frames']} frames, "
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
def add_score(sub: argparse._SubParsersAction) -> None:
    """Register ``xen score conv-ae|anopred|fol|fol-ensemble``."""
    texts = {
        "conv-ae": "Conv-AE: the pixel MSE of the reconstruction of frame t from the stack of frames t-9..t "
                   "(empty for the first 9 frames at the model rate).",
        "anopred": "AnoPred: -PSNR of the frame predicted from the 4 previous ones (empty for the first 4 frames).",
        "fol": "FOL: the unscaled prediction-consistency STD over the tracked objects (eq. fol-anomaly-score; 0 "
               "without objects, empty for the first 2 frames). Needs --tracks.",
        "fol-ensemble": "FOL-Ensemble: the mean of AnoPred's error map averaged with a Gaussian map of FOL's object "
                        "scores (empty for the first 4 frames). Give --tracks (without, no object is scored).",
    }
    for name, text in texts.items():
        col = NAMES[name]
        p = sub.add_parser(
            name, help=f"score clips with the {name} baseline ({col})", formatter_class=HelpFormatter,
            description=f"Score frame folders or videos frame by frame at the model rate with the same streaming "
                        f"scorer as 'xen evaluate' and write the scores CSV (clip,frame,{col}). {text} 'frame' "
                        f"keeps the input's frame numbers; 'clip' is the folder name or video stem.\n\n"
                        f"example:\n  xen score {name} --frames ../shared/data/dad/000478 --fps 20"
                        + (" --tracks ../shared/data/dad/000478/tracks.csv" if col in ("fol", "fol_ensemble") else "")
                        + " -o scores.csv")
        p.add_argument("--frames", nargs="+", required=True, metavar="SRC", help=SOURCE_HELP)
        p.add_argument("--fps", type=float, default=None, help="the input's frame rate (a video's own rate wins)")
        if col in ("fol", "fol_ensemble"):
            p.add_argument("--tracks", nargs="*", default=None, metavar="FILE", help=TRACKS_HELP)
            p.add_argument("--tracks-format", choices=["csv", "kitti", "dota"], default="csv", help="tracks format")
            p.add_argument("--image-size", default=None, metavar="WxH",
                           help="image size of the track boxes (default: the frames' size for csv)")
        p.add_argument("--checkpoint", type=Path, default=None,
                       help=f"{col} checkpoint (default: the shipped xen_core/weights/{col}.pt)")
        p.add_argument("-o", "--output", required=True, type=Path, metavar="CSV", help="scores CSV to write")
        p.add_argument("--threads", type=int, default=2, help="torch CPU threads")
        p.add_argument("--quiet", action="store_true", help="no progress bar")
        p.set_defaults(func=run_score, baseline=col)


def run_score(args: argparse.Namespace) -> int:
    from xen_core.baselines import SCORERS, score_source
    from xen_core.scores.io import write_scores_csv

    set_threads(args.threads)
    sources = _sources(args.frames, args.fps)
    tracks = {s.clip: None for s in sources}
    if getattr(args, "tracks", None):
        tracks = {c: (t.boxes if t is not None else None)
                  for c, t in _paired_tracks(sources, args.tracks, args.tracks_format, args.image_size).items()}
    elif args.baseline == "fol":
        raise XenError("fol scores tracked objects: give --tracks (one file per --frames source)")
    scorer = SCORERS[args.baseline].from_checkpoint(args.checkpoint)
    clips = {s.clip: score_source(scorer, s, tracks[s.clip], progress=not args.quiet) for s in sources}
    write_scores_csv(args.output, clips, [args.baseline])
    n = sum(len(c) for c in clips.values())
    bad = getattr(scorer, "bad_frames", 0)
    print(f"wrote {args.output}: {len(clips)} clip(s), {n} frames at {scorer.rate:g} Hz"
          + (f", {bad} bad frame(s) skipped" if bad else ""))
    return 0
