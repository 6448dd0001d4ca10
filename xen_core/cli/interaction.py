"""``xen train interaction`` and ``xen score interaction`` (Sec. 4.2), plus the tracks options shared with
``xen_core.cli.behavior``."""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from xen_core import MODEL_RATE_HZ
from xen_core.cli import HelpFormatter, set_threads
from xen_core.errors import XenError

FORMAT_BY_SUFFIX = {".txt": "kitti", ".csv": "csv", ".json": "dota"}
SUFFIX_BY_FORMAT = {v: k for k, v in FORMAT_BY_SUFFIX.items()}

TRACKS_HELP = """\
Tracks formats (--format, guessed from the file suffix when not given):
  kitti  KITTI tracking label_02 .txt: frame track_id type truncated occluded alpha
         left top right bottom ...; DontCare / track_id -1 skipped; 1242x375, 10 fps
  csv    MOT-style frame,track_id,label,x1,y1,x2,y2,score in pixels; needs --image-size
  dota   DoTA per-clip annotation .json (labels[].objects[].obj_track_id / bbox x1y1x2y2);
         1280x720, 10 fps
Training may mix formats (no --format): each file is read in the format of its suffix, and
--image-size / --fps then apply to the csv files only.
A folder given to --tracks means every file of the format in it. The clip name is the
file stem (its folder's name for a file called tracks.csv, as in the DAD layout)."""


def add_tracks_args(p: argparse.ArgumentParser, required_format: bool = False) -> None:
    """--tracks / --format / --image-size / --fps."""
    p.add_argument("--tracks", nargs="+", required=True, metavar="PATH",
                   help="tracks files (one clip each) or folders of them")
    p.add_argument("--format", choices=["kitti", "csv", "dota"], default=None,
                   help="tracks format (default: from the suffix: .txt kitti, .csv csv, .json dota)")
    p.add_argument("--image-size", default=None, metavar="WxH",
                   help="image size in pixels for the normalisation (required for csv)")
    p.add_argument("--fps", type=float, default=None,
                   help="input frame rate; frames are resampled to the 10 Hz model rate by stamp frame/fps "
                        "(default: 10, the KITTI / DoTA rate; DAD is 20, the udacity video 25)")
    p.add_argument("--threads", type=int, default=1,
                   help="torch CPU threads (small recurrent ops run fastest on one)")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")


def expand_tracks(paths: list[str], fmt: str | None, allow_mixed: bool = False) -> tuple[list[Path], str]:
    """Expand folders and settle the format (``"mixed"`` when ``allow_mixed`` and the suffixes differ)."""
    out: list[Path] = []
    for s in paths:
        p = Path(s)
        if p.is_dir():
            if fmt is None:
                raise XenError(f"{p}: a folder of tracks needs --format")
            files = sorted(p.glob(f"*{SUFFIX_BY_FORMAT[fmt]}"))
            if not files:
                raise XenError(f"{p}: no {SUFFIX_BY_FORMAT[fmt]} tracks file in this folder")
            out += files
        elif not p.is_file():
            raise XenError(f"{p}: no such tracks file")
        else:
            out.append(p)
    if fmt is None:
        fmts = {FORMAT_BY_SUFFIX.get(p.suffix.lower()) for p in out}
        if None in fmts or (len(fmts) != 1 and not allow_mixed):
            raise XenError("cannot tell the tracks format from the file suffixes; give --format kitti|csv|dota")
        fmt = fmts.pop() if len(fmts) == 1 else "mixed"
    return out, fmt


def load_clips(args: argparse.Namespace, allow_mixed: bool = False):
    """``{clip: TrackClip}`` from the tracks options.

    With ``allow_mixed`` (training) and no ``--format``, files of different suffixes are read each in the
    format of its suffix; then ``--image-size`` and ``--fps`` apply to the csv files, and kitti / dota files
    keep their native 10 fps.
    """
    from xen_core.inputs.tracks import read_tracks

    files, fmt = expand_tracks(args.tracks, args.format, allow_mixed)
    args.format = fmt
    if args.fps is not None and not args.fps > 0:
        raise XenError(f"--fps must be > 0, got {args.fps}")
    if fmt != "mixed":
        return read_tracks(files, fmt, args.image_size, args.fps or MODEL_RATE_HZ)
    clips: dict = {}
    for f in sorted({FORMAT_BY_SUFFIX[p.suffix.lower()] for p in files}):
        group = [p for p in files if FORMAT_BY_SUFFIX[p.suffix.lower()] == f]
        csv = f == "csv"
        part = read_tracks(group, f, args.image_size if csv else None, (args.fps if csv else None) or MODEL_RATE_HZ)
        for name in part:
            if name in clips:
                raise XenError(f"{part[name].source}: clip name {name!r} is also the name of {clips[name].source}")
        clips.update(part)
    return clips




def add_train_common(p: argparse.ArgumentParser, epochs: int, batch: int, lr: float) -> None:
    p.add_argument("-o", "--output", required=True, metavar="CHECKPOINT", help="checkpoint file to write (.pt)")
    p.add_argument("--epochs", type=int, default=epochs, help="passes over the training samples")
    p.add_argument("--max-steps", type=int, default=None, help="stop after this many optimiser steps")
    p.add_argument("--batch-size", type=int, default=batch, help="batch size (Table 8)")
    p.add_argument("--lr", type=float, default=lr, help="Adam learning rate, constant, no weight decay (Table 8)")
    p.add_argument("--val-fraction", type=float, default=0.15,
                   help="fraction of the clips held out for validation (of the windows with < 3 clips)")
    p.add_argument("--seed", type=int, default=0, help="seed of the split, the init and the shuffling")
    p.add_argument("--data", default=None, help="description of the training data, stored in the checkpoint meta")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")


def train_meta(args: argparse.Namespace, clips) -> dict:
    return {"command": shlex.join(["xen", *sys.argv[1:]]) if sys.argv and sys.argv[0].endswith("xen") else None,
            "data": args.data or f"{args.format} tracks: {', '.join(sorted(clips))}",
            "licence": args.licence or "that of the training data (not given)",
            "tracks_format": args.format, "normal_data_only": True}


def write_scores(clips_scores: dict, output: str, column: str) -> None:
    from xen_core.scores.io import write_scores_csv

    write_scores_csv(output, clips_scores, [column])


def _train(args: argparse.Namespace) -> int:
    from xen_core.experts.interaction.model import InteractionConfig
    from xen_core.experts.interaction.train import train_interaction

    set_threads(args.threads)
    clips = load_clips(args, allow_mixed=True)
    cfg = InteractionConfig(tau_std=args.tau_std, latent_relu=args.latent_relu, input_norm=args.input_norm,
                            input_gain=args.input_gain)
    ck, hist = train_interaction(clips, cfg, epochs=args.epochs, max_steps=args.max_steps,
                                 batch_size=args.batch_size, lr=args.lr, val_fraction=args.val_fraction,
                                 seed=args.seed, progress=not args.no_progress, meta=train_meta(args, clips))
    ck.save(args.output)
    cal = ck.calibration["int"]
    refs = hist["references"]
    print(f"wrote {args.output}: {hist['n_train']} train / {hist['n_val']} val pair windows, "
          f"{hist['steps']} steps, best validation loss {hist['best_val_loss']:.4f} (eq. im-loss; copy anchor "
          f"{refs['copy_anchor']:.4f}, linear extrapolation {refs['linear_extrapolation']:.4f}), latent variance "
          f"{hist['best']['latent_var']:.3g}, "
          f"calibrated tau_int = {cal.threshold:.4g} (mean {cal.mean:.4g}, std {cal.std:.4g})")
    return 0


def _score(args: argparse.Namespace) -> int:
    from xen_core.experts.interaction.scorer import InteractionScorer
    from xen_core.experts.offline import score_track_clips

    set_threads(args.threads)
    clips = load_clips(args)
    scorer = InteractionScorer.from_checkpoint(args.checkpoint)
    scores = score_track_clips("interaction", scorer, clips, MODEL_RATE_HZ, progress=not args.no_progress)
    write_scores(scores, args.output, "int")
    n = sum(len(s) for s in scores.values())
    msg = f"wrote {args.output}: {len(scores)} clip(s), {n} frames at {MODEL_RATE_HZ:g} Hz (raw s_int)"
    if scorer.bad_boxes:
        msg += f"; dropped {scorer.bad_boxes} bad box(es): {scorer.bad_box_reasons}"
    print(msg)
    return 0


def add_train(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli.defaults import INTERACTION_BATCH_SIZE as BATCH_SIZE
    from xen_core.cli.defaults import INTERACTION_LEARNING_RATE as LEARNING_RATE
    from xen_core.cli.defaults import INTERACTION_TAU_STD as TAU_STD

    p = sub.add_parser("interaction", help="train the interaction expert (GRU-AE, Sec. 4.2) on normal tracks",
                       formatter_class=HelpFormatter,
                       description="Train the GRU-AE of the interaction expert on normal-traffic tracks and store "
                                   "its calibration (KDE of its low-passed scores on the training clips).\n\n"
                                   + TRACKS_HELP)
    add_tracks_args(p)
    add_train_common(p, epochs=10, batch=BATCH_SIZE, lr=LEARNING_RATE)
    p.add_argument("--tau-std", type=float, default=TAU_STD, help="lower bound of lambda_std in eq. (im-loss)")
    p.add_argument("--latent-relu", action="store_true",
                   help="ReLU after phi_z as Sec. 6 reads (it collapses on KITTI: training then stops with an error)")
    p.add_argument("--input-norm", choices=["anchor", "none"], default="anchor",
                   help="anchor: anchor-relative, scaled encoder inputs and decoder outputs (docs/interaction.md); "
                        "none: the paper's raw boxes")
    p.add_argument("--input-gain", type=float, default=10.0,
                   help="gain of the anchor-relative units (positions in lambda_h / gain)")
    p.set_defaults(func=_train)


def add_score(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("interaction", help="score tracks with the interaction expert (column int)",
                       formatter_class=HelpFormatter,
                       description="Stream tracks frame by frame through the interaction expert, exactly as the "
                                   "online node, and write the raw (unfiltered) s_int per model-rate frame. The "
                                   "frame column keeps the input frame numbers; frames before the first full "
                                   "T_int window are empty cells.\n\n" + TRACKS_HELP)
    add_tracks_args(p)
    p.add_argument("--checkpoint", default=None, help="interaction checkpoint (default: the shipped one)")
    p.add_argument("-o", "--output", required=True, metavar="SCORES_CSV", help="scores CSV to write")
    p.set_defaults(func=_score)
