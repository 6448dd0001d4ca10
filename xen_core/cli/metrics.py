"""``xen metrics``: frame-level AUC and F1 under the realistic protocol (paper Sec. 6.1)."""
from __future__ import annotations

import argparse
import json

from xen_core.cli.defaults import METRIC_PROTOCOLS as PROTOCOLS
from xen_core.errors import XenError


DESCRIPTION = """\
Concatenate every clip and compute frame-level AUC and F1. The default 'realistic'
protocol uses the scores as they are; 'minmax' first min-max normalises each clip, as older
papers did (optimistic, impossible online). F1 uses score > threshold, with the threshold
from --threshold, else the fused CSV's threshold column, else the best-F1 cut.

example:
  xen metrics fused.csv --labels labels.csv"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(sub, "metrics", help="AUC and F1 of fused or expert scores against labels",
                    description=DESCRIPTION)
    p.add_argument("scores", help="fused CSV (xen fuse) or scores CSV (xen score)")
    p.add_argument("--labels", required=True, help="labels CSV: clip,frame,label[,category][,ego]")
    p.add_argument("--column", default="score", help="score column to evaluate (score, ffp, str, int or beh)")
    p.add_argument("--protocol", choices=PROTOCOLS, default="realistic", help="evaluation protocol")
    p.add_argument("--threshold", type=float, default=None, help="alarm threshold for F1")
    p.add_argument("--fill", type=float, default=None,
                   help="value for empty score cells (default: the column's lowest score, i.e. 'normal')")
    p.add_argument("-o", "--output", help="also write the JSON here")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from xen_core.eval.metrics import evaluate
    from xen_core.scores.io import read_labels_csv, read_scores_csv

    scores = read_scores_csv(args.scores, [args.column])
    threshold = args.threshold
    if threshold is None and args.protocol == "realistic":
        try:
            th = read_scores_csv(args.scores, ["threshold"])
        except XenError:
            th = None
        if th:
            values = np.concatenate([c.columns["threshold"] for c in th.values()])
            values = values[np.isfinite(values)]
            if len(values):
                threshold = float(values[0])
    result = evaluate(scores, read_labels_csv(args.labels), args.column, args.protocol, threshold, args.fill)
    text = json.dumps(result, indent=2)
    print(text)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text + "\n")
    return 0
