"""``xen score EXPERT``: one command for every registry entry, built from :data:`xen_core.experts.REGISTRY`.

Each entry gets a sub-command named :attr:`~xen_core.experts.ExpertSpec.cli_name` (``scene``, ``conv-ae``, ...).
Its flags follow its ``inputs``: ``--frames``/``--fps`` for an image scorer, ``--tracks``/``--format``/
``--image-size`` for a box scorer, both for one that reads both; the ``score_options`` hook of its
:attr:`~xen_core.experts.ExpertSpec.cli` module adds flags of its own (``--score``, ``--raft-weights``).

Two ways in, both through :mod:`xen_core.experts.offline` as ``xen evaluate`` scores:

* ``--frames SRC...`` (and, for a box scorer, ``--tracks`` with one file per source): the frames drive the
  clock (:func:`~xen_core.experts.offline.clip_frames` at the model rate) and each kept frame carries its
  boxes by input frame number;
* ``--tracks PATH...`` alone (a box scorer whose checkpoint reads no image): the tracks drive the clock
  (:func:`~xen_core.experts.offline.score_track_clips`).
"""
from __future__ import annotations

import argparse
from pathlib import Path

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import REGISTRY, ExpertSpec, get


def _add_one(sub: argparse._SubParsersAction, spec: ExpertSpec) -> None:
    from xen_core.cli import add_command
    from xen_core.cli.options import SOURCE_HELP, TRACKS_HELP, add_frames, add_progress, add_threads, \
        add_tracks_format

    images, boxes = "image" in spec.inputs, "boxes" in spec.inputs
    cols = ",".join(spec.columns)
    example = f"xen score {spec.cli_name}"
    if images:
        example += " --frames ../shared/data/dad/000478 --fps 20"
    if boxes:
        example += " --tracks ../shared/data/dad/000478/tracks.csv"
    ways = ""
    if images and boxes:
        ways = ("\n\nInputs: --frames SRC... with --tracks (one file per source, same order, 'none' for a clip "
                "without tracks): the frames drive the clock and each kept frame gets its boxes; or --tracks "
                "alone when the checkpoint reads no image.\n\n" + TRACKS_HELP)
    elif boxes:
        ways = "\n\n" + TRACKS_HELP
    p = add_command(
        sub, spec.cli_name, help=f"score with the {spec.cli_name} {'expert' if spec.fused else 'baseline' if not spec.reference else 'reference'} ({cols})",
        description=f"Stream clips frame by frame at the model rate through the {spec.cli_name} scorer, exactly as "
                    f"its ROS node and 'xen evaluate' do, and write the scores CSV (clip,frame,{cols}): "
                    f"{spec.about} 'frame' keeps the input's frame numbers (file numbers for folders, 1-based "
                    f"positions for videos); 'clip' is the folder name or video stem (the tracks file's stem "
                    f"for tracks alone).{ways}\n\nexample:\n  {example} -o scores.csv")
    if images:
        add_frames(p, required=not boxes, help=SOURCE_HELP if not boxes else SOURCE_HELP + "; with --tracks: one "
                   "tracks file per source",
                   fps_help="the input's frame rate (a video's own rate wins); of the tracks, for tracks alone")
    if boxes:
        p.add_argument("--tracks", nargs="+" if not images else "*", required=not images, default=None,
                       metavar="PATH", help="tracks files (one clip each), or folders of them for tracks alone")
        add_tracks_format(p, "image size of the track boxes in pixels (default: the frames' size; "
                             "required for csv tracks alone)")
        if not images:
            p.add_argument("--fps", type=float, default=None,
                           help=f"tracks frame rate, resampled to the {MODEL_RATE_HZ:g} Hz model rate (default 10)")
    ck = f"the shipped xen_core/weights/{spec.checkpoint}" if spec.checkpoint else "none: no weights"
    p.add_argument("--checkpoint", type=Path, default=None, help=f"{spec.name} checkpoint (default: {ck})")
    p.add_argument("-o", "--output", required=True, type=Path, metavar="CSV", help="scores CSV to write")
    add_threads(p, 2 if images else 1)
    add_progress(p)
    hook = spec.cli_hook("score_options")
    if hook is not None:
        hook(p, spec)
    p.set_defaults(func=run, expert_name=spec.name)


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``xen score`` with one sub-command per registry entry."""
    from xen_core.cli import add_command

    score = add_command(sub, "score", help="score clips with an expert, writing the scores CSV",
                        description="Score clips with an expert (or a baseline, or a reference) and write the "
                                    "per-frame scores CSV (clip,frame,<its columns>) that 'xen fuse' and "
                                    "'xen calibrate' read.")
    ssub = score.add_subparsers(dest="expert", metavar="EXPERT", required=True)
    for spec in REGISTRY.values():
        _add_one(ssub, spec)


def run(args: argparse.Namespace) -> int:
    """Score the clips of ``args`` with the entry ``args.expert_name`` and write the scores CSV."""
    from xen_core.cli import set_threads
    from xen_core.cli.options import load_clips, paired_tracks, parse_sources
    from xen_core.experts.offline import clip_frames, score_frames, score_track_clips
    from xen_core.scores.io import write_scores_csv

    spec = get(args.expert_name)
    frames, tracks = getattr(args, "frames", None), getattr(args, "tracks", None)
    if not frames and not tracks:
        raise XenError("give --frames and/or --tracks")
    check = spec.cli_hook("check_score")
    if check is not None:
        check(args, spec)
    set_threads(args.threads)
    sources = parse_sources(frames, args.fps) if frames else None
    paired = paired_tracks(sources, tracks, args.format, args.image_size) if sources and tracks else None
    kwargs = spec.cli_hook("score_kwargs")
    scorer = spec.build(str(args.checkpoint) if args.checkpoint else None, **(kwargs(args) if kwargs else {}))
    model_rate_hz = getattr(scorer, "model_rate_hz", None) or MODEL_RATE_HZ
    needs = tuple(getattr(scorer, "frame_inputs", spec.inputs))
    progress = not args.no_progress
    if sources is not None:
        clips = {}
        for s in sources:
            t = paired[s.clip] if paired else None
            boxes = t.boxes if t is not None else ({} if "boxes" in spec.inputs else None)
            clips[s.clip] = score_frames({spec.name: scorer}, clip_frames(s, boxes, model_rate_hz=model_rate_hz),
                                         progress=progress, desc=f"score {s.clip}")
    else:
        if "image" in needs:
            raise XenError(f"this checkpoint reads {'+'.join(needs)}: give --frames (one source per tracks file)")
        clips = score_track_clips(spec.name, scorer, load_clips(args), model_rate_hz, progress=progress)
    write_scores_csv(args.output, clips, list(spec.columns))
    n = sum(len(c) for c in clips.values())
    msg = (f"wrote {args.output}: {len(clips)} clip(s), {n} frames at {model_rate_hz:g} Hz "
           f"(raw {', '.join(spec.columns)})")
    print(msg + _counts(scorer))
    return 0


def _counts(scorer) -> str:
    """What the scorer dropped, where it counts it (``bad_boxes``, ``bad_frames``, ``missing_inputs``)."""
    out = ""
    if getattr(scorer, "bad_boxes", 0):
        out += f"; dropped {scorer.bad_boxes} bad box(es): {getattr(scorer, 'bad_box_reasons', {})}"
    if getattr(scorer, "bad_frames", 0):
        out += f"; {scorer.bad_frames} bad frame(s) skipped"
    if getattr(scorer, "missing_inputs", None):
        out += f"; frames without {dict(scorer.missing_inputs)} (zeros used)"
    return out
