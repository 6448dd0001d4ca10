"""``xen calibrate``: fit the normalisation and thresholds (Sec. 5.1) to normal driving, without retraining.

Three inputs, one output (a calibration JSON, :meth:`xen_core.scores.calibration.Calibration.save`):

* ``xen calibrate SCORES_CSV``: expert scores already computed (``xen score``, ``xen bag to-csv``);
* ``xen calibrate --clips DIR``: a folder of normal clips (videos or frame folders, optional tracks), scored here
  with the experts' streaming scorers;
* ``xen calibrate --bag BAG``: a bag of normal driving, either recorded with ``xen bag record`` (it holds the
  ``/xen/<expert>/scores`` topics: those scores are used) or made by ``xen bag from-video`` (camera and tracks
  only: it is scored here first, as ``--clips``). Reading bags is ROS's business: the ``xen`` entry point
  (:mod:`xen_ros.cli`) registers its reader (:func:`register_bag_reader`), so this module never imports ROS.

The orchestration (scoring clips with the experts) is :mod:`xen_core.eval.recalibrate`; the maths
:mod:`xen_core.scores.calibration`.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, Callable

from xen_core import MODEL_RATE_HZ
from xen_core.cli.defaults import CALIBRATION_ALPHA as DEFAULT_ALPHA
from xen_core.experts import DEFAULT_SUPPORT, SUPPORTS
from xen_core.cli.defaults import LOWPASS_STARTS
from xen_core.config import LOWPASS_CUTOFF_HZ
from xen_core.errors import XenError

#: The ``--bag`` reader: ``(bags, score_clips, tmp=None, progress=True) -> {clip: ClipScores}``
#: (:func:`xen_ros.tools.bag_calibrate.scores_from_bags`), registered by the ``xen`` entry point.
_BAG_READER: list[Callable[..., dict]] = []


def register_bag_reader(reader: Callable[..., dict]) -> None:
    """Set the reader of ``xen calibrate --bag`` (``xen_ros`` does, so that the core never imports ROS)."""
    _BAG_READER[:] = [reader]


def parse_support(text: str | None) -> dict[str, str]:
    """Parse ``ffp=real,str=positive`` into a dict."""
    out: dict[str, str] = {}
    for item in (text or "").split(","):
        if not item.strip():
            continue
        if "=" not in item:
            raise XenError(f"--support items look like ffp=real, got {item!r}")
        k, v = (s.strip() for s in item.split("=", 1))
        if k not in DEFAULT_SUPPORT or v not in SUPPORTS:
            raise XenError(f"--support: expected EXPERT={'|'.join(SUPPORTS)} with EXPERT in {','.join(DEFAULT_SUPPORT)}, "
                           f"got {item!r}")
        out[k] = v
    return out


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "calibrate", help="fit score normalisation and thresholds to normal driving (scores, clips or a bag)",
        description="Fit each expert's score distribution on normal driving (paper Sec. 5.1): a Gaussian KDE\n"
                    "(Scott's rule; a point mass at 0 for nonnegative scores); write its mean, std and threshold\n"
                    "(the alpha-quantile) as a calibration JSON, the file the fusion takes. All input is taken as\n"
                    "normal driving. By default it describes the shipped pipeline: int and beh low-passed per clip\n"
                    "(order 2, the shipped cut-off and start) and normalised as their temporal novelty, exactly as\n"
                    "the fusion sees them. Reference columns (cv_box of xen evaluate's scores.csv) are skipped. Run it\n"
                    "once per camera + tracker, on minutes of driving, not seconds (docs/calibration.md).\n\n"
                    "examples:\n"
                    "  xen calibrate normal_scores.csv -o calibration.json\n"
                    "  xen calibrate --clips my_normal_drives/ -o calibration.json\n"
                    "  xen calibrate --bag normal_drive_bag -o calibration.json")
    p.add_argument("scores", nargs="?", help="scores CSV with columns clip,frame and any of ffp,str,int,beh")
    p.add_argument("--clips", help="folder of normal clips: NAME.mp4 (+ NAME.tracks.csv) or NAME/ with numbered "
                                   "images or one video (+ tracks.csv, meta.json {\"fps\": ..})")
    p.add_argument("--bag", action="append", help="bag of normal driving (repeatable): score topics, or camera + "
                                                  "tracks from 'xen bag from-video'")
    p.add_argument("-o", "--output", required=True, help="calibration JSON to write")
    p.add_argument("--experts", default="", help="experts to score for --clips / camera bags "
                                                  "(default: scene,interaction,behavior)")
    p.add_argument("--checkpoints", default=None, help="folder with scene.pt, interaction.pt, behavior.pt "
                                                        "(default: the shipped ones)")
    p.add_argument("--input-fps", type=float, default=None, help="frame rate of image folders without meta.json")
    p.add_argument("--tracks", choices=("auto", "given"), default="auto",
                   help="--clips: auto: a clip without tracks gets them from the track front-end (xen track), as "
                        "xen evaluate and xen demo do, cached in --tracks-cache; given: only the tracks found "
                        "with the clips")
    p.add_argument("--tracks-cache", default=None,
                   help="folder of the front-end tracks (default: OUTPUT without .json + '.tracks/')")
    p.add_argument("--alpha", type=float, default=DEFAULT_ALPHA, help="confidence level of the thresholds")
    p.add_argument("--model-rate-hz", type=float, default=MODEL_RATE_HZ, help="score rate in Hz (for the low-pass)")
    p.add_argument("--lowpass-start", choices=LOWPASS_STARTS, default=None,
                   help="initial state of the int/beh low-pass: zero (paper) or steady (first score held); "
                        "default: the shipped calibration's")
    p.add_argument("--cutoff-hz", type=float, default=None,
                   help=f"low-pass cut-off of int/beh in Hz (the paper's {LOWPASS_CUTOFF_HZ:g}); default: the shipped "
                        "calibration's")
    p.add_argument("--novelty", default="shipped",
                   help="columns normalised as their temporal novelty (docs/fusion.md): shipped (the registry's: "
                        "int,beh), none, or a list")
    p.add_argument("--support", default="",
                   help="override the KDE support per expert, e.g. 'str=real' (defaults: "
                        + ",".join(f"{k}={v}" for k, v in DEFAULT_SUPPORT.items()) + ")")
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    p.add_argument("--save-scores", default=None, help="also write the raw scores used as a scores CSV")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    from xen_core.cli.evaluate import add_scale_arguments

    add_scale_arguments(p, resume=False)
    p.set_defaults(func=run)


def _score_clips(clips, args: argparse.Namespace, auto_tracks: dict[str, float] | None = None) -> dict:
    """Raw scores of ``clips``, serially or on ``--workers``; ``auto_tracks``: ``{clip: model_rate_hz}`` whose front-end
    tracks the workers make before scoring them (:func:`_auto_tracks`)."""
    from xen_core.eval.recalibrate import score_normal_clips
    from xen_core.experts import parse_expert_names
    from xen_core.experts.offline import load_scorers

    if args.threads:
        import torch

        torch.set_num_threads(args.threads)
    names = [s.name for s in parse_expert_names(args.experts)]
    if args.workers:  # on Ray actors (docs/scale.md); a failed clip stops the calibration after the others
        from xen_core.cli.evaluate import score_dataset
        from xen_core.eval.recalibrate import normal_clip_experts

        run = score_dataset(clips, names, args, None, "score normal clips", normal_clip_experts(clips, names),
                            progress=not args.no_progress, auto_tracks=auto_tracks)
        if run.failed:
            raise XenError(f"{len(run.failed)} clip(s) failed, not calibrated: "
                           + "; ".join(f"{k}: {v}" for k, v in run.failed.items()))
        print(f"xen calibrate: scored {len(run.scored)} clip(s) on {len(run.nodes())} Ray node(s)"
              + (f", front-end tracks made for {len(run.tracks_made)}" if run.tracks_made else ""))
        return run.scores
    scorers = load_scorers(names, args.checkpoints)
    return score_normal_clips(clips, scorers, args.model_rate_hz, progress=not args.no_progress)


def _auto_tracks(clips: list, args: argparse.Namespace) -> dict[str, float]:
    """``--tracks auto``: front-end tracks for the clips without tracks, when a box expert is scored.

    Serially they are made here; with ``--workers`` each clip's are made on the worker that scores it.

    Returns:
        ``{clip: model_rate_hz}`` of the clips whose tracks the workers are to make (empty without ``--workers``).
    """
    from xen_core.experts import parse_expert_names

    if getattr(args, "tracks", "auto") != "auto":
        return {}
    if not any("boxes" in s.inputs for s in parse_expert_names(args.experts)):
        return {}
    from xen_core.eval.datasets import add_auto_tracks, defer_auto_tracks

    out = Path(args.output)
    cache = Path(args.tracks_cache) if getattr(args, "tracks_cache", None) else out.with_name(out.stem + ".tracks")

    def say(message: str) -> None:
        print(f"xen calibrate: {message}")

    if getattr(args, "workers", None):
        return defer_auto_tracks(clips, cache, model_rate_hz=args.model_rate_hz, say=say)
    add_auto_tracks(clips, cache, model_rate_hz=args.model_rate_hz, say=say)
    return {}


def read_bags(bags: list[str], args: argparse.Namespace) -> dict:
    """``{clip: ClipScores}`` of each bag (its recorded expert scores, or its camera scored here) by the
    registered bag reader.

    Raises:
        XenError: No bag reader is registered (``xen_core.cli`` run without ``xen_ros``).
    """
    if not _BAG_READER:
        raise XenError("--bag needs xen_ros (run the 'xen' command, not python -m xen_core.cli)")
    return _BAG_READER[0](bags, lambda clips: _score_clips(clips, args), progress=not args.no_progress)


def shipped_lowpass() -> tuple[float, str]:
    """``(cut-off Hz, start)`` of the shipped calibration of the low-passed experts (the paper's 0.2 Hz from a zero
    state when none is shipped)."""
    from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint
    from xen_core.experts import REGISTRY

    for s in REGISTRY.values():
        if s.lowpass and s.checkpoint and (WEIGHTS_DIR / s.checkpoint).is_file():
            cal = load_checkpoint(WEIGHTS_DIR / s.checkpoint, s.name).calibration
            return cal.cutoff_hz, cal.lowpass_start
    return LOWPASS_CUTOFF_HZ, "zero"


def run(args: argparse.Namespace) -> int:
    from xen_core.experts import CALIBRATED_COLUMNS, LOWPASS_COLUMNS, NOVELTY_COLUMNS, SCORE_COLUMNS
    from xen_core.scores.calibration import calibrate_clips, fraction_above
    from xen_core.scores.io import read_scores_csv

    given = [x for x in ("scores", "clips", "bag") if getattr(args, x)]
    if len(given) != 1:
        raise XenError("give exactly one input: a SCORES_CSV, --clips DIR or --bag BAG "
                       f"(got {', '.join(given) or 'none'})")
    support = parse_support(args.support)
    clips: dict[str, Any]
    if args.scores:
        clips = read_scores_csv(args.scores, any_of=SCORE_COLUMNS)
    elif args.clips:
        from xen_core.eval.recalibrate import normal_clips

        found = normal_clips(args.clips, args.input_fps)
        clips = _score_clips(found, args, _auto_tracks(found, args))
    else:
        clips = read_bags(args.bag, args)
    if args.save_scores:
        from xen_core.scores.io import write_scores_csv

        cols = [c for c in SCORE_COLUMNS if any(c in v.columns for v in clips.values())]
        write_scores_csv(args.save_scores, clips, cols)
    present = [c for c in SCORE_COLUMNS if any(c in v.columns for v in clips.values())]
    skipped = [c for c in present if c not in CALIBRATED_COLUMNS]
    if skipped:
        print(f"xen calibrate: skipping {','.join(skipped)} (a trivial reference of the evaluation report: "
              "no calibration)")
    columns = [c for c in present if c in CALIBRATED_COLUMNS]
    if not columns:
        raise XenError(f"no calibrated score column in the input; expected any of {','.join(CALIBRATED_COLUMNS)}")
    cutoff_hz, start = shipped_lowpass()
    novelty = NOVELTY_COLUMNS if args.novelty == "shipped" else (
        () if args.novelty == "none" else tuple(c.strip() for c in args.novelty.split(",") if c.strip()))
    bad = [c for c in novelty if c not in CALIBRATED_COLUMNS]
    if bad:
        raise XenError(f"--novelty: unknown column(s) {','.join(bad)}; expected shipped, none or any of "
                       f"{','.join(CALIBRATED_COLUMNS)}")
    if args.cutoff_hz is not None and not 0 < args.cutoff_hz < args.model_rate_hz / 2:
        raise XenError(f"--cutoff-hz must be in (0, {args.model_rate_hz / 2:g}) Hz (below Nyquist at --model-rate-hz "
                       f"{args.model_rate_hz:g}), got {args.cutoff_hz:g}")
    cal = calibrate_clips(clips, alpha=args.alpha, model_rate_hz=args.model_rate_hz,
                          support={**DEFAULT_SUPPORT, **support}, columns=columns,
                          cutoff_hz=args.cutoff_hz if args.cutoff_hz is not None else cutoff_hz,
                          start=args.lowpass_start or start, lowpass=LOWPASS_COLUMNS, novelty=novelty)
    cal.save(args.output)
    frac = fraction_above(clips, cal)
    print(json.dumps({k: {"mean": round(v.mean, 6), "std": round(v.std, 6), "threshold": round(v.threshold, 6),
                          "support": v.support, "n": v.n, "p_zero": None if v.p_zero is None else round(v.p_zero, 4),
                          "frames_above_threshold": round(frac[k], 4)} for k, v in cal.columns.items()}, indent=1))
    print(f"wrote {args.output} ({len(clips)} clip(s), low-pass {cal.cutoff_hz:g} Hz from a {cal.lowpass_start} "
          f"start, novelty {','.join(cal.novelty_columns) or 'none'})")
    return 0
