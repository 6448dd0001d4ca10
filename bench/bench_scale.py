"""Wall time of ``xen evaluate`` on the same clips: serial vs ``--workers N`` (Ray actors), and the reports equal.

The data set (a temporary ``clips``-format folder of links, nothing copied): the 4 DAD crash clips (evaluation
only) plus real normal clips from ``../shared/data/normal_driving`` and ``udacity`` (labels all normal; the two
frame-folder clips also as two halves: 15 clips), with
their tracks where the repository has them (``xen_core/data/tracks``; DAD's own ``tracks.csv``), scored with
``--tracks given``. The scores are only timed here (several normal clips are training clips of the scene expert);
the AUC of this report means nothing. Each command is one fresh process (``python -m xen_ros.cli evaluate``),
loading of the checkpoints and Ray's start-up included. Then ``report.json`` (without ``timing``) and
``scores.csv`` of the default serial run (one intra-op thread per core) and of the workers (one each) are
compared byte for byte; a third run, serial with one thread, and a fourth, the workers with the serial run's
thread budget each (oversubscribed), are timed and compared too; ``timing.phases_s`` says where the time went.
After an untimed warm-up, each configuration runs ``--repeat`` times, interleaved, and the fastest of each is
compared.

Takes the quiet lock (``/tmp/xen-quiet.lock``), waits (at most 3 min) for a 1-min load under 1.0, records the
load averages, and frees the lock at the end:

    python bench/bench_scale.py                 # serial vs --workers 2
    python bench/bench_scale.py --workers 2 --no-lock

Writes ``bench/results/scale-<time>.json`` and ``.md``.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))
LOCK = Path("/tmp/xen-quiet.lock")
#: (clip name, source under the shared data, fps, tracks: a repository file, or None)
NORMAL = [
    ("project_video_cut", "normal_driving/udacity_extra/project_video_cut_1280x720_25fps.mp4", 25.0,
     "xen_core/data/tracks/project_video_cut_1280x720_25fps.tracks.csv"),
    ("test_small1", "normal_driving/udacity_extra/test_small1_1280x720_25fps.mp4", 25.0,
     "xen_core/data/tracks/test_small1_1280x720_25fps.tracks.csv"),
    ("test_small2", "normal_driving/udacity_extra/test_small2_1280x720_25fps.mp4", 25.0,
     "xen_core/data/tracks/test_small2_1280x720_25fps.tracks.csv"),
    ("kitti_raw", "normal_driving/kitti_raw_2011_09_26_10fps", 10.0,
     "xen_core/data/tracks/kitti_raw_2011_09_26_10fps.tracks.csv"),
    ("camvid", "normal_driving/camvid_0016E5_15fps", 15.0, "xen_core/data/tracks/camvid_0016E5_15fps.tracks.csv"),
    ("road_highway", "normal_driving/road_highway_640x360_30fps.mp4", 30.0, None),
    ("night_rural", "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4", 30.0, None),
    ("solidWhiteRight", "udacity/solidWhiteRight.mp4", 25.0, "shared:udacity/solidWhiteRight.tracks.csv"),
    ("driving_highway", "normal_driving/driving_highway_640x360_24fps.mp4", 24.0,
     "xen_core/data/tracks/driving_highway_640x360_24fps.tracks.csv"),
]
#: Frame-folder clips also scored as two halves (clips of their own, without tracks), to reach 15 clips.
HALVES = ("kitti_raw", "camvid")


def make_dataset(root: Path) -> list[str]:
    """Links to the clips in ``root/<clip>/`` (clips format); returns the clip names."""
    names = []
    for d in sorted((DATA / "dad").iterdir()):
        if d.is_dir():
            (root / d.name).symlink_to(d, target_is_directory=True)
            names.append(d.name)
    for name, src, fps, tracks in NORMAL:
        s = DATA / src
        if s.is_dir():  # frame numbers as named
            frames = sorted(p for p in s.iterdir() if p.stem.isdigit())
            parts = ({f"{name}_half{k}": part for k, part in
                      enumerate((frames[: len(frames) // 2], frames[len(frames) // 2:]))} if name in HALVES
                     else {name: frames})
        else:  # a video's frames are numbered from 1
            import cv2

            parts = {name: [s]}
            n = int(cv2.VideoCapture(str(s)).get(cv2.CAP_PROP_FRAME_COUNT))
        for clip, part in parts.items():
            d = root / clip
            d.mkdir()
            for p in part:
                (d / p.name).symlink_to(p)
            if tracks:
                t = DATA / tracks[7:] if tracks.startswith("shared:") else REPO / tracks
                (d / "tracks.csv").symlink_to(t)
            (d / "meta.json").write_text(json.dumps({"fps": fps}))
            numbers = [int(p.stem) for p in part] if s.is_dir() else range(1, n + 1)
            (d / "labels.csv").write_text("clip,frame,label\n" + "".join(f"{clip},{f},0\n" for f in numbers))
            names.append(clip)
    return names


def compare(a: Path, b: Path) -> tuple[bool, bool]:
    """(report.json less timing equal, scores.csv bytes equal) of two report folders."""
    ra, rb = (json.loads((d / "report.json").read_text()) for d in (a, b))
    for r in (ra, rb):
        r.pop("timing")
    return ra == rb, (a / "scores.csv").read_bytes() == (b / "scores.csv").read_bytes()


def score_diff(a: Path, b: Path) -> dict[str, float]:
    """Largest |difference| per score column between the per-clip files of two runs."""
    import numpy as np

    sys.path.insert(0, str(REPO))
    from xen_core.eval.parallel import read_clip_csv

    out: dict[str, float] = {}
    for p in sorted((a / "clips").glob("*.csv")):
        _, _, x = read_clip_csv(p)
        _, _, y = read_clip_csv(b / "clips" / p.name)
        for k, v in x.columns.items():
            d = np.abs(v - y.columns[k])
            out[k] = max(out.get(k, 0.0), float(np.nanmax(d)) if np.isfinite(d).any() else 0.0)
    return out


def loadavg() -> list[float]:
    return [float(x) for x in Path("/proc/loadavg").read_text().split()[:3]]


def take_lock() -> None:
    while True:
        try:
            LOCK.mkdir()
            break
        except FileExistsError:
            time.sleep(20)
    (LOCK / "owner").write_text(f"ray: bench/bench_scale.py (pid {os.getpid()})\n")
    t = time.monotonic()
    while loadavg()[0] >= 1.0 and time.monotonic() - t < 180:
        time.sleep(10)


def warm_up(dataset: Path, tmp: Path, env: dict) -> None:
    """Untimed: read every input file once (the page cache) and run one short evaluation (Python's bytecode
    cache, the checkpoints in the page cache), so that the first timed run is not the cold one."""
    for p in dataset.rglob("*"):
        if p.is_file():
            p.read_bytes()
    evaluate(dataset, tmp / "warm", ["--limit", "1"], env, tmp)
    shutil.rmtree(tmp / "warm", ignore_errors=True)


def evaluate(dataset: Path, out: Path, extra: list[str], env: dict, cwd: Path) -> dict:
    cmd = [sys.executable, "-m", "xen_ros.cli", "evaluate", "--dataset", str(dataset), "--format", "clips",
           "--tracks", "given", "--variants", "S,SI,SIB", "-o", str(out), *extra]
    t = time.perf_counter()
    p = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    rep = json.loads((out / "report.json").read_text())
    return {"command": "xen " + " ".join(cmd[3:]), "wall_s": wall, "timing": rep["timing"],
            "load_after": loadavg()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-lock", action="store_true", help="do not take the quiet lock")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    ap.add_argument("--repeat", type=int, default=2,
                    help="runs of each configuration, interleaved; the fastest of each is compared (default 2)")
    args = ap.parse_args()
    if not (DATA / "dad").is_dir():
        raise SystemExit(f"shared data not found at {DATA}")
    tmp = Path(tempfile.mkdtemp(prefix="xen-bench-scale-"))
    print(f"working in {tmp}", flush=True)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # the finally below frees the lock
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONUNBUFFERED": "1"}
    locked = False
    try:
        dataset = tmp / "data"
        dataset.mkdir()
        names = make_dataset(dataset)
        if not args.no_lock:
            take_lock()
            locked = True
        load_before = loadavg()
        cores = os.cpu_count() or 1
        warm_up(dataset, tmp, env)
        configs = {"serial": [], "par": ["--workers", str(args.workers)], "serial_one": ["--threads", "1"],
                   # the serial run's thread budget in every worker: the same bits as the default serial run
                   "par_cores": ["--workers", str(args.workers), "--worker-threads", str(os.cpu_count() or 1)]}
        runs: dict[str, list[dict]] = {k: [] for k in configs}
        for i in range(max(1, args.repeat)):  # interleaved, so that a slow phase of the machine hits every one
            for k, extra in configs.items():
                runs[k].append(evaluate(dataset, tmp / k, extra, env, tmp))
        serial, par, serial_one, par_cores = (min(runs[k], key=lambda r: r["wall_s"]) for k in configs)
        threads = par["timing"].get("worker_threads") or 1
        if locked:
            shutil.rmtree(LOCK, ignore_errors=True)
            locked = False
        same_report, same_scores = compare(tmp / "serial", tmp / "par")
        diff = score_diff(tmp / "serial", tmp / "par")
        same_one, _ = compare(tmp / "serial_one", tmp / "par")
        same_cores, _ = compare(tmp / "serial", tmp / "par_cores")
        frames = serial["timing"]["frames_scored"]
        result = {
            "date": time.strftime("%Y-%m-%d %H:%M:%S"), "clips": names, "n_clips": len(names), "frames": frames,
            "cores": cores, "workers": args.workers, "load_before": load_before,
            "serial": serial, "parallel": par, "speedup": serial["wall_s"] / par["wall_s"],
            "serial_one_thread": serial_one, "speedup_vs_serial_one_thread": serial_one["wall_s"] / par["wall_s"],
            "report_identical_to_serial_one_thread": same_one,
            "parallel_cores_threads": par_cores, "speedup_parallel_cores_threads": serial["wall_s"] / par_cores["wall_s"],
            "report_identical_parallel_cores_threads": same_cores,
            "worker_threads": threads, "repeat": args.repeat,
            "all_walls_s": {k: [r["wall_s"] for r in v] for k, v in runs.items()},
            "report_identical": same_report, "scores_csv_identical": same_scores,
            "max_abs_score_diff_vs_serial": diff,
            "fps_per_core": {"serial": frames / serial["wall_s"] / cores, "parallel": frames / par["wall_s"] / cores},
        }
    finally:
        if locked:
            shutil.rmtree(LOCK, ignore_errors=True)
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    out = REPO / "bench" / "results" / f"scale-{time.strftime('%Y%m%d-%H%M%S')}"
    out.with_suffix(".json").write_text(json.dumps(result, indent=2) + "\n")
    md = [f"# xen evaluate: serial vs --workers {args.workers} ({result['date']})", "",
          f"{len(names)} clips ({', '.join(names)}), {frames} model-rate frames, {cores} cores; "
          f"load average before {load_before}. After a warm-up, each configuration ran {result['repeat']} times, "
          f"interleaved; the fastest of each is shown (all wall times: {result['all_walls_s']}).", "",
          "| run | wall s | scoring s | frames/s | frames/s per core | load after |", "|---|---|---|---|---|---|"]
    rows = ((f"serial (default: --threads {cores})", serial), (f"--workers {args.workers}", par),
            ("serial --threads 1", serial_one), (f"--workers {args.workers} --worker-threads {cores}", par_cores))
    for k, r in rows:
        md.append(f"| {k} | {r['wall_s']:.1f} | {r['timing']['seconds']:.1f} | {frames / r['wall_s']:.2f} | "
                  f"{frames / r['wall_s'] / cores:.2f} | {r['load_after']} |")
    md += ["", "Where the wall time went (s; `timing.phases_s` of report.json; start-up = the rest: Python, imports, "
               "reading the clip list, exit):", "",
           "| run | start-up | Ray start | load scorers | scoring | report | Ray stop |", "|---|---|---|---|---|---|---|"]
    for k, r in rows:
        ph = r["timing"]["phases_s"]
        rest = r["wall_s"] - sum(ph.values())
        md.append(f"| {k} | {rest:.1f} | {ph['workers_start']:.1f} | {ph['load_scorers']:.1f} | {ph['scoring']:.1f} | "
                  f"{ph['report']:.1f} | {ph['workers_stop']:.1f} |")
    md += ["", f"Speed-up (wall) of --workers {args.workers}: {result['speedup']:.2f}x the default serial run, "
               f"{result['speedup_vs_serial_one_thread']:.2f}x serial --threads 1.", "",
           f"--workers {args.workers} ({threads} thread(s) each) vs the default serial run: report.json identical "
           f"(less timing): {same_report}; scores.csv identical: {same_scores}; largest score difference per column "
           f"{diff}. Vs serial --threads 1: report.json identical {same_one}. --workers {args.workers} --worker-threads "
           f"{cores} ({result['speedup_parallel_cores_threads']:.2f}x) vs the default serial run: report.json "
           f"identical {same_cores}.", ""]
    out.with_suffix(".md").write_text("\n".join(md))
    print("\n".join(md))
    return 0 if same_report and same_scores else 1


if __name__ == "__main__":
    sys.exit(main())
