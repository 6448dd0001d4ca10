"""``xen bench``: speed of the experts and of the graph on this machine (see xen_ros.tools.benchmark)."""
from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import HelpFormatter

    p = sub.add_parser(
        "bench", help="measure per-node compute, end-to-end latency, drops, CPU and memory",
        formatter_class=HelpFormatter,
        description="Measure, for the edge and paper scene profiles: offline scoring throughput per expert; the\n"
                    "four-node graph fed live at 10 Hz and 30 Hz (640x480): end-to-end latency image stamp ->\n"
                    "/anomaly_score (p50/p99), frames dropped, per-node compute p50/p99, CPU % and peak RSS; and the\n"
                    "models' parameters and FLOPs next to the paper's Table 7. Writes bench/results/<stamp>.json/.md.\n\n"
                    "example:\n  xen bench --duration 20")
    p.add_argument("--profiles", default="edge,paper", help="scene profiles to measure")
    p.add_argument("--rates", default="10,30", help="input rates in Hz")
    p.add_argument("--duration", type=float, default=20.0, help="seconds of live input per rate")
    p.add_argument("-o", "--output", default="bench/results", help="results folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from xen_ros.tools.benchmark import run_bench

    rep = run_bench([p.strip() for p in args.profiles.split(",") if p.strip()],
                    [float(r) for r in args.rates.split(",") if r.strip()], args.duration, Path(args.output))
    print(Path(rep["files"][1]).read_text())
    print("wrote " + ", ".join(rep["files"]))
    return 0
