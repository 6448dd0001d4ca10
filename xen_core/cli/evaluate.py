"""``xen evaluate``: the paper's tables (realistic protocol) on a DoTA folder or a folder of clips."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from xen_core.errors import XenError

def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import HelpFormatter

    p = sub.add_parser(
        "evaluate", help="score a data set with every expert, fuse each variant, write the report",
        formatter_class=HelpFormatter,
        description="Score every clip with the scene, interaction and behavior experts (at the model rate, as the\n"
                    "ROS nodes do), fuse each variant (S, SI, SIB) with each start mode, and write report.md and\n"
                    "report.json (paper Tables 2, 3 and 4: overall, ego / non-ego, per category; AUC and F1 under\n"
                    "the realistic protocol), scores.csv, and one PNG per clip.\n\n"
                    "formats:\n"
                    "  dota   ROOT/metadata_<split>.json, ROOT/<split>_split.txt, ROOT/frames/<clip>/images/%06d.jpg,\n"
                    "         optional ROOT/tracks/<clip>.csv from your own detector + tracker\n"
                    "  clips  ROOT/<clip>/ with frames or one video, optional tracks.csv, and labels.csv or\n"
                    "         meta.json {anomaly_start, anomaly_end (exclusive), fps, category}\n\n"
                    "examples:\n"
                    "  xen evaluate --dataset ../shared/data/dad --format clips -o out/eval-dad\n"
                    "  xen evaluate --dataset /data/DoTA --format dota --split val -o out/eval-dota")
    p.add_argument("--dataset", required=True, help="the data set folder")
    p.add_argument("--format", choices=("dota", "clips"), required=True, help="data set layout")
    p.add_argument("--split", default="val", help="DoTA split to evaluate")
    p.add_argument("--fps", type=float, default=None, help="frame rate of 'clips' frame folders (default 20, DAD)")
    p.add_argument("--checkpoints", default=None,
                   help="folder with the checkpoints named as in the expert registry (scene.pt, interaction.pt, ...; "
                        "missing ones: the shipped defaults)")
    p.add_argument("--variants", default="S,SI,SIB",
                   help="rows to report: Xen variants S, SI, SIB and any baselines conv_ae, anopred, fol, fol_ensemble")
    p.add_argument("--start", default="all,immediate", help="start modes to report (all, immediate)")
    p.add_argument("--limit", type=int, default=None, help="evaluate only the first N clips")
    p.add_argument("--tracks", choices=("auto", "given"), default="auto",
                   help="auto: a clip without tracks gets them from the track front-end (xen track), cached in "
                        "OUTPUT/tracks/; given: only the tracks found with the clips")
    p.add_argument("--operating-point", default="shipped", metavar="PATH|shipped|paper",
                   help="fused alarm thresholds: the shipped xen_core/weights/operating_point.json, a file of "
                        "scripts/fit_operating_point.py, or 'paper' (Sec. 5.2's mean of the normalised expert "
                        "thresholds); a file applies only to the variants, start mode and calibration it was fitted for")
    p.add_argument("-o", "--output", required=True, help="report folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from xen_core.scores.calibration import Calibration
    from xen_core.eval.datasets import load_clips, load_dota
    from xen_core.eval.evaluate import score_clip, write_report
    from xen_core.fusion.kalman import START_MODES

    from xen_core.experts import baselines as registry_baselines, fused_experts, references
    from xen_core.experts.offline import load_scorers
    from xen_core.fusion.kalman import VARIANTS

    rows = [v.strip() for v in args.variants.split(",") if v.strip()]
    variants = [v.upper() for v in rows if v.upper() in VARIANTS]
    base = [v.lower().replace("-", "_") for v in rows if v.upper() not in VARIANTS]
    baselines = [s.name for s in registry_baselines()]
    bad = [b for b in base if b not in baselines]
    if bad or not variants:
        raise XenError(f"--variants: unknown {','.join(bad) or '(no Xen variant)'}; give at least one of "
                       f"{','.join(VARIANTS)} and any of {','.join(baselines)}")
    starts = [s.strip() for s in args.start.split(",") if s.strip()]
    bad = [s for s in starts if s not in START_MODES]
    if bad or not starts:
        raise XenError(f"--start takes a list of {','.join(START_MODES)}, got {args.start!r}")
    if args.checkpoints is not None and not Path(args.checkpoints).is_dir():
        raise XenError(f"{args.checkpoints}: no such checkpoint folder")
    from xen_core.fusion.operating_point import OperatingPoint

    op = None if args.operating_point == "paper" else OperatingPoint.load(  # read before any scoring
        None if args.operating_point == "shipped" else args.operating_point)
    clips = load_dota(args.dataset, args.split) if args.format == "dota" else load_clips(args.dataset, args.fps)
    if args.limit:
        clips = clips[: args.limit]
    if args.tracks == "auto":
        from xen_core.eval.datasets import add_auto_tracks

        add_auto_tracks(clips, Path(args.output) / "tracks", say=lambda m: print(f"xen evaluate: {m}"))
    scorers = load_scorers([s.name for s in fused_experts()] + base + [s.name for s in references()],
                           args.checkpoints)
    cal = Calibration()
    for s in scorers.values():
        cal = cal.merged(s.calibration)
    raw, labels, n_frames = {}, {}, 0
    t0 = time.perf_counter()
    for clip in tqdm(clips, desc="evaluate", unit="clip"):
        raw[clip.name] = score_clip(clip, scorers)
        labels[clip.name] = clip.labels
        n_frames += len(raw[clip.name])
    dt = time.perf_counter() - t0
    report = write_report(Path(args.output), raw, labels, cal, variants, starts, operating_point=op,
                          title=f"xen evaluation: {Path(args.dataset).name} ({args.format})",
                          fps={c.name: c.fps for c in clips})
    report["timing"] = {"frames_scored": n_frames, "seconds": dt, "seconds_per_1000_frames": 1000 * dt / max(n_frames, 1)}
    import json

    (Path(args.output) / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    print((Path(args.output) / "report.md").read_text())
    print(f"scored {n_frames} frames of {len(clips)} clip(s) in {dt:.1f} s "
          f"({1000 * dt / max(n_frames, 1):.0f} s per 1000 frames); wrote {args.output}")
    return 0
