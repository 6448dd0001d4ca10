"""Single-process graph rows of ``xen bench`` on N executor threads, in turn, optionally beside a busy neighbour.

Each row is ``xen_ros.tools.benchmark.graph_run`` (``xen run --single-process --profile edge2
--executor-threads N``, fed live 640x480 at 10 Hz); ``--duty D`` runs a busy loop at D of one core beside it (a
slow phase of a shared machine, made on purpose). Prints, per row, fused frames, the share fresh from every expert,
the columns not fresh after the warm-up and the e2e p50 / p99. Asserts nothing (``docs/runtime.md``, "three
executor threads with the tracker").

    python bench/bench_executor.py --input tracker --threads 2,3,2,3
    python bench/bench_executor.py --input boxes --threads 2,3 --duty 0.6
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

BUSY = """
import time
d = {duty}
while True:
    t = time.perf_counter()
    while time.perf_counter() - t < 0.02 * d:
        pass
    time.sleep(0.02 * (1 - d))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--input", choices=["tracker", "boxes"], default="tracker",
                    help="video only through the tracker node, or video + boxes")
    ap.add_argument("--threads", default="2,3,2,3", help="executor threads of each row, in turn")
    ap.add_argument("--duty", type=float, default=0.0, help="a busy loop at this share of one core beside the graph")
    ap.add_argument("--duration", type=float, default=30.0, help="seconds of live input per row")
    args = ap.parse_args()
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    os.environ.setdefault("ROS_DOMAIN_ID", "73")
    from xen_ros.tools import benchmark as B
    from xen_ros.tools.install import ros_env

    env = ros_env()
    os.environ.update({k: v for k, v in env.items() if k.startswith(("ROS_", "FASTRTPS"))})
    frames, boxes = B.demo_frames()
    params = B.params_for(None, Path(tempfile.mkdtemp(prefix="xen-bench-executor-")))
    busy = subprocess.Popen([sys.executable, "-c", BUSY.format(duty=args.duty)]) if args.duty > 0 else None
    print(f"load {' '.join(f'{x:.2f}' for x in os.getloadavg())}; input {args.input}; busy loop {args.duty:g}",
          flush=True)
    try:
        for n in (int(t) for t in args.threads.split(",")):
            r = B.graph_run(params, 10.0, args.duration, frames, boxes, env, single=True, run_profile="edge2",
                            tracker=args.input == "tracker", executor_threads=n)
            nf = {k: v for k, v in r["not_fresh_after_warmup"].items() if v}
            print(f"{n} executor threads: fused {r['fused']}/{r['expected_model_frames']}, fresh "
                  f"{100 * r['all_fresh_fraction']:.1f} %, not fresh after warm-up {nf or 'none'}, e2e p50/p99 "
                  f"{r['latency_p50_ms']:.0f}/{r['latency_p99_ms']:.0f} ms", flush=True)
    finally:
        if busy is not None:
            busy.kill()
    print(f"load {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
