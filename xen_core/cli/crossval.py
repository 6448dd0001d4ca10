"""``xen crossval``: camera-grouped cross-validation of stored scores (the generalisation benchmark)."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from xen_core.errors import XenError


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "crossval", help="camera-grouped cross-validation of scored clips (how the alarm does on a new camera)",
        description="Leave one camera out: fit the normalisation, the low-pass cut-off and every row's alarm\n"
                    "threshold (a false-alarm budget) on the other cameras' clips, score the held-out camera's\n"
                    "clips with them, and report detection, false alarms per hour and clip AUC with bootstrap\n"
                    "intervals, the references beside every row (docs/evaluation.md).\n\n"
                    "example:\n"
                    "  xen crossval --dataset out/camera/set --scores out/camera/scores.csv -o out/camera")
    p.add_argument("--dataset", required=True,
                   help="the clips folder (clips layout; each clip's meta.json names its 'camera')")
    p.add_argument("--scores", required=True, nargs="+",
                   help="scores CSV(s) of xen evaluate / xen score on those clips; columns of several files are joined")
    p.add_argument("--fps", type=float, default=None, help="frame rate of frame folders without meta.json (default 20)")
    add_crossval_arguments(p)
    p.add_argument("-o", "--output", required=True, help="report folder (crossval.md, crossval.json, detection plot)")
    p.set_defaults(func=run)


def add_crossval_arguments(p: argparse.ArgumentParser) -> None:
    """``--budget``, ``--cutoffs-hz``, ``--novelty``, ``--headline``, ``--boot`` (``xen crossval``,
    ``xen evaluate``)."""
    from xen_core.config import BUDGET_PER_HOUR, CUTOFFS_HZ

    p.add_argument("--budget", type=float, default=BUDGET_PER_HOUR,
                   help="false alarms per hour of normal driving that set every row's τ on the training folds")
    p.add_argument("--cutoffs-hz", default=",".join(f"{c:g}" for c in CUTOFFS_HZ),
                   help="candidate low-pass cut-offs of int/beh in Hz, chosen per fold on the training folds")
    p.add_argument("--novelty", default="shipped",
                   help="score columns normalised as their temporal novelty (the score minus the median of its "
                        "own last 2 s, ending 0.5 s ago: docs/fusion.md): shipped (the registry's), none, or a "
                        "list such as int,beh")
    p.add_argument("--headline", default=None,
                   help="the row the cut-off is chosen for and compared to (default: the shipped alarm's)")
    p.add_argument("--boot", type=int, default=2000, help="bootstrap resamples")


def config_from_args(args: argparse.Namespace):
    """The :class:`xen_core.eval.crossval.CVConfig` of the arguments of :func:`add_crossval_arguments`."""
    from xen_core.eval.crossval import CVConfig

    kw = {"select_on": args.headline} if args.headline else {}
    if args.novelty != "shipped":
        kw["novelty"] = () if args.novelty == "none" else tuple(c.strip() for c in args.novelty.split(",") if c.strip())
    return CVConfig(cutoffs_hz=parse_cutoffs(args.cutoffs_hz), budget_per_hour=args.budget, n_boot=args.boot, **kw)


def parse_cutoffs(text: str) -> tuple[float, ...]:
    """``"0.2,1"`` -> ``(0.2, 1.0)``, each > 0."""
    try:
        out = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise XenError(f"--cutoffs-hz takes numbers in Hz separated by commas, got {text!r}") from None
    if not out or any(c <= 0 for c in out):
        raise XenError(f"--cutoffs-hz must be positive frequencies, got {text!r}")
    return out


def run(args: argparse.Namespace) -> int:
    from xen_core.eval.datasets import load_clips
    from xen_core.scores.io import read_scores_csv

    clips = load_clips(args.dataset, args.fps)
    raw: dict = {}
    for path in args.scores:
        for c, s in read_scores_csv(path).items():
            if c in raw:
                if len(raw[c].frames) != len(s.frames) or (raw[c].frames != s.frames).any():
                    raise XenError(f"{path}: clip {c!r} has other frames than in {args.scores[0]}")
                raw[c].columns.update(s.columns)
            else:
                raw[c] = s
    config = config_from_args(args)
    write(Path(args.output), raw, clips, config, config.select_on)
    print((Path(args.output) / "crossval.md").read_text())
    return 0


def write(out: Path, raw: dict, clips: list, config, headline: str, map_fn=None) -> dict:
    """Cross-validate ``raw`` scores of ``clips`` (:class:`xen_core.eval.datasets.EvalClip`) and write
    ``crossval.json``, ``crossval.md`` and ``crossval_detection.png`` into ``out``."""
    from xen_core.eval.crossval import cross_validate
    from xen_core.eval.crossval_report import camera_dependence, crossval_markdown
    from xen_core.eval.events import detection_curve, plot_detection_curves
    from xen_core.scores.io import ClipScores

    by_name = {c.name: c for c in clips}
    missing = sorted(set(raw) - set(by_name))
    if missing:
        raise XenError(f"scores of clip(s) not in the dataset: {', '.join(missing[:5])}")
    raw = {c: raw[c] for c in by_name if c in raw}
    labels = {c: by_name[c].labels for c in raw}
    cameras = {c: by_name[c].camera for c in raw}
    fps = {c: by_name[c].fps for c in raw}
    sources = {c: by_name[c].source or by_name[c].camera for c in raw}
    result = cross_validate(raw, labels, cameras, fps, config, headline, map_fn=map_fn)
    dep = camera_dependence(result, sources, labels)
    result["camera_dependence"] = dep
    out.mkdir(parents=True, exist_ok=True)
    (out / "crossval.json").write_text(json.dumps(result, indent=1) + "\n")
    (out / "crossval.md").write_text(crossval_markdown(result, dependence=dep))
    import numpy as np

    margins = {n: {c: ClipScores(raw[c].frames, {"margin": np.array([np.nan if x is None else x for x in v])})
                   for c, v in m.items()} for n, m in result["margins"].items()}
    curves = {n: detection_curve(m, labels, "margin", fps) for n, m in margins.items()}
    points = {n: (r["false_alarms_per_hour"]["value"], r["detection_rate"]["value"])
              for n, r in result["rows"].items()}
    plot_detection_curves(out / "crossval_detection.png", curves, points,
                          "held-out cameras (leave one camera out)")
    return result
