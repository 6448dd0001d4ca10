"""Option blocks shared by the ``xen`` commands, and the input readers behind them.

The ``add_*`` helpers register the same flags with the same help everywhere (``--no-progress``, ``--threads``,
``--frames``/``--fps``, ``--tracks``/``--format``/``--image-size``); the readers (:func:`parse_sources`,
:func:`load_clips`, :func:`paired_tracks`) turn them into sources and tracks. Nothing heavy is imported at
module level: building the parser must stay cheap (``xen --help``).
"""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path
from typing import Any

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.train_options import TrainOptions

SOURCE_HELP = ("frame folders or videos; PATH[@FPS][:FIRST-LAST] gives a folder's frame rate and keeps input "
               "frames FIRST..LAST (e.g. dad/000478@20:1-60)")
FORMAT_BY_SUFFIX = {".txt": "kitti", ".csv": "csv", ".json": "dota"}
SUFFIX_BY_FORMAT = {v: k for k, v in FORMAT_BY_SUFFIX.items()}
TRACKS_FORMATS = ("kitti", "csv", "dota")

TRACKS_HELP = """\
Tracks formats (--format, guessed from the file suffix when not given):
  kitti  KITTI tracking label_02 .txt: frame track_id type truncated occluded alpha
         left top right bottom ...; DontCare / track_id -1 skipped; 1242x375, 10 fps
  csv    MOT-style frame,track_id,label,x1,y1,x2,y2,score in pixels; needs --image-size
  dota   DoTA per-clip annotation .json (labels[].objects[].obj_track_id / bbox x1y1x2y2);
         1280x720, 10 fps
A folder given to --tracks means every file of the format in it. The clip name is the
file stem (its folder's name for a file called tracks.csv, as in the DAD layout)."""
#: :data:`TRACKS_HELP` of the trainers, which may mix formats.
TRAIN_TRACKS_HELP = TRACKS_HELP + """
Training may mix formats (no --format): each file is read in the format of its suffix, and
--image-size / --fps then apply to the csv files only."""


def add_progress(p: argparse.ArgumentParser) -> None:
    """``--no-progress`` (``args.no_progress``); ``--quiet`` is its hidden alias."""
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--quiet", dest="no_progress", action="store_true", help=argparse.SUPPRESS)


def add_threads(p: argparse.ArgumentParser, default: int = 2) -> None:
    """``--threads``: torch CPU threads."""
    p.add_argument("--threads", type=int, default=default,
                   help="torch CPU threads (small recurrent ops run fastest on one)" if default == 1
                   else "torch CPU threads")


def add_frames(p: argparse.ArgumentParser, required: bool = True, help: str = SOURCE_HELP,
               fps_help: str = "the input's frame rate (a video's own rate wins)") -> None:
    """``--frames SRC...`` and ``--fps``."""
    p.add_argument("--frames", nargs="+" if required else "*", required=required, default=None, metavar="SRC",
                   help=help)
    p.add_argument("--fps", type=float, default=None, help=fps_help)


def add_tracks_format(p: argparse.ArgumentParser, image_size_help: str) -> None:
    """``--format`` (alias ``--tracks-format``) and ``--image-size``."""
    p.add_argument("--format", "--tracks-format", dest="format", choices=TRACKS_FORMATS, default=None,
                   help="tracks format (default: from the suffix: .txt kitti, .csv csv, .json dota)")
    p.add_argument("--image-size", default=None, metavar="WxH", help=image_size_help)


def add_train_tail(p: argparse.ArgumentParser) -> None:
    """The last flags of a trainer: ``--model-rate-hz``, ``--licence``, ``--threads``, ``--no-progress``."""
    p.add_argument("--model-rate-hz", type=float, default=MODEL_RATE_HZ, help="model rate in Hz")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")
    add_threads(p)
    add_progress(p)


def add_tracks_args(p: argparse.ArgumentParser) -> None:
    """The tracks-only inputs of the box experts: ``--tracks`` (files or folders), format, size, ``--fps``,
    ``--threads`` (default 1) and ``--no-progress``."""
    p.add_argument("--tracks", nargs="+", required=True, metavar="PATH",
                   help="tracks files (one clip each) or folders of them")
    add_tracks_format(p, "image size in pixels for the normalisation (required for csv)")
    p.add_argument("--fps", type=float, default=None,
                   help=f"input frame rate; frames are resampled to the {MODEL_RATE_HZ:g} Hz model rate by stamp "
                        "frame/fps (default: 10, the KITTI / DoTA rate; DAD is 20, the udacity video 25)")
    add_threads(p, 1)
    add_progress(p)


def add_box_train_args(p: argparse.ArgumentParser, defaults: TrainOptions) -> None:
    """The flags of the box-expert trainers (``xen train interaction|behavior``): :func:`add_tracks_args`, then
    ``-o``, the :class:`~xen_core.train_options.TrainOptions` fields and the meta's ``--data`` / ``--licence``,
    with the trainer's ``defaults``."""
    add_tracks_args(p)
    p.add_argument("-o", "--output", required=True, metavar="CHECKPOINT", help="checkpoint file to write (.pt)")
    p.add_argument("--epochs", type=int, default=defaults.epochs, help="passes over the training samples")
    p.add_argument("--max-steps", type=int, default=defaults.max_steps, help="stop after this many optimiser steps")
    p.add_argument("--batch-size", type=int, default=defaults.batch_size, help="batch size (Table 8)")
    p.add_argument("--lr", type=float, default=defaults.lr,
                   help="Adam learning rate, constant, no weight decay (Table 8)")
    p.add_argument("--val-fraction", type=float, default=defaults.val_fraction,
                   help="fraction of the clips held out for validation (of the windows with < 3 clips)")
    p.add_argument("--seed", type=int, default=defaults.seed, help="seed of the split, the init and the shuffling")
    p.add_argument("--data", default=None, help="description of the training data, stored in the checkpoint meta")
    p.add_argument("--licence", default=None, help="licence of the training data, stored in the checkpoint meta")


def add_box_trainer(sub: argparse._SubParsersAction, name: str, help: str, description: str,
                    defaults: TrainOptions, notes: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """``xen train NAME`` of a box expert: its ``description``, then :data:`TRAIN_TRACKS_HELP` and ``notes``,
    and the flags of :func:`add_box_train_args` with the trainer's ``defaults``."""
    from xen_core.cli import add_command

    p = add_command(sub, name, help=help, description="\n\n".join((description, TRAIN_TRACKS_HELP, *notes)))
    add_box_train_args(p, defaults)
    return p


def box_train_options(args: argparse.Namespace, clips: dict) -> TrainOptions:
    """The :class:`~xen_core.train_options.TrainOptions` of :func:`add_box_train_args`, with the checkpoint meta
    (command, data, licence, tracks format) of the training ``clips``."""
    meta = {"command": command_line(),
            "data": args.data or f"{args.format} tracks: {', '.join(sorted(clips))}",
            "licence": args.licence or "that of the training data (not given)",
            "tracks_format": args.format, "normal_data_only": True}
    return TrainOptions(epochs=args.epochs, max_steps=args.max_steps, batch_size=args.batch_size, lr=args.lr,
                        val_fraction=args.val_fraction, seed=args.seed, progress=not args.no_progress, meta=meta)


def command_line() -> str | None:
    """The ``xen ...`` command being run, for a checkpoint's meta (None when not run as ``xen``)."""
    if sys.argv[1:2] in (["train"], ["score"]):
        return "xen " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    return None


def parse_sources(specs: list[str], fps: float | None, check: bool = True) -> list[Any]:
    """``video.Source`` of each ``--frames`` spec; with ``check``, fail early (missing path, no frame rate,
    two sources of one clip name)."""
    from xen_core.inputs.video import parse_source, source_fps

    if fps is not None and not fps > 0:
        raise XenError(f"--fps must be > 0, got {fps}")
    out = [parse_source(s, fps) for s in specs]
    if check:
        for s in out:
            source_fps(s)
        names = [s.clip for s in out]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise XenError(f"two sources have the clip name {dup[0]!r}")
    return out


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


def load_clips(args: argparse.Namespace, allow_mixed: bool = False) -> dict:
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


def paired_tracks(sources: list[Any], tracks: list[str] | None, fmt: str | None, image_size: str | None) -> dict:
    """``{clip: TrackClip restricted to the source's frame range, or None}``: ``tracks`` holds one file per
    source, in the same order (``none`` for a clip without tracks); ``fmt`` None reads each file in the format
    of its suffix; csv boxes are in pixels of the source's frames unless ``image_size`` is given."""
    from xen_core.baselines.frames import restrict_tracks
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
        f = fmt or FORMAT_BY_SUFFIX.get(Path(t).suffix.lower())
        if f is None:
            raise XenError(f"{t}: cannot tell the tracks format from the suffix; give --format kitti|csv|dota")
        sz = size
        if sz is None and f == "csv":
            first = next(iter(iter_frames(src, model_rate_hz=None)))
            sz = (first.image.shape[1], first.image.shape[0])
        clip = next(iter(read_tracks(t, f, sz, source_fps(src)).values()))
        out[src.clip] = restrict_tracks(clip, src.first, src.last, src.clip)
    return out
