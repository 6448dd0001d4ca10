"""``xen classify``: ego / non-ego decision per clip from the fused Kalman states (paper Sec. 6.7)."""
from __future__ import annotations

import argparse
import json



def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "classify", help="ego / non-ego anomaly type per clip from fused states",
        description="For each clip, take the mean of the top 10% of each Kalman state and decide\n"
                    "'ego' when m_ffp + m_str > m_int + m_beh, else 'non-ego' (eq. classifier-decision).\n"
                    "Needs a fused CSV of all four experts (xen fuse --columns SIB).\n\n"
                    "example:\n  xen classify fused.csv [--labels labels.csv]")
    p.add_argument("fused", help="fused CSV with x_ffp,x_str,x_int,x_beh columns")
    p.add_argument("--labels", help="labels CSV with an ego (or DoTA category) column: adds a confusion matrix")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from xen_core.eval.classify import STATE_COLUMNS, classify_clip
    from xen_core.eval.metrics import is_ego
    from xen_core.scores.io import read_labels_csv, read_scores_csv

    clips = read_scores_csv(args.fused, list(STATE_COLUMNS))
    result = {name: classify_clip(c.columns) for name, c in clips.items()}
    confusion = None
    if args.labels:
        labels = read_labels_csv(args.labels)
        confusion = {"ego": {"ego": 0, "non-ego": 0}, "non-ego": {"ego": 0, "non-ego": 0}}
        for name, r in result.items():
            lab = labels.get(name)
            truth = None if lab is None else (lab.ego if lab.ego is not None else is_ego(lab.category))
            if truth is not None:
                r["actual"] = "ego" if truth else "non-ego"
                confusion[r["actual"]][r["class"]] += 1
    if args.json:
        print(json.dumps({"clips": result, "confusion": confusion}, indent=2))
        return 0
    print(f"{'clip':<24} {'m_ffp':>8} {'m_str':>8} {'m_int':>8} {'m_beh':>8}  class")
    for name, r in result.items():
        extra = f"  (actual {r['actual']})" if "actual" in r else ""
        print(f"{name:<24} {r['m_ffp']:8.3f} {r['m_str']:8.3f} {r['m_int']:8.3f} {r['m_beh']:8.3f}  {r['class']}{extra}")
    if confusion:
        print("confusion (rows actual, columns predicted):")
        for actual, row in confusion.items():
            print(f"  {actual:<8} ego={row['ego']} non-ego={row['non-ego']}")
    return 0
