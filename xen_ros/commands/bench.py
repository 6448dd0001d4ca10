"""``xen bench``: speed of the experts and of the graph on this machine (see xen_ros.tools.benchmark)."""
from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "bench", help="measure per-node compute, end-to-end latency, drops, CPU and memory",
        description="Measure, for the edge and paper scene profiles: offline scoring throughput per expert; the\n"
                    "four-node graph fed live at 10 Hz and 30 Hz (640x480): end-to-end latency image stamp ->\n"
                    "/anomaly_score (p50/p99), frames dropped, per-node compute p50/p99, CPU % and peak RSS; and the\n"
                    "models' parameters and FLOPs next to the paper's Table 7; the graph with the tracker node\n"
                    "fed video only. Every row names the runtime, threads and period of each expert and the xen run\n"
                    "profile. Refuses to start when the 1-minute load average is above 1.5 per core (--allow-load:\n"
                    "measure anyway, with a warning at the top of the results). Writes\n"
                    "bench/results/<stamp>.json/.md.\n\n"
                    "examples:\n  xen bench --duration 20\n"
                    "  xen bench --profiles edge --rates 10 --run-profiles none,edge2 --periods scene=2")
    p.add_argument("--profiles", default="edge,paper", help="scene profiles to measure")
    p.add_argument("--rates", default="10,30", help="input rates in Hz")
    p.add_argument("--duration", type=float, default=20.0, help="seconds of live input per rate")
    p.add_argument("--run-profiles", default="edge2",
                   help="xen run --profile values to measure, comma-separated; none = the params as shipped")
    p.add_argument("--tracker-rates", default="10",
                   help="input rates (Hz) of the graph with the tracker node, video only; empty: no such rows")
    p.add_argument("--periods", default="",
                   help="expert periods for the graph, e.g. scene=2 (model-rate frames per score; default: the "
                        "registry's)")
    p.add_argument("--allow-load", action="store_true",
                   help="measure on a loaded machine (load average above 1.5 per core) with a loud warning in "
                        "the results, instead of refusing")
    p.add_argument("--no-offline", action="store_true", help="skip the offline per-scorer timings")
    p.add_argument("-o", "--output", default="bench/results", help="results folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from xen_ros.tools.benchmark import run_bench

    from xen_core.errors import XenError
    from xen_core.experts import get

    periods = {}
    for item in (x.strip() for x in args.periods.split(",") if x.strip()):
        name, _, k = item.partition("=")
        try:
            periods[get(name.strip()).name] = int(k)
        except ValueError:
            raise XenError(f"--periods: {item!r} is not NAME=K with an integer K >= 1") from None
        if periods[name.strip()] < 1:
            raise XenError(f"--periods: {item!r}: K must be >= 1")
    rep = run_bench([p.strip() for p in args.profiles.split(",") if p.strip()],
                    [float(r) for r in args.rates.split(",") if r.strip()], args.duration, Path(args.output),
                    run_profiles=[p.strip() for p in args.run_profiles.split(",") if p.strip()] or ["none"],
                    tracker_rates=[float(r) for r in args.tracker_rates.split(",") if r.strip()],
                    periods=periods, allow_load=args.allow_load, offline=not args.no_offline)
    print(Path(rep["files"][1]).read_text())
    print("wrote " + ", ".join(rep["files"]))
    return 0
