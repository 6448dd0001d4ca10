"""Start-up time of the ``xen`` CLI: ``--help`` of the top level and of the bag / run commands, and the
time until ``xen bag record`` is recording.

Each command is run as a fresh process (``python -m xen_ros.cli ...``, as the ``xen`` script does),
``--repeat`` times, interleaved with a bare ``python -c pass`` as the reference of this (loaded)
machine; the table gives the median and p90 wall times and the ratio to the bare interpreter.
With ``--compare TREE`` (e.g. ``/work/main``) the same commands also run from another source
tree in the same session, so that before/after is a ratio measured under the same load.
Also lists which heavy modules building the parser imports (should be none). "bag record: ready"
(spawn to the "recording" line) is timed for this tree only: the recorder of another tree may print
nothing until a publisher appears.

    python bench/bench_cli.py                         # this tree, 7 repeats
    python bench/bench_cli.py --compare /work/main --repeat 5

Writes ``bench/results/cli-<time>.json`` and ``.md``.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("torch", "scipy", "numpy", "matplotlib", "cv2", "rclpy", "rosbags", "filterpy", "yaml", "tqdm")
COMMANDS = {
    "xen --help": ["--help"],
    "xen bag --help": ["bag", "--help"],
    "xen bag play --help": ["bag", "play", "--help"],
    "xen run --help": ["run", "--help"],
    "xen fuse --help": ["fuse", "--help"],
}
PARSER_PROBE = ("import sys, xen_ros.cli as c; c.core_cli.build_parser([c.register]); "
                f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))")


def env_for(tree: Path, tmp: Path) -> dict[str, str]:
    """The child environment; children run in ``tmp`` so that the working directory (first on
    ``sys.path``) cannot shadow ``tree``."""
    env = dict(os.environ)
    env.update(PYTHONPATH=str(tree), OMP_NUM_THREADS="1", PYTHONUNBUFFERED="1",
               ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=env.get("ROS_DOMAIN_ID", "28"),
               ROS_LOG_DIR=str(tmp / "roslog"))
    return env


def wall(cmd: list[str], env: dict[str, str], cwd: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds user + system) of one run; CPU time hardly depends on the machine's load."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, ru = os.wait4(p.pid, 0)
    dt = time.perf_counter() - t
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode:
        raise RuntimeError(f"{' '.join(cmd)} exited with {p.returncode}")
    return dt, ru.ru_utime + ru.ru_stime


def record_ready(env: dict[str, str], tmp: Path, k: int) -> float:
    """Seconds from spawning ``xen bag record`` until its "recording" line (then SIGINT)."""
    out = tmp / f"rec{k}"
    t = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "bag", "record", "-o", str(out), "/bench_none"],
                         env=env, cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        if "recording" in line:
            break
    dt = time.perf_counter() - t
    p.send_signal(signal.SIGINT)
    try:
        p.wait(60)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    return dt


def stats(xs: list[float]) -> dict[str, float]:
    xs = sorted(xs)
    return {"median_s": statistics.median(xs), "p90_s": xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))],
            "n": len(xs)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7, help="runs per command")
    ap.add_argument("--compare", type=Path, default=None, help="another source tree to time in the same run")
    ap.add_argument("--no-record", action="store_true", help="skip the 'bag record ready' row")
    ap.add_argument("-o", "--output", type=Path, default=REPO / "bench" / "results", help="results folder")
    a = ap.parse_args()
    trees = {"this": REPO} | ({"compare": a.compare.resolve()} if a.compare else {})
    tmp = Path(tempfile.mkdtemp(prefix="xen-bench-cli-"))
    times: dict[str, dict[str, list[float]]] = {t: {n: [] for n in COMMANDS} for t in trees}
    cpu: dict[str, dict[str, list[float]]] = {t: {n: [] for n in COMMANDS} for t in trees}
    if not a.no_record:  # this tree only: another tree's recorder may say nothing until a publisher appears
        times["this"]["xen bag record: ready"] = []
    base: list[float] = []
    base_cpu: list[float] = []
    heavy = {}
    for t, tree in trees.items():
        r = subprocess.run([sys.executable, "-c", PARSER_PROBE], env=env_for(tree, tmp), cwd=tmp,
                           capture_output=True, text=True)
        heavy[t] = r.stdout.strip() if r.returncode == 0 else f"(probe failed: {r.stderr.strip()[-200:]})"
    for k in range(a.repeat):  # interleaved, so that load changes hit every row alike
        w, c = wall([sys.executable, "-c", "pass"], env_for(REPO, tmp), tmp)
        base.append(w)
        base_cpu.append(c)
        for t, tree in trees.items():
            env = env_for(tree, tmp)
            for name, args in COMMANDS.items():
                w, c = wall([sys.executable, "-m", "xen_ros.cli", *args], env, tmp)
                times[t][name].append(w)
                cpu[t][name].append(c)
            if not a.no_record and t == "this":
                times[t]["xen bag record: ready"].append(record_ready(env, tmp, len(base)))
        print(f"round {k + 1}/{a.repeat} done", file=sys.stderr, flush=True)
    b = stats(base)
    rows = []
    for name in times["this"]:
        row = {"command": name}
        for t in trees:
            if name not in times[t]:
                continue
            s = stats(times[t][name])
            row[t] = {**s, "vs_bare_python": s["median_s"] / b["median_s"]}
            if cpu[t].get(name):
                row[t]["cpu_median_s"] = statistics.median(cpu[t][name])
        if "compare" in row:
            row["speedup_vs_compare"] = row["compare"]["median_s"] / row["this"]["median_s"]
        rows.append(row)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    a.output.mkdir(parents=True, exist_ok=True)
    res = {"bench": "cli", "time": stamp, "python": sys.version.split()[0], "executable": sys.executable,
           "trees": {t: str(p) for t, p in trees.items()},
           "bare_python": {**b, "cpu_median_s": statistics.median(base_cpu)}, "heavy_modules_at_parse": heavy,
           "rows": rows, "cpu_count": os.cpu_count(), "loadavg": os.getloadavg()}
    (a.output / f"cli-{stamp}.json").write_text(json.dumps(res, indent=1))
    head = "| command | this tree wall median (p90) s | x bare python | CPU s |"
    sep = "|---|---|---|---|"
    if "compare" in trees:
        head += " compare tree wall median (p90) s | x bare python | CPU s | wall speed-up |"
        sep += "---|---|---|---|"
    lines = [f"# xen CLI start-up ({stamp})", "",
             f"Bare `python -c pass` (with the ROS wheels' re-exec): median {b['median_s']:.3f} s, "
             f"p90 {b['p90_s']:.3f} s, CPU {statistics.median(base_cpu):.3f} s, {a.repeat} runs; load average {os.getloadavg()[0]:.1f} "
             f"on {os.cpu_count()} cores.", "",
             "Heavy modules imported by building the parser: "
             + "; ".join(f"{t}: {heavy[t] or 'none'}" for t in trees), "", head, sep]
    for row in rows:
        s = row["this"]
        cs = f"{s['cpu_median_s']:.3f}" if "cpu_median_s" in s else "-"
        line = f"| `{row['command']}` | {s['median_s']:.3f} ({s['p90_s']:.3f}) | {s['vs_bare_python']:.2f} | {cs} |"
        if "compare" in row:
            c = row["compare"]
            line += (f" {c['median_s']:.3f} ({c['p90_s']:.3f}) | {c['vs_bare_python']:.2f} | {c['cpu_median_s']:.3f} |"
                     f" {row['speedup_vs_compare']:.1f}x |")
        elif "compare" in trees:
            line += " - | - | - | - |"
        lines.append(line)
    md = "\n".join(lines) + "\n"
    (a.output / f"cli-{stamp}.md").write_text(md)
    print(md)
    print(f"wrote {a.output / f'cli-{stamp}.json'} and .md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
