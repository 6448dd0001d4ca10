"""``xen bench``: measured speed of the experts and of the whole graph, from one run.

What it measures, for each scene profile (``edge`` = the shipped checkpoint,
``paper`` = the Table-7-sized widths with untrained weights, for timing only):

* offline scoring throughput per expert and per baseline (frames per second,
  and p50/p99 ms per ``update``) on 640x480 frames of the bundled clip; first the scene expert on its
  shipped runtime against eager torch in a fresh process, frame by frame in turn, twice: with glibc's malloc
  defaults (eager torch page-faults in its activations, as a process that runs only it does), then with the
  malloc thresholds fixed (eager torch's best case: :func:`scene_vs_eager`);
* the graph, as ``xen run`` starts it, fed live by a driver process at 10 Hz
  and 30 Hz (640x480 ``rgb8`` images + box clouds, wall-clock stamps): the
  end-to-end latency from the image stamp to ``/anomaly_score`` arriving at
  the driver (p50/p99), frames dropped (model-rate frames published minus
  fused scores received), per-node compute time per frame (wall p50/p99 and thread CPU p50 from each
  node's ``/diagnostics``: wall minus CPU is contention, not cost), CPU percent per second of input (the
  CPU seconds of the feed and the drain after it over the feed's duration), peak RSS and the busy threads
  (name, share of a core) per process (``/proc``);
* the parameters and FLOPs of every model next to the paper's Table 7.

* with ``tracker``: the graph with the tracker node (``xen run --tracker``), fed
  images only ("video only"): the boxes come from the detector + tracker.

Every row says the runtime, threads and period (model-rate frames per score) each expert used (read from
its ``/diagnostics``) and the ``xen run`` profile (``--run-profiles``; ``edge2`` = the 2-core thread budgets
of :mod:`xen_ros.tools.profiles`). A frame counts as "fresh from every expert" when the fusion state's
``fresh`` lists every fused column (a slow expert's score stays fresh for its period). The fusion node's
``compute`` is its own work per frame (filter, alarm, publishing); its ``wait`` is the time from a frame's
first score to its fused output (the alignment waiting for the slowest expert).

The live input starts once every node reports lifecycle state ``active`` in ``/diagnostics`` (weights
loaded, the scene's runtime compiled and checked, spinning), plus 3 s; ``ready_after_s`` is that wait. The
first fused frames are still a warm-up of the experts themselves (the scene needs T_ffp - 1 flows, the behavior
expert a whole horizon): ``warmup_frames`` counts the fused frames before the first with every expert fresh,
and "after warm-up" columns stand beside the totals, which include them.

**A quiet machine**: the numbers mean something only when nothing else runs. :func:`check_load` refuses to
start when the 1-minute load average is above :data:`LOAD_LIMIT_PER_CORE` per core, or, with
``allow_load``, writes a loud warning at the top of the results; the load at the start and at the end is in
every results file.

Everything is reported as percentiles and ratios of one run; nothing here
asserts a time. Results go to ``bench/results/<stamp>.json`` and ``.md``, and the latency distribution of every graph
row to ``<stamp>.png`` (:func:`plot_latency`).
"""
from __future__ import annotations

import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import FUSED_COLUMNS
from xen_ros.tools.launcher import FUSION, TRACKER, stop_group

FRAME_SIZE = (480, 640)  # H, W
TICKS = os.sysconf("SC_CLK_TCK")
#: ``xen bench`` refuses to run above this 1-minute load average per core (issue 18).
LOAD_LIMIT_PER_CORE = 1.5
#: The fused score columns (a frame "has every expert" when all are fresh).
ALL_COLUMNS = FUSED_COLUMNS


def load_state() -> dict[str, Any]:
    """The load averages now, per core too."""
    one, five, fifteen = os.getloadavg()
    cores = os.cpu_count() or 1
    return {"loadavg": [one, five, fifteen], "cores": cores, "per_core": one / cores}


def check_load(allow: bool = False, limit: float = LOAD_LIMIT_PER_CORE) -> dict[str, Any]:
    """The load before a bench: an error above ``limit`` per core, or with ``allow`` a warning (returned in
    ``warning``, written at the top of the results)."""
    st = load_state()
    st["limit_per_core"] = limit
    if st["per_core"] > limit:
        text = (f"load average {st['loadavg'][0]:.2f} on {st['cores']} cores ({st['per_core']:.2f} per core) is "
                f"above {limit:g} per core: other work shares the CPU and the numbers say little")
        if not allow:
            raise XenError(text + "; run on a quiet machine, or pass --allow-load to measure anyway (with a "
                                  "warning in the results)")
        st["warning"] = text
        print(f"[xen bench] WARNING: {text}", flush=True)
    return st


def pct(values, q: float) -> float:
    v = np.asarray(values, dtype=float)
    return float(np.percentile(v, q)) if len(v) else math.nan


def demo_frames(n: int = 60) -> tuple[list[np.ndarray], list[dict[int, np.ndarray]]]:
    """``n`` frames of the bundled clip at 640x480 (10 Hz) and their normalised boxes."""
    import cv2

    from xen_core.inputs.tracks import read_tracks
    from xen_core.inputs.video import iter_frames
    from xen_core.inputs.bundled import DEMO_CLIP, DEMO_TRACKS

    tracks = next(iter(read_tracks(DEMO_TRACKS, "csv", (640, 360), 25.0).values())).boxes
    frames, boxes = [], []
    for fr in iter_frames(DEMO_CLIP, None, MODEL_RATE_HZ):
        frames.append(cv2.resize(fr.image, (FRAME_SIZE[1], FRAME_SIZE[0]), interpolation=cv2.INTER_AREA))
        boxes.append(tracks.get(fr.index, {}))
        if len(frames) == n:
            break
    return frames, boxes


def paper_scene_checkpoint(path: Path) -> Path:
    """A scene checkpoint with the ``paper`` widths and random weights (timing only), beside the edge one."""
    import torch

    from xen_core.checkpoint import Checkpoint, resolve_checkpoint
    from xen_core.experts.scene.model import SceneNets, get_profile

    edge = resolve_checkpoint(None, "scene")
    prof = get_profile("paper")
    cfg = dict(edge.config)
    cfg["profile"] = prof.to_dict()
    if isinstance(cfg.get("flow"), dict):
        cfg["flow"] = {**cfg["flow"], "preset": prof.flow_preset}
    torch.manual_seed(0)
    nets = SceneNets(prof, int(cfg.get("t_ffp", 4)))
    Checkpoint("scene", cfg, nets.state_dict(), edge.calibration,
               {"note": "UNTRAINED paper-profile widths for timing only; calibration copied from edge"}).save(path)
    return path


#: ``mallopt`` parameters of glibc (``<malloc.h>``): fixed thresholds switch off its dynamic mmap threshold.
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3


def fix_malloc_thresholds(mmap_bytes: int = 64 << 20) -> bool:
    """Fix glibc's mmap threshold (and the trim threshold at twice it) for the rest of this process.

    By default glibc serves an allocation above its *dynamic* mmap threshold (128 KB at start, raised to the
    size of the largest mmapped block freed so far) by a fresh ``mmap``, whose pages fault in on first touch;
    eager torch allocates every activation of the scene networks (0.5-2 MB at 256x256) that way until something
    large has been freed, so its speed depends on the process's history (measured: 73-83 ms per ``update`` in a
    process that has run nothing else, 61-67 ms once fixed or after a large free). Fixed thresholds serve them
    from the heap. Returns False where there is no glibc ``mallopt``.
    """
    import ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return bool(libc.mallopt(_M_MMAP_THRESHOLD, int(mmap_bytes))) and bool(
            libc.mallopt(_M_TRIM_THRESHOLD, 2 * int(mmap_bytes)))
    except (OSError, AttributeError):
        return False


def _timed_updates(scorers: dict[str, Any], frames, boxes, passes: int = 1) -> dict[str, list[float]]:
    """``update`` wall ms of each scorer on the same frames, frame by frame in turn (the order alternates each
    frame, ABBA), so that every scorer meets the same minutes of a machine whose speed drifts. Each scorer is
    reset at the start of a pass and sees every frame in order; the first 2 calls of a pass are dropped (lazy
    initialisation)."""
    from xen_core.inputs.frame import Frame

    ms: dict[str, list[float]] = {n: [] for n in scorers}
    order = list(scorers)
    for _ in range(passes):
        for s in scorers.values():
            s.reset()
        for k, (rgb, b) in enumerate(zip(frames, boxes)):
            for n in (order if k % 2 == 0 else order[::-1]):
                t0 = time.perf_counter()
                scorers[n].update(Frame(k / MODEL_RATE_HZ, rgb, b, k))
                if k >= 2:
                    ms[n].append(1e3 * (time.perf_counter() - t0))
    return ms


def _row(ms: list[float], runtime: str, **extra: Any) -> dict[str, Any]:
    return {"p50_ms": pct(ms, 50), "p99_ms": pct(ms, 99), "fps": 1e3 / max(float(np.mean(ms)), 1e-9) if ms else math.nan,
            "frames": len(ms), "runtime": runtime, "threads": 1, **extra}


def scene_vs_eager(scene_ckpt: Path | None, frames, boxes, passes: int = 2) -> dict[str, dict[str, Any]]:
    """The scene expert on its shipped runtime against eager torch, in one process, frame by frame in turn.

    Measured twice: first as the process comes (glibc's default, dynamic mmap threshold: in a process that has
    freed nothing large yet, eager torch pays a page fault per touched page of each fresh activation, as a node
    running ``runtime: torch`` does), then with fixed malloc thresholds (:func:`fix_malloc_thresholds`: eager
    torch's best case; the shipped runtime barely changes). Both ratios are reported; the second is the stricter.
    Call it in a fresh process (:func:`scene_vs_eager_fresh`): the first state depends on what the process did.
    """
    from xen_core.experts import REGISTRY

    ckpt = str(scene_ckpt) if scene_ckpt else None
    pair = {"shipped": REGISTRY["scene"].build(ckpt, threads=1), "eager": REGISTRY["scene"].build(ckpt, threads=1,
                                                                                                  runtime="torch")}
    runtime = str(getattr(getattr(pair["shipped"], "runtime", None), "name", "torch"))
    out: dict[str, dict[str, Any]] = {}
    for label, fixed in ((", glibc malloc defaults", False), (", malloc thresholds fixed", True)):
        if fixed and not fix_malloc_thresholds():
            break
        ms = _timed_updates(pair, frames, boxes, passes)
        out[f"scene{label}"] = _row(ms["shipped"], runtime)
        out[f"scene (eager torch){label}"] = _row(ms["eager"], "torch")
        out[f"scene speed-up vs eager torch (p50 ratio){label}"] = {
            "p50_ms": pct(ms["eager"], 50) / max(pct(ms["shipped"], 50), 1e-9), "p99_ms": math.nan, "fps": math.nan,
            "frames": len(ms["eager"]), "runtime": f"{runtime} / torch, in turn"}
    return out


def scene_vs_eager_fresh(scene_ckpt: Path | None, n_frames: int = 60, timeout: float = 1800.0) -> dict[str, Any]:
    """:func:`scene_vs_eager` in a fresh Python process (the bench's own process has built and freed every model
    for the parameter counts, which puts eager torch's allocator in its fast state), on :func:`demo_frames`."""
    code = ("import json, sys\n"
            "from xen_ros.tools.benchmark import demo_frames, scene_vs_eager\n"
            "f, b = demo_frames(int(sys.argv[2]))\n"
            "print('XEN-BENCH-JSON ' + json.dumps(scene_vs_eager(sys.argv[1] or None, f, b)))\n")
    r = subprocess.run([sys.executable, "-c", code, str(scene_ckpt or ""), str(n_frames)], capture_output=True,
                       text=True, timeout=timeout)
    line = next((ln for ln in r.stdout.splitlines()[::-1] if ln.startswith("XEN-BENCH-JSON ")), None)
    if r.returncode != 0 or line is None:
        raise XenError(f"the scene-vs-eager timing process failed ({r.returncode}): {r.stderr.strip()[-800:]}")
    return json.loads(line.split(" ", 1)[1])


def offline_throughput(scene_ckpt: Path | None, frames, boxes) -> dict[str, dict[str, float]]:
    """Time each registry entry's streaming ``update(frame)`` (experts and baselines) on the same frames; the
    scene expert against eager torch in a fresh process first (:func:`scene_vs_eager_fresh`)."""
    from xen_core.experts import REGISTRY

    out = scene_vs_eager_fresh(scene_ckpt, len(frames))
    for name, spec in REGISTRY.items():
        if name == "scene":
            continue
        s = spec.build(None, threads=1)
        runtime = str(getattr(getattr(s, "runtime", None), "name", "torch"))
        out[name] = _row(_timed_updates({name: s}, frames, boxes)[name], runtime)
    from xen_core.inputs.flow import DISFlow

    flow, t = DISFlow(), []
    for a, b in zip(frames[:-1], frames[1:]):
        t0 = time.perf_counter()
        flow.compute(a, b)
        t.append(1e3 * (time.perf_counter() - t0))
    out["dis_flow"] = _row(t, "opencv")
    return out


def _proc_stats(pid: int) -> tuple[float, int]:
    """(CPU seconds, peak RSS bytes) of a process."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / TICKS
    peak = 0
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                peak = int(line.split()[1]) * 1024
    return cpu, peak


def _thread_cpu(pid: int) -> dict[int, tuple[str, float]]:
    """Name and CPU seconds of each thread of a process (``/proc/PID/task``; a thread that ended is absent)."""
    out = {}
    for t in Path(f"/proc/{pid}/task").iterdir():
        try:
            stat = (t / "stat").read_text()
        except OSError:
            continue
        name = stat[stat.index("(") + 1:stat.rindex(")")]
        fields = stat.rsplit(")", 1)[1].split()
        out[int(t.name)] = (name, (int(fields[11]) + int(fields[12])) / TICKS)
    return out


def busy_threads(before: dict[int, tuple[str, float]], after: dict[int, tuple[str, float]], wall: float,
                 min_share: float = 0.02) -> list[tuple[str, float]]:
    """``(name, CPU percent)`` of each thread that used more than ``min_share`` of a core between two
    :func:`_thread_cpu` readings ``wall`` seconds apart, busiest first: the thread budget, measured (the executor
    threads of ``xen run --single-process`` are named ``xen-executor-K``)."""
    shares = [(name, 100 * (c - before.get(t, ("", 0.0))[1]) / max(wall, 1e-9)) for t, (name, c) in after.items()]
    return sorted(((n, v) for n, v in shares if v > 100 * min_share), key=lambda nv: -nv[1])


def _children(pid: int) -> dict[str, int]:
    """Node name -> pid of the launcher's children (by the module in their command line)."""
    out = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            if ppid != pid:
                continue
            cmd = (d / "cmdline").read_bytes().split(b"\0")
        except (OSError, ValueError, IndexError):
            continue
        args = [c.decode(errors="replace") for c in cmd]
        if FUSION[1] in args:
            out[FUSION[0]] = int(d.name)
        elif TRACKER[1] in args:
            out[TRACKER[0]] = int(d.name)
        elif "--expert" in args and args.index("--expert") + 1 < len(args):
            out[f"{args[args.index('--expert') + 1]}_expert"] = int(d.name)
    return out


def graph_run(params: Path, rate_hz: float, duration: float, frames, boxes, env: dict[str, str],
              startup: float = 90.0, single: bool = False, run_profile: str | None = None,
              tracker: bool = False, executor_threads: int | None = None) -> dict[str, Any]:
    """Start the graph (``single``: ``xen run --single-process``; ``run_profile``: ``--profile``; ``tracker``:
    ``--tracker``, fed images only), feed it live at ``rate_hz`` for ``duration`` s, and measure."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from std_msgs.msg import Float32

    from xen_ros.messages.boxes import boxes_to_cloud
    from xen_ros.messages.diagnostics import msg_to_fusion_state
    from xen_ros.messages.images import camera_info, rgb_to_image
    from xen_ros.messages.boxes import Boxes

    log = tempfile.NamedTemporaryFile("w", prefix="xen-bench-graph-", suffix=".log", delete=False)
    # every expert fused, the scene expert too (the shipped alarm leaves it out): each must keep up
    graph = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params),
                              "--fusion-experts", ",".join(ALL_COLUMNS),
                              *(["--single-process"] if single else ["--no-restart"]),
                              *(["--executor-threads", str(executor_threads)] if single and executor_threads else []),
                              *(["--profile", run_profile] if run_profile else []), *(["--tracker"] if tracker else [])],
                             env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    rclpy.init()
    node = rclpy.create_node("xen_bench_driver")
    arrivals: list[float] = []
    states: list[int] = []
    complete: list[bool] = []
    fresh: list[bool] = []
    stale_cols: list[tuple[str, ...]] = []  # per fused frame: the columns without a fresh score
    diag: dict[str, dict[str, str]] = {}
    node.create_subscription(Float32, "anomaly_score", lambda m: arrivals.append(time.time()), 1000)
    def on_state(msg):
        stamp, st = msg_to_fusion_state(msg)
        if not st.get("fused", True):  # a watchdog heartbeat (fusion blind), not a frame
            return
        states.append(stamp)
        complete.append(len(st.get("contributed", ())) == len(ALL_COLUMNS))
        now_fresh = set(st.get("fresh", st.get("contributed", ())))
        fresh.append(now_fresh >= set(ALL_COLUMNS))
        stale_cols.append(tuple(c for c in ALL_COLUMNS if c not in now_fresh))

    node.create_subscription(DiagnosticArray, "xen/fusion/state", on_state, 1000)

    def on_diag(msg):
        for st in msg.status:
            diag[st.name] = {kv.key: kv.value for kv in st.values}

    node.create_subscription(DiagnosticArray, "diagnostics", on_diag, 100)
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import CameraInfo, Image, PointCloud2

    pub_img = node.create_publisher(Image, "camera/image_raw", qos_profile_sensor_data)
    pub_box = node.create_publisher(PointCloud2, "tracks", 100)
    pub_info = node.create_publisher(CameraInfo, "camera/camera_info", 10)
    result: dict[str, Any] = {"rate_hz": rate_hz, "duration_s": duration,
                              "mode": "single process" if single else "one process per node",
                              "run_profile": run_profile or "none", "tracker": tracker,
                              "input": "video only (tracker node)" if tracker else "video + boxes"}
    wanted = {"fusion", "scene_expert", "interaction_expert", "behavior_expert"} | ({"tracker"} if tracker else set())
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < startup:
            names = {n for n, _ in node.get_node_names_and_namespaces()}
            if wanted <= names:
                break
            if graph.poll() is not None:
                raise XenError(f"the graph exited during start-up; see {log.name}")
            rclpy.spin_once(node, timeout_sec=0.2)
        else:
            raise XenError(f"the graph did not come up in {startup:.0f} s; see {log.name}")
        # Ready = every node reports lifecycle state active in /diagnostics: configured (weights loaded, the
        # scene's runtime compiled and checked) and spinning. The clock starts after that, not at a guess.
        def active() -> set[str]:
            return {n for n in wanted if diag.get(f"xen: {n}", {}).get("lifecycle_state") == "active"}

        while active() != wanted:
            if graph.poll() is not None:
                raise XenError(f"the graph exited during start-up; see {log.name}")
            if time.monotonic() - t0 > startup:
                raise XenError(f"not every node became active in {startup:.0f} s (active: "
                               f"{', '.join(sorted(active())) or 'none'}); see {log.name}")
            rclpy.spin_once(node, timeout_sec=0.2)
        result["ready_after_s"] = time.monotonic() - t0
        time.sleep(3.0)  # and let the first periodic work (diagnostics, discovery of the driver) settle
        pids = {"graph (one process)": graph.pid} if single else _children(graph.pid)
        cpu0 = {n: _proc_stats(p)[0] for n, p in pids.items()}
        threads0 = {n: _thread_cpu(p) for n, p in pids.items()}
        h, w = FRAME_SIZE
        period, k, published, stamps = 1.0 / rate_hz, 0, 0, []
        from tqdm import tqdm

        bar = tqdm(total=int(round(duration * rate_hz)), desc="  live input", unit="frame", mininterval=1.0,
                   leave=False, disable=not sys.stderr.isatty())
        t_start = time.monotonic()
        wall0 = time.time()
        while time.monotonic() - t_start < duration:
            due = t_start + k * period
            while time.monotonic() < due:
                rclpy.spin_once(node, timeout_sec=max(0.0, min(0.005, due - time.monotonic())))
            ns = time.time_ns()
            i = k % len(frames)
            pub_info.publish(camera_info(w, h, ns))
            if not tracker:
                b = Boxes.from_pixels([(tid, x * w, y * h, bw * w, bh * h)
                                       for tid, (x, y, bw, bh) in boxes[i].items()])
                pub_box.publish(boxes_to_cloud(b, ns))
            pub_img.publish(rgb_to_image(frames[i], ns))
            stamps.append(ns)
            published += 1
            k += 1
            bar.update(1)
        bar.close()
        # CPU % is per second of input: the CPU seconds of the whole run (the feed and the drain after it) over
        # the feed's duration, the share of a core a node needs at this input rate (rows before 2026-12-18 01:20
        # divided by the feed + the 5 s drain: 0.8x these for a 20 s feed)
        wall = time.time() - wall0
        t_end = time.monotonic() + 5.0
        while time.monotonic() < t_end:
            rclpy.spin_once(node, timeout_sec=0.05)
        stats = {n: _proc_stats(p) for n, p in pids.items()}
        threads1 = {n: _thread_cpu(p) for n, p in pids.items()}
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_group(graph)
        log.close()
    from xen_core.inputs.timing import RateSubsampler

    sub = RateSubsampler(MODEL_RATE_HZ)
    expected = sum(sub.update(s / 1e9) for s in stamps)
    lat = [1e3 * (a - s / 1e9) for a, s in zip(arrivals, states)]
    # warm-up: the fused frames before the first one with a fresh score from every expert (an expert needs a
    # history before its first score: the scene T_ffp - 1 flows, the behavior expert a whole horizon; in
    # lockstep, where speed plays no part, 10 frames: README). Reported, never dropped from the totals.
    warm = fresh.index(True) if any(fresh) else len(fresh)
    result.update({
        "warmup_frames": warm, "fused_after_warmup": len(fresh) - warm,
        "fused_with_all_fresh_after_warmup": int(sum(fresh[warm:])),
        "not_fresh_after_warmup": {c: sum(c in m for m in stale_cols[warm:]) for c in ALL_COLUMNS},
        "all_fresh_fraction_after_warmup": float(sum(fresh[warm:])) / max(len(fresh) - warm, 1),
        "published": published, "expected_model_frames": expected, "fused": len(states),
        "fused_with_all_experts": int(sum(complete)), "fused_with_all_fresh": int(sum(fresh)),
        "all_fresh_fraction": float(sum(fresh)) / max(len(states), 1),
        "dropped": max(expected - len(states), 0), "drop_ratio": max(expected - len(states), 0) / max(expected, 1),
        "latency_p50_ms": pct(lat, 50), "latency_p99_ms": pct(lat, 99), "latency_max_ms": pct(lat, 100),
        "latency_ms": [round(v, 1) for v in lat], "nodes": {}, "log": log.name,
        "all_experts_fraction": float(sum(complete)) / max(len(states), 1),
        "total_peak_rss_mb": sum(peak for _, peak in stats.values()) / 2**20,
    })
    for name, (cpu, peak) in stats.items():
        d = diag.get(f"xen: {name}", {})
        result["nodes"][name] = {
            "cpu_percent": 100 * (cpu - cpu0.get(name, 0.0)) / max(wall, 1e-9), "peak_rss_mb": peak / 2**20,
            "threads": len(threads1[name]),
            "busy_threads": busy_threads(threads0.get(name, {}), threads1[name], wall),
            **_node_timing(d),
        }
    m = re.search(r"single process \((?:one thread|(\d+) threads)", Path(log.name).read_text(errors="replace"))
    if single:
        result["executor_threads"] = (int(m.group(1)) if m.group(1) else 1) if m else None
    # what each node ran with (single process: one diagnostics status per node all the same)
    result["config"] = {n.removeprefix("xen: "): {k: d[k] for k in ("runtime", "threads", "period") if k in d}
                        for n, d in sorted(diag.items()) if n.startswith("xen: ")}
    fus = diag.get("xen: fusion", {})
    result["config"].setdefault("fusion", {}).update({k: fus[k] for k in ("period_wait", "max_wait") if k in fus})
    if single:  # one process: each node's own timing from its /diagnostics (CPU and RSS are the process's)
        for n, d in sorted(diag.items()):
            if n.startswith("xen: "):
                result["nodes"][n.removeprefix("xen: ")] = {"cpu_percent": math.nan, "peak_rss_mb": math.nan,
                                                            **_node_timing(d)}
    return result


def _node_timing(d: dict[str, str]) -> dict[str, float]:
    """A node's compute p50/p99 from its /diagnostics: the fusion's own ``compute_*`` (its ``latency_*`` is the
    wait for the slowest expert, reported as ``wait_*``), every other node's ``latency_*``: wall time; beside it
    ``cpu_*``, the thread CPU time of the same work (wall minus CPU: waiting for a core or the GIL)."""
    def f(k: str) -> float:
        return float(d.get(k, "nan"))

    cpu = {"cpu_p50_ms": f("cpu_p50_ms"), "cpu_p99_ms": f("cpu_p99_ms")}
    if "compute_p50_ms" in d:
        return {"compute_p50_ms": f("compute_p50_ms"), "compute_p99_ms": f("compute_p99_ms"), **cpu,
                "wait_p50_ms": f("latency_p50_ms"), "wait_p99_ms": f("latency_p99_ms")}
    return {"compute_p50_ms": f("latency_p50_ms"), "compute_p99_ms": f("latency_p99_ms"), **cpu}


def machine() -> dict[str, Any]:
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "host": platform.node()}


def params_for(profile_ckpt: Path | None, workdir: Path, periods: dict[str, int] | None = None) -> Path:
    """A copy of ``config/xen.yaml`` pointing the scene expert and fusion at ``profile_ckpt`` (``periods``:
    ``{expert: period}`` set on the expert nodes, for measuring a multi-rate schedule)."""
    import yaml

    from xen_ros.tools.bag import config_file

    cfg = yaml.safe_load(config_file("xen.yaml").read_text())
    if profile_ckpt is not None:
        cfg["scene_expert"]["ros__parameters"]["checkpoint"] = str(profile_ckpt)
    for node in ("interaction_expert", "behavior_expert"):
        cfg[node]["ros__parameters"].update(image_width=FRAME_SIZE[1], image_height=FRAME_SIZE[0])
    # Live bench: wall-clock stamps, a generous bounded wait so slow experts show as latency, not loss.
    cfg["fusion"]["ros__parameters"]["max_wait"] = 1.0
    for name, k in (periods or {}).items():
        cfg[f"{name}_expert"]["ros__parameters"]["period"] = int(k)
    out = workdir / f"params-{'paper' if profile_ckpt else 'edge'}.yaml"
    out.write_text(yaml.safe_dump(cfg))
    return out


def run_bench(profiles=("edge", "paper"), rates=(10.0, 30.0), duration: float = 20.0,
              out_dir: Path = Path("bench/results"), run_profiles=("edge2",), tracker_rates=(10.0,),
              periods: dict[str, int] | None = None, allow_load: bool = False,
              offline: bool = True) -> dict[str, Any]:
    """The whole bench (module docstring).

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
    report["load_end"] = load_state()
    out_dir.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    (out_dir / f"{stamp}.json").write_text(json.dumps(report, indent=2) + "\n")
    md = markdown(report)
    (out_dir / f"{stamp}.md").write_text(md)
    report["files"] = [str(out_dir / f"{stamp}.json"), str(out_dir / f"{stamp}.md")]
    if plot_latency(report, out_dir / f"{stamp}.png"):
        report["files"].append(str(out_dir / f"{stamp}.png"))
    return report


def plot_latency(report: dict[str, Any], path: Path, target_ms: float = 200.0) -> bool:
    """The end-to-end latency of every graph row as a distribution (empirical CDF, image stamp ->
    ``/anomaly_score``), with the issue-18 target and each row's share of fused frames fresh from every expert.
    Returns False when there is no graph row."""
    rows = [(prof, g) for prof, e in report["profiles"].items() for g in e["graph"] if g.get("latency_ms")]
    if not rows:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for prof, g in rows:
        lat = np.sort(np.asarray(g["latency_ms"], float))
        ax.step(lat, np.arange(1, len(lat) + 1) / len(lat), where="post",
                label=f"{prof}, {g['mode']}, {g['input']}, {g['rate_hz']:g} Hz: p99 {pct(lat, 99):.0f} ms, "
                      f"{100 * g.get('all_fresh_fraction', 0):.1f} % fresh")
    ax.axvline(target_ms, color="k", ls="--", lw=1, label=f"target p99 {target_ms:g} ms")
    ax.set_xlabel("end-to-end latency, image stamp -> /anomaly_score (ms)")
    ax.set_ylabel("fraction of fused frames")
    ax.set_ylim(0, 1.01)
    ax.grid(alpha=0.3)
    ls = report.get("load_start") or {}
    ax.set_title(f"xen bench {report['time']}, load {ls.get('per_core', float('nan')):.2f} per core at the start",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def _f(v: float, nd: int = 1) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{nd}f}"


def _config(g: dict[str, Any]) -> str:
    """``scene: openvino/1 thread/period 1; ...`` of one graph row."""
    parts = []
    for n, c in sorted(g.get("config", {}).items()):
        bits = [c[k] if k == "runtime" else f"{k} {c[k]}" for k in ("runtime", "threads", "period", "period_wait",
                                                                     "max_wait") if k in c]
        if bits:
            parts.append(f"{n.removesuffix('_expert')}: {'/'.join(bits)}")
    if g.get("executor_threads"):
        parts.append(f"executor: {g['executor_threads']} thread{'s' if g['executor_threads'] > 1 else ''}")
    return "; ".join(parts) or "-"


def markdown(report: dict[str, Any]) -> str:
    m = report["machine"]
    lines = []
    ls = report.get("load_start")
    if ls and ls.get("warning"):
        lines += [f"> **WARNING: NOT A QUIET MACHINE.** {ls['warning']}. Do not quote these numbers as the speed "
                  "of xen.", ""]
    load = ""
    if ls:
        le = report.get("load_end") or {}
        load = (f" Load average at the start {' '.join(f'{v:.2f}' for v in ls['loadavg'])} "
                f"({ls['per_core']:.2f} per core), at the end "
                f"{' '.join(f'{v:.2f}' for v in le.get('loadavg', []))}.")
    lines += [f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}; {report['time']}.{load}", ""]
    lines += ["| model | profile | params | paper params | FLOPs | paper FLOPs |", "|---|---|---|---|---|---|"]
    from xen_core.complexity import format_count as _fmt

    for r in report["models"]:
        lines.append(f"| {r['model']} | {r.get('profile') or '-'} | {_fmt(r['params'])} | {_fmt(r.get('paper_params'))} "
                     f"| {_fmt(r.get('flops'))} | {_fmt(r.get('paper_flops'))} |")
    for prof, e in report["profiles"].items():
        lines += ["", f"### Profile `{prof}`", "", "Offline scoring (one process, 640x480):", "",
                  "| stage | runtime | threads | p50 ms | p99 ms | frames/s |", "|---|---|---|---|---|---|"]
        for k, v in e["offline"].items():
            lines.append(f"| {k} | {v.get('runtime', '-')} | {v.get('threads', '-')} | "
                         f"{_f(v['p50_ms'], 2 if 'speed-up' in k else 1)} | "
                         f"{_f(v['p99_ms'])} | {_f(v['fps'])} |")
        lines += ["", "Graph (live 640x480 input, model rate 10 Hz; 'fresh' = every fused column has a fresh score,"
                      " a slow expert's stays fresh for its period; warm-up = the fused frames before the first with"
                      " every expert fresh (history the experts need, 10 frames in lockstep), counted in every"
                      " total; fusion: compute / wait for the slowest expert):",
                  "",
                  "| mode | profile | input | rate | runtime/threads/period | e2e p50 ms | e2e p99 ms | fused / expected "
                  "| all 4 this frame | all 4 fresh | warm-up frames | all 4 fresh after warm-up | dropped "
                  "| total peak RSS MB | node: compute wall p50/p99 ms, CPU p50 ms; process: CPU %, peak RSS MB, busy "
                  "threads (name, % of a core) |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for g in e["graph"]:
            nodes = "; ".join(f"{n}: {_f(v['compute_p50_ms'])}/{_f(v['compute_p99_ms'])}, CPU {_f(v.get('cpu_p50_ms'))}"
                              + (f" (wait {_f(v['wait_p50_ms'])}/{_f(v['wait_p99_ms'])})" if "wait_p50_ms" in v else "")
                              + f", {_f(v['cpu_percent'], 0)}%, {_f(v['peak_rss_mb'], 0)}"
                              + (f", {len(v['busy_threads'])} of {v['threads']} threads busy ("
                                 + ", ".join(f"{n} {c:.0f}%" for n, c in v["busy_threads"]) + ")"
                                 if v.get("threads") else "")
                              for n, v in sorted(g["nodes"].items()))
            lines.append(f"| {g.get('mode', '')} | {g.get('run_profile', 'none')} | {g.get('input', 'video + boxes')} "
                         f"| {g['rate_hz']:g} Hz | {_config(g)} | {_f(g['latency_p50_ms'])} | {_f(g['latency_p99_ms'])} | "
                         f"{g['fused']}/{g['expected_model_frames']} | {g['fused_with_all_experts']} "
                         f"({100 * g.get('all_experts_fraction', 0):.0f}%) | {g.get('fused_with_all_fresh', '-')} "
                         f"({100 * g.get('all_fresh_fraction', 0):.0f}%) | {g.get('warmup_frames', '-')} | "
                         f"{g.get('fused_with_all_fresh_after_warmup', '-')}/{g.get('fused_after_warmup', '-')} "
                         f"({100 * g.get('all_fresh_fraction_after_warmup', 0):.0f}%"
                         + "".join(f"; not fresh: {', '.join(f'{c} {n}' for c, n in nf.items() if n)}"
                                   for nf in [g.get("not_fresh_after_warmup") or {}] if any(nf.values()))
                         + ") | "
                         f"{g['dropped']} ({100 * g['drop_ratio']:.0f}%) | "
                         f"{_f(g.get('total_peak_rss_mb'), 0)} | {nodes} |")
    return "\n".join(lines) + "\n"
