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

``--scaling`` measures where the fixed costs are small and the front-end is part of the run: the same real clips
(DAD's frames linked one by one, without their tracks) each repeated ``--copies`` times under new names
(``<clip>~k``: the same frames again, said so in the results), no tracks given, ``--tracks auto`` from no cached
tracks (every run writes a fresh folder), timed for the default serial run, ``--workers 1 --worker-threads 1``
and ``--workers 2 --worker-threads 1``. From the workers' ``timing.clips`` (each clip's front-end and scoring
seconds and frames) it fits a cost model (a clip costs ``a * frames + b`` seconds on a worker alone and on each of
two at once; the fixed costs; the report per frame) and projects a run on DoTA's validation split (1,402 clips,
their frames from ``../shared/data/dota/metadata_val.json``) on N cores, with what the projection assumes.

Takes the quiet lock (``/tmp/xen-quiet.lock``), waits (at most 3 min) for a 1-min load under 1.0, records the
load averages, and frees the lock at the end:

    python bench/bench_scale.py                 # serial vs --workers 2
    python bench/bench_scale.py --workers 2 --no-lock
    python bench/bench_scale.py --scaling       # 60 clips, --tracks auto, serial / 1 / 2 workers, projection
    python bench/bench_scale.py --scaling --only 000478 --copies 2 --last-frames 40 --repeat 1 --no-lock \
        --out /tmp/smoke                        # a smoke test of the script, not a measurement

Writes ``bench/results/scale-<time>.json`` and ``.md`` (``--scaling``: ``scaling-<time>``).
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


def base_clips() -> list[tuple[str, list[Path], float, Path | None, Path | None]]:
    """The real clips of the set: ``(name, files, fps, tracks, labels)``; ``files`` are numbered frames or one
    video, ``tracks`` the clip's tracks file (None: none), ``labels`` a DAD ``labels.csv`` (None: all normal)."""
    out = []
    for d in sorted((DATA / "dad").iterdir()):
        if d.is_dir():
            frames = sorted(p for p in d.iterdir() if p.suffix == ".jpg")
            tracks = d / "tracks.csv"
            out.append((d.name, frames, 20.0, tracks if tracks.is_file() else None, d / "labels.csv"))
    for name, src, fps, tracks in NORMAL:
        s = DATA / src
        t = (DATA / tracks[7:] if tracks.startswith("shared:") else REPO / tracks) if tracks else None
        if s.is_dir():  # frame numbers as named
            frames = sorted(p for p in s.iterdir() if p.stem.isdigit())
            if name in HALVES:  # two clips of their own, without tracks
                out += [(f"{name}_half{k}", part, fps, None, None)
                        for k, part in enumerate((frames[: len(frames) // 2], frames[len(frames) // 2:]))]
            else:
                out.append((name, frames, fps, t, None))
        else:
            out.append((name, [s], fps, t, None))
    return out


def make_dataset(root: Path, tracks: bool = True, copies: int = 1, only: list[str] | None = None,
                 last_frames: int | None = None) -> list[str]:
    """Links to the clips in ``root/<clip>/`` (clips format, nothing copied); returns the clip names.

    Args:
        root: The data set folder (exists, empty).
        tracks: Link each clip's tracks where it has them (else no clip has tracks: ``--tracks auto`` makes
            them all).
        copies: Each real clip this many times, the copies under new names ``<clip>~<k>`` (k >= 1): the same
            frames, so a larger set of the same real clips, not more data.
        only: Only these base clips (default: all).
        last_frames: Frame-folder clips cut to their last ``last_frames`` frames (a DAD crash is at the end;
            videos are kept whole).
    """
    import cv2

    names = []
    for name, files, fps, tr, labels in base_clips():
        if only is not None and name not in only:
            continue
        if last_frames and files[0].suffix != ".mp4":
            files = files[-last_frames:]
        video = files[0].suffix == ".mp4"
        numbers = (range(1, int(cv2.VideoCapture(str(files[0])).get(cv2.CAP_PROP_FRAME_COUNT)) + 1) if video
                   else [int(p.stem) for p in files])  # a video's frames are numbered from 1
        keep = set(numbers)
        for k in range(copies):
            clip = name if k == 0 else f"{name}~{k}"
            d = root / clip
            d.mkdir()
            for p in files:
                (d / p.name).symlink_to(p)
            if tracks and tr is not None:
                (d / "tracks.csv").symlink_to(tr)
            (d / "meta.json").write_text(json.dumps({"fps": fps}))
            if labels is not None:
                head, *rows = [r for r in labels.read_text().splitlines() if r.strip()]
                body = "".join(f"{clip},{r.split(',', 1)[1]}\n" for r in rows if int(r.split(",")[1]) in keep)
            else:
                head, body = "clip,frame,label", "".join(f"{clip},{f},0\n" for f in numbers)
            (d / "labels.csv").write_text(head + "\n" + body)
            names.append(clip)
    return names


def compare(a: Path, b: Path) -> tuple[bool, bool]:
    """(report.json less timing equal, scores.csv bytes equal) of two report folders."""
    ra, rb = (json.loads((d / "report.json").read_text()) for d in (a, b))
    for r in (ra, rb):
        r.pop("timing")
    same = json.dumps(ra, sort_keys=True) == json.dumps(rb, sort_keys=True)  # NaN (no positive frame) == NaN
    return same, (a / "scores.csv").read_bytes() == (b / "scores.csv").read_bytes()


def score_diff(a: Path, b: Path) -> dict[str, float]:
    """Largest |difference| per score column between the per-clip files of two runs."""
    import numpy as np

    sys.path.insert(0, str(REPO))
    from xen_core.eval.clip_cache import read_clip_csv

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


def warm_up(dataset: Path, tmp: Path, env: dict, tracks: str = "given") -> None:
    """Untimed: read every input file once (the page cache) and run one short evaluation (Python's bytecode
    cache, the checkpoints in the page cache), so that the first timed run is not the cold one."""
    for p in dataset.rglob("*"):
        if p.is_file():
            p.read_bytes()
    evaluate(dataset, tmp / "warm", ["--limit", "1"], env, tmp, tracks)
    shutil.rmtree(tmp / "warm", ignore_errors=True)


def evaluate(dataset: Path, out: Path, extra: list[str], env: dict, cwd: Path, tracks: str = "given") -> dict:
    cmd = [sys.executable, "-m", "xen_ros.cli", "evaluate", "--dataset", str(dataset), "--format", "clips",
           "--tracks", tracks, "--variants", "S,SI,SIB", "--no-progress", "-o", str(out), *extra]
    t = time.perf_counter()
    p = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    rep = json.loads((out / "report.json").read_text())
    return {"command": "xen " + " ".join(cmd[3:]), "wall_s": wall, "timing": rep["timing"],
            "load_after": loadavg()}


# ------------------------------------------------------------------------------------ --scaling: cost model
#: The projection's target: DoTA's validation split (its metadata gives each clip's frames when present).
DOTA_VAL_CLIPS = 1402
#: Cores (one single-threaded worker each) the projection is made for.
PROJECT_CORES = (1, 2, 4, 8, 16, 32, 64)


def fit_line(x: list[float], y: list[float]) -> tuple[float, float]:
    """Least-squares ``y = slope * x + intercept`` (through the origin when ``x`` takes one value)."""
    import numpy as np

    xa, ya = np.asarray(x, float), np.asarray(y, float)
    if len(set(x)) < 2:
        return float(ya.sum() / max(xa.sum(), 1e-12)), 0.0
    slope, intercept = np.polyfit(xa, ya, 1)
    return float(slope), float(intercept)


def lpt_makespan(costs: list[float], n: int) -> float:
    """Wall time of ``costs`` on ``n`` workers that each take the next clip, longest first (as
    ``WorkerPool.score`` hands them out)."""
    import heapq

    free = [0.0] * max(1, n)
    for c in sorted(costs, reverse=True):
        heapq.heappush(free, heapq.heappop(free) + c)
    return max(free)


def fixed_costs(run: dict) -> dict[str, float]:
    """The costs of one run that do not grow with its clips: start-up (the wall time no phase covers: Python,
    imports, the clip list, exit), Ray's start and stop, loading the scorers."""
    ph = run["timing"]["phases_s"]
    return {"startup": run["wall_s"] - sum(ph.values()), "workers_start": ph["workers_start"],
            "load_scorers": ph["load_scorers"], "workers_stop": ph["workers_stop"]}


def clip_costs(run: dict) -> dict[str, dict]:
    """``timing.clips`` of a run: per clip ``tracks_s``, ``scoring_s``, ``frames``."""
    return run["timing"]["clips"]


def cost_model(w1: dict, w2: dict, report: dict) -> dict:
    """Fitted to the two worker runs: a clip costs ``slope * frames + intercept`` seconds (front-end tracks +
    scoring) on a worker alone (``w1``) and on each of two workers at once (``w2``: the cores share the memory
    bandwidth); the fixed costs are those of each run; the report's as :func:`report_costs` timed it."""
    out: dict = {}
    for key, run in (("alone", w1), ("shared", w2)):
        cc = clip_costs(run)
        frames = [c["frames"] for c in cc.values()]
        slope, intercept = fit_line(frames, [c["tracks_s"] + c["scoring_s"] for c in cc.values()])
        total = sum(frames)
        out[key] = {"slope_s_per_frame": slope, "intercept_s_per_clip": intercept,
                    "tracks_ms_per_frame": 1000 * sum(c["tracks_s"] for c in cc.values()) / total,
                    "scoring_ms_per_frame": 1000 * sum(c["scoring_s"] for c in cc.values()) / total,
                    "fixed_s": fixed_costs(run)}
    a, b = clip_costs(w1), clip_costs(w2)
    same = sorted(set(a) & set(b))
    out["slowdown_shared"] = (sum(b[k]["tracks_s"] + b[k]["scoring_s"] for k in same)
                              / max(sum(a[k]["tracks_s"] + a[k]["scoring_s"] for k in same), 1e-12))
    out["report"] = report
    return out


def project(model: dict, clip_frames: list[int], cores: int) -> dict[str, float]:
    """Projected wall time of ``xen evaluate --tracks auto --workers cores --worker-threads 1`` (no cached
    tracks) on clips of ``clip_frames`` frames: fixed costs + the clips handed out longest first + the report
    (its driver part, and its per-clip plots shared by the workers)."""
    m, r = model["alone" if cores == 1 else "shared"], model["report"]
    costs = [m["slope_s_per_frame"] * f + m["intercept_s_per_clip"] for f in clip_frames]
    clips = lpt_makespan(costs, cores)
    fixed = sum(m["fixed_s"].values())
    report = (r["driver_s"] + r["driver_s_per_frame"] * sum(clip_frames)
              + r["plot_s_per_clip"] * len(clip_frames) / cores)
    return {"cores": cores, "fixed_s": fixed, "clips_s": clips, "report_s": report,
            "wall_s": fixed + clips + report, "work_s": sum(costs)}


def report_costs(run_dir: Path, dataset: Path, copies: int = 4) -> dict[str, float]:
    """The report's cost split, timed in this process on one run's scores (``run_dir/clips``): ``write_report``
    without the per-clip plots on the set and on the set ``copies`` times under new names (the driver's part, a
    line in frames), and with the plots on the set (the plots' part, per clip: on the workers in a parallel run).
    """
    sys.path.insert(0, str(REPO))
    from xen_core.eval.datasets import load_clips
    from xen_core.eval.evaluate import write_report
    from xen_core.eval.clip_cache import read_clip_csv
    from xen_core.fusion.operating_point import from_option
    from xen_core.scores.calibration import Calibration

    clips = {c.name: c for c in load_clips(dataset)}
    raw = {}
    for p in sorted((run_dir / "clips").glob("*.csv")):
        name, _, scores = read_clip_csv(p)
        raw[name] = scores
    cal = Calibration.from_dict(json.loads((run_dir / "report.json").read_text())["calibration"])
    op = from_option("shipped")

    def timed(k: int, plots: bool) -> tuple[float, int]:
        rr = {f"{n}#{i}": s for i in range(k) for n, s in raw.items()}
        labels = {f"{n}#{i}": clips[n].labels for i in range(k) for n in raw}
        fps = {f"{n}#{i}": clips[n].fps for i in range(k) for n in raw}
        out = Path(tempfile.mkdtemp(prefix="xen-bench-report-"))
        t = time.perf_counter()
        write_report(out, rr, labels, cal, ["S", "SI", "SIB"], ["all", "immediate"], operating_point=op, fps=fps,
                     map_fn=None if plots else (lambda fn, items: []))
        dt = time.perf_counter() - t
        shutil.rmtree(out, ignore_errors=True)
        return dt, sum(len(s) for s in rr.values())

    timed(1, True)  # untimed: the imports, matplotlib's first figure
    (t1, f1), (tk, fk) = timed(1, False), timed(copies, False)
    full, _ = timed(1, True)
    slope = (tk - t1) / max(fk - f1, 1)
    return {"driver_s_per_frame": slope, "driver_s": t1 - slope * f1, "plot_s_per_clip": max(full - t1, 0.0) / len(raw),
            "timed_s": {"no_plots_x1": t1, f"no_plots_x{copies}": tk, "with_plots_x1": full}}


def dota_val_frames() -> tuple[list[int], str]:
    """Model-rate frames of each clip of DoTA's validation split (10 fps, the model rate: every frame) from its
    metadata, and where they came from."""
    meta = DATA / "dota" / "metadata_val.json"
    if meta.is_file():
        m = json.loads(meta.read_text())
        return [int(v["num_frames"]) for v in m.values()], f"num_frames of each clip in {meta}"
    return [], "missing"


def tracks_equal(*dirs: Path) -> bool:
    """The front-end tracks caches of runs are the same files, byte for byte."""
    def files(d: Path) -> dict[str, bytes]:
        return {p.name: p.read_bytes() for p in sorted((d / "tracks").glob("*.csv"))}

    first = files(dirs[0])
    return bool(first) and all(files(d) == first for d in dirs[1:])


def scaling(args: argparse.Namespace) -> int:
    """``--scaling``: see the module docstring."""
    tmp = Path(tempfile.mkdtemp(prefix="xen-bench-scaling-"))
    print(f"working in {tmp}", flush=True)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # the finally below frees the lock
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONUNBUFFERED": "1"}
    only = [x.strip() for x in args.only.split(",")] if args.only else None
    cores = os.cpu_count() or 1
    configs = {"serial": [], "w1": ["--workers", "1", "--worker-threads", "1"],
               "w2": ["--workers", "2", "--worker-threads", "1"]}
    labels = {"serial": f"serial (default: --threads {cores})", "w1": "--workers 1 --worker-threads 1",
              "w2": "--workers 2 --worker-threads 1"}
    locked = False
    try:
        dataset = tmp / "data"
        dataset.mkdir()
        names = make_dataset(dataset, tracks=False, copies=args.copies, only=only, last_frames=args.last_frames)
        base = sorted({n.split("~")[0] for n in names})
        if not args.no_lock:
            take_lock()
            locked = True
        load_before = loadavg()
        warm_up(dataset, tmp, env, tracks="auto")
        runs: dict[str, list[dict]] = {k: [] for k in configs}
        for _ in range(max(1, args.repeat)):  # interleaved; each run from no cached tracks (a fresh folder)
            for k, extra in configs.items():
                shutil.rmtree(tmp / k, ignore_errors=True)
                runs[k].append(evaluate(dataset, tmp / k, extra, env, tmp, tracks="auto"))
        best = {k: min(v, key=lambda r: r["wall_s"]) for k, v in runs.items()}
        if locked:
            shutil.rmtree(LOCK, ignore_errors=True)
            locked = False
        same_w, scores_w = compare(tmp / "w1", tmp / "w2")
        same_s, scores_s = compare(tmp / "serial", tmp / "w2")
        same_tracks = tracks_equal(tmp / "serial", tmp / "w1", tmp / "w2")
        diff = score_diff(tmp / "serial", tmp / "w2")
        report = report_costs(tmp / "w1", dataset)
    finally:
        if locked:
            shutil.rmtree(LOCK, ignore_errors=True)
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    frames = best["w1"]["timing"]["frames_scored"]
    model = cost_model(best["w1"], best["w2"], report)
    measured_frames = [c["frames"] for c in clip_costs(best["w1"]).values()]
    check = {k: project(model, measured_frames, n)["wall_s"] for k, n in (("w1", 1), ("w2", 2))}
    dota, dota_src = dota_val_frames()
    if not dota:  # no metadata: DoTA's clip count at this set's mean length
        dota, dota_src = [round(frames / len(measured_frames))] * DOTA_VAL_CLIPS, "this set's mean clip length"
    projection = [project(model, dota, n) for n in PROJECT_CORES]
    speedup = best["w1"]["wall_s"] / best["w2"]["wall_s"]
    result = {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "base_clips": base, "copies": args.copies,
              "last_frames": args.last_frames, "n_clips": len(names), "frames": frames, "cores": cores,
              "load_before": load_before, "repeat": args.repeat,
              "all_walls_s": {k: [r["wall_s"] for r in v] for k, v in runs.items()}, "runs": best,
              "speedup_w2_vs_w1": speedup, "speedup_w2_vs_serial": best["serial"]["wall_s"] / best["w2"]["wall_s"],
              "report_identical_w1_w2": same_w, "scores_csv_identical_w1_w2": scores_w,
              "report_identical_serial_w2": same_s, "scores_csv_identical_serial_w2": scores_s,
              "tracks_identical": same_tracks, "max_abs_score_diff_serial_w2": diff,
              "model": model,
              "model_check_s": {k: {"model": v, "measured": best[k]["wall_s"]} for k, v in check.items()},
              "projection": {"clips": len(dota), "frames": sum(dota), "frames_from": dota_src, "by_cores": projection}}
    out = Path(args.out or REPO / "bench" / "results") / f"scaling-{time.strftime('%Y%m%d-%H%M%S')}"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(result, indent=2) + "\n")
    md = [f"# xen evaluate --tracks auto at scale: serial, --workers 1, --workers 2 ({result['date']})", "",
          f"{len(names)} clips: the {len(base)} real clips {', '.join(base)}, each {args.copies} time(s) under new "
          f"names (`<clip>~k`: the same frames again, so a larger set of the same clips, not more data)"
          + (f", frame folders cut to their last {args.last_frames} frames" if args.last_frames else "")
          + f"; {frames} model-rate frames; no tracks given and none cached: every run makes every clip's "
          f"front-end tracks. {cores} cores, load average before {load_before}. After a warm-up, each configuration "
          f"ran {args.repeat} time(s), interleaved; the fastest counts (all: {result['all_walls_s']}).", "",
          "| run | wall s | tracks s | Ray start | load scorers | scoring s | report s | Ray stop | start-up |",
          "|---|---|---|---|---|---|---|---|---|"]
    for k in configs:
        r, ph = best[k], best[k]["timing"]["phases_s"]
        md.append(f"| {labels[k]} | {r['wall_s']:.1f} | {ph['tracks']:.1f} | {ph['workers_start']:.1f} | "
                  f"{ph['load_scorers']:.1f} | {ph['scoring']:.1f} | {ph['report']:.1f} | {ph['workers_stop']:.1f} | "
                  f"{fixed_costs(r)['startup']:.1f} |")
    md += ["", f"`--workers 2` is **{speedup:.2f}x** `--workers 1` in wall time (the issue asks for 1.7x) and "
               f"{result['speedup_w2_vs_serial']:.2f}x the default serial run. `--workers 1` vs `--workers 2`: "
               f"report.json (less timing) identical {same_w}, scores.csv identical {scores_w}; serial vs "
               f"`--workers 2`: {same_s} / {scores_s} (largest score difference {diff}); the front-end tracks of "
               f"all three identical byte for byte: {same_tracks}.", "",
           "Per-clip costs (`timing.clips`; with the workers the tracks and the scoring of a clip run in the "
           "worker; the serial run's front-end is its `tracks` phase):", "",
           "| | tracks ms/frame | scoring ms/frame | clip cost s = a * frames + b | fixed s |",
           "|---|---|---|---|---|"]
    for key, name in (("alone", "one worker alone (`--workers 1`)"), ("shared", "each of two (`--workers 2`)")):
        m = model[key]
        md.append(f"| {name} | {m['tracks_ms_per_frame']:.1f} | {m['scoring_ms_per_frame']:.1f} | "
                  f"a = {m['slope_s_per_frame']:.4f}, b = {m['intercept_s_per_clip']:.3f} | "
                  + ", ".join(f"{k} {v:.1f}" for k, v in m["fixed_s"].items()) + " |")
    r = model["report"]
    md += ["", f"The report (timed in this process on the scores of `--workers 1`, {r['timed_s']}): "
               f"{r['driver_s']:.2f} s + {1000 * r['driver_s_per_frame']:.3f} ms per frame in the driver, and "
               f"{r['plot_s_per_clip']:.3f} s per clip for its plot (on the workers).", "",
           f"Two workers at once cost {model['slowdown_shared']:.2f}x a worker alone per clip. The model "
               f"gives this set {check['w1']:.1f} s on 1 worker (measured {best['w1']['wall_s']:.1f} s) and "
               f"{check['w2']:.1f} s on 2 (measured {best['w2']['wall_s']:.1f} s).", "",
           f"**Projection** (not a measurement) of `xen evaluate --tracks auto --workers N --worker-threads 1` "
           f"from no cached tracks on {len(dota)} clips, {sum(dota)} frames ({dota_src}):", "",
           "| cores N | fixed s | clips s | report s | wall s | wall h |", "|---|---|---|---|---|---|"]
    for p in projection:
        md.append(f"| {p['cores']} | {p['fixed_s']:.1f} | {p['clips_s']:.1f} | {p['report_s']:.1f} | "
                  f"{p['wall_s']:.0f} | {p['wall_s'] / 3600:.2f} |")
    md += ["", "It assumes: a clip costs a * frames + b seconds as fitted here (DoTA's image sizes and "
               "scenes differ from this set's, and the front-end's cost grows with the road users in view); "
               "from 2 cores on, each worker is as slow as each of the two here (the memory bandwidth per core "
               "of this VM: a machine with more cores and more bandwidth does better, a shared cluster worse); "
               "clips go to the workers longest first; the fixed "
               "costs (Ray's start and stop, loading the scorers in parallel) do not grow with N; the report's "
               "driver part is linear in frames as timed at 1x and 4x this set, its plots are shared by the "
               "N workers; no node or network costs (a cluster adds the shared filesystem).", ""]
    out.with_suffix(".md").write_text("\n".join(md))
    print("\n".join(md))
    return 0 if same_w and scores_w and same_tracks else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-lock", action="store_true", help="do not take the quiet lock")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    ap.add_argument("--repeat", type=int, default=2,
                    help="runs of each configuration, interleaved; the fastest of each is compared (default 2)")
    ap.add_argument("--scaling", action="store_true",
                    help="the scaling run instead: the real clips repeated --copies times, no tracks given "
                         "(--tracks auto from no cached tracks), serial / --workers 1 / --workers 2, the per-clip "
                         "costs and a fitted cost model projected to DoTA's validation split")
    ap.add_argument("--copies", type=int, default=4, help="--scaling: each real clip this many times (default 4)")
    ap.add_argument("--only", default=None, help="--scaling: only these base clips (comma-separated names)")
    ap.add_argument("--last-frames", type=int, default=None,
                    help="--scaling: frame-folder clips cut to their last N frames (a smoke test)")
    ap.add_argument("--out", default=None, help="results folder (default bench/results)")
    args = ap.parse_args()
    if not (DATA / "dad").is_dir():
        raise SystemExit(f"shared data not found at {DATA}")
    if args.scaling:
        return scaling(args)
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
    out = Path(args.out or REPO / "bench" / "results") / f"scale-{time.strftime('%Y%m%d-%H%M%S')}"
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
