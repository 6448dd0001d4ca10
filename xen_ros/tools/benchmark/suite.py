"""The whole ``xen bench`` run: the quiet-machine check, then per scene profile the offline timings and every
graph row, and the results files (``<stamp>.json``, ``.md``, ``.png``)."""
from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path
from typing import Any

from xen_ros.tools.benchmark.driver import graph_run
from xen_ros.tools.benchmark.inputs import demo_frames, paper_scene_checkpoint, params_for
from xen_ros.tools.benchmark.offline import offline_throughput
from xen_ros.tools.benchmark.report import markdown, plot_latency
from xen_ros.tools.benchmark.system import check_load, load_average, machine


def run_bench(profiles=("edge", "paper"), rates=(10.0, 30.0), duration: float = 20.0,
              out_dir: Path = Path("bench/results"), run_profiles=("edge2",), tracker_rates=(10.0,),
              periods: dict[str, int] | None = None, allow_load: bool = False,
              offline: bool = True) -> dict[str, Any]:
    """The whole bench (:mod:`xen_ros.tools.benchmark`).

    Args:
        profiles: Scene profiles (``edge``, ``paper``).
        rates: Input rates of the graph with boxes (Hz).
        duration: Seconds of live input per row.
        out_dir: Results folder.
        run_profiles: ``xen run --profile`` values to measure (``none``: the params file as it is).
        tracker_rates: Input rates of the graph with the tracker node, video only (empty: none).
        periods: ``{expert: period}`` on the expert nodes (default: the registry's).
        allow_load: Measure on a loaded machine (a loud warning in the results) instead of refusing.
        offline: Also time every scorer offline.
    """
    from xen_core.cli.info import collect
    from xen_ros.tools.install import ros_env

    load = check_load(allow_load)
    env = ros_env()
    os.environ.update({k: v for k, v in env.items() if k.startswith(("ROS_", "FASTRTPS"))})
    work = Path(tempfile.mkdtemp(prefix="xen-bench-"))
    frames, boxes = demo_frames()
    report: dict[str, Any] = {"machine": machine(), "time": time.strftime("%Y-%m-%d %H:%M:%S"),
                              "load_start": load, "models": collect(), "profiles": {},
                              "periods": dict(periods or {})}
    for prof in profiles:
        ckpt = paper_scene_checkpoint(work / "scene-paper.pt") if prof == "paper" else None
        entry: dict[str, Any] = {"offline": offline_throughput(ckpt, frames, boxes) if offline else {}, "graph": []}
        params = params_for(ckpt, work, periods)
        for rp in run_profiles:
            rp = None if rp in ("", "none") else rp
            for single in (False, True):
                mode = "single process" if single else "one process per node"
                for tracker, rs in ((False, rates), (True, tracker_rates)):
                    for r in rs:
                        print(f"[xen bench] {prof}: graph ({mode}, profile {rp or 'none'}"
                              f"{', tracker, video only' if tracker else ''}) at {r:g} Hz for {duration:g} s",
                              flush=True)
                        entry["graph"].append(graph_run(params, r, duration, frames, boxes, env, single=single,
                                                        run_profile=rp, tracker=tracker))
        report["profiles"][prof] = entry
    report["load_end"] = load_average()
    out_dir.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    (out_dir / f"{stamp}.json").write_text(json.dumps(report, indent=2) + "\n")
    md = markdown(report)
    (out_dir / f"{stamp}.md").write_text(md)
    report["files"] = [str(out_dir / f"{stamp}.json"), str(out_dir / f"{stamp}.md")]
    if plot_latency(report, out_dir / f"{stamp}.png"):
        report["files"].append(str(out_dir / f"{stamp}.png"))
    return report

