"""``xen fuse``: Kalman fusion of per-frame expert scores (paper Sec. 5)."""
from __future__ import annotations

import argparse

from xen_core.experts import ALARM_COLUMNS, FUSED_COLUMNS, SCORE_COLUMNS
from xen_core.cli.defaults import FUSION_START_MODES as START_MODES


DESCRIPTION = """\
Low-pass int/beh (the calibration's cut-off: 0.2 Hz shipped, as in the paper), normalise every expert
with the calibration, and fuse them with the Kalman filter of paper Sec. 5.2, clip by clip. Writes
clip,frame,score,threshold,alarm,x_<expert>... (alarm = score > threshold).
Empty cells (an expert not ready, or nothing to score) are not observed: that component's
update is skipped.

example:
  xen fuse scores.csv --calibration calibration.json --columns SIB -o fused.csv"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(sub, "fuse", help="fuse expert scores into the final anomaly score", description=DESCRIPTION)
    p.add_argument("scores", help="scores CSV with columns clip,frame and any of ffp,str,int,beh")
    p.add_argument("--calibration", required=True, help="calibration JSON (xen calibrate / xen calibration show)")
    p.add_argument("--columns", default=None,
                   help="score columns to fuse: a list like ffp,str,int or a variant S, SI, SIB "
                        "(default: those of the shipped alarm, int,beh, that the CSV has, as the fusion node; "
                        "else every expert column in it)")
    p.add_argument("--start", choices=START_MODES, default="immediate",
                   help="'all': initialise until every expert has scored (Table 2); 'immediate': filter from the first "
                        "score (the paper's starred variants; the fusion node's default)")
    from xen_core.fusion.operating_point import OPTION_HELP

    p.add_argument("--operating-point", default="shipped", metavar="PATH|shipped|paper", help=OPTION_HELP)
    p.add_argument("-o", "--output", required=True, help="fused CSV to write")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from xen_core.fusion.kalman import XenFusion, fuse_clip, parse_columns
    from xen_core.scores.calibration import Calibration
    from xen_core.scores.io import read_scores_csv, write_scores_csv

    cal = Calibration.load(args.calibration, known=SCORE_COLUMNS)
    columns = parse_columns(args.columns) if args.columns else None
    clips = read_scores_csv(args.scores, columns)
    if columns is None:  # the shipped alarm's columns that the file has (the fusion node's default), else all
        present = [e for e in FUSED_COLUMNS if any(e in c.columns for c in clips.values())]
        columns = tuple(e for e in ALARM_COLUMNS if e in present) or tuple(present)
    from xen_core.fusion.operating_point import from_option

    op = from_option(args.operating_point)
    tau, why = op.threshold_for(columns, args.start, cal) if op else (None, "paper rule asked for")
    fusion = XenFusion(cal, columns, args.start, tau)
    out = {name: fuse_clip(fusion, clip) for name, clip in clips.items()}
    write_scores_csv(args.output, out)
    n = sum(len(c) for c in out.values())
    alarms = sum(int(c.columns["alarm"].sum()) for c in out.values())
    print(f"fused {','.join(columns)} ({args.start}) over {len(out)} clip(s), {n} frames, "
          f"tau={fusion.threshold:.4f} ({'operating point' if tau is not None else 'paper Sec. 5.2: ' + why}), "
          f"{alarms} alarm frame(s); wrote {args.output}")
    return 0
