"""``xen calibrate``: fit the KDE normalisation and thresholds to normal-data scores."""
from __future__ import annotations

import argparse
import json

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import DEFAULT_ALPHA, DEFAULT_SUPPORT, SUPPORTS, calibrate_clips
from xen_core.errors import XenError
from xen_core.scores.io import read_scores_csv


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
    from xen_core.cli import HelpFormatter

    p = sub.add_parser(
        "calibrate", help="fit score normalisation and thresholds to normal-data scores",
        formatter_class=HelpFormatter,
        description="Fit a Gaussian KDE (Scott's rule) to each expert's scores on normal data and write its\n"
                    "mean, std and threshold (the upper alpha-quantile) as calibration.json (paper Sec. 5.1).\n"
                    "All rows are taken as normal data. int and beh are low-passed per clip first (0.2 Hz,\n"
                    "order 2), exactly as the fusion sees them.\n\n"
                    "example:\n  xen calibrate normal_scores.csv -o calibration.json")
    p.add_argument("scores", help="scores CSV with columns clip,frame and any of ffp,str,int,beh")
    p.add_argument("-o", "--output", required=True, help="calibration JSON to write")
    p.add_argument("--alpha", type=float, default=DEFAULT_ALPHA, help="confidence level of the thresholds")
    p.add_argument("--fps", type=float, default=MODEL_RATE_HZ, help="score rate in Hz (for the low-pass)")
    p.add_argument("--support", default="",
                   help="override the KDE support per expert, e.g. 'str=real' (defaults: "
                        + ",".join(f"{k}={v}" for k, v in DEFAULT_SUPPORT.items()) + ")")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    clips = read_scores_csv(args.scores)
    cal = calibrate_clips(clips, alpha=args.alpha, fs=args.fps, support=parse_support(args.support))
    cal.save(args.output)
    print(json.dumps({k: {"mean": round(v.mean, 6), "std": round(v.std, 6), "threshold": round(v.threshold, 6),
                          "support": v.support, "n": v.n} for k, v in cal.experts.items()}, indent=1))
    print(f"wrote {args.output}")
    return 0
