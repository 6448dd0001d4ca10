"""One live graph row of the bench: start the graph as ``xen run`` does, feed it 640x480 input at a rate from a
driver node, read its processes in ``/proc`` around the feed and compute the row's metrics (:func:`graph_run`)."""
from __future__ import annotations

import math
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import IO, Any

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import FUSED_COLUMNS
from xen_ros.tools.benchmark.inputs import FRAME_SIZE
from xen_ros.tools.benchmark.report import pct
from xen_ros.tools.benchmark.system import busy_threads, proc_stats, thread_cpu
from xen_ros.tools.launcher import FUSION, TRACKER, stop_group

#: The fused score columns (a frame "has every expert" when all are fresh).
ALL_COLUMNS = FUSED_COLUMNS


def graph_command(params: Path, single: bool = False, run_profile: str | None = None, tracker: bool = False,
                  executor_threads: int | None = None) -> list[str]:
    """The ``xen run`` command line of a row (the options of :func:`graph_run`)."""
    # every expert fused, the scene expert too (the shipped alarm leaves it out): each must keep up
    return [sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params),
            "--fusion-columns", ",".join(ALL_COLUMNS),
            *(["--single-process"] if single else ["--no-restart"]),
            *(["--executor-threads", str(executor_threads)] if single and executor_threads else []),
            *(["--profile", run_profile] if run_profile else []), *(["--tracker"] if tracker else [])]


def start_graph(command: list[str], env: dict[str, str]) -> tuple[subprocess.Popen, IO[str]]:
    """Start ``command`` in a session of its own, its output to a log file that is kept (the row names it)."""
    log = tempfile.NamedTemporaryFile("w", prefix="xen-bench-graph-", suffix=".log", delete=False)
    graph = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    return graph, log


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


def sample(pids: dict[str, int]) -> tuple[dict[str, tuple[float, int]], dict[str, dict[int, tuple[str, float]]]]:
    """``({name: (CPU seconds, peak RSS bytes)}, {name: {thread: (name, CPU seconds)}})`` of processes now."""
    return {n: proc_stats(p) for n, p in pids.items()}, {n: thread_cpu(p) for n, p in pids.items()}


class DriverNode:
    """The bench's own ROS node: publishes the live input and records what the graph sends back.

    Attributes:
        arrivals: Wall time of each ``/anomaly_score`` received.
        states: Stamp of each fused frame's fusion state (a watchdog heartbeat is not a frame).
        complete: Per fused frame: every fused column contributed.
        fresh: Per fused frame: every fused column has a fresh score.
        stale_cols: Per fused frame: the columns without a fresh score.
        diag: The latest ``/diagnostics`` key-values of every status name.
    """

    def __init__(self) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Float32

        from xen_ros.messages.diagnostics import msg_to_fusion_state

        self._rclpy, self._fusion_state = rclpy, msg_to_fusion_state
        rclpy.init()
        self.node = node = rclpy.create_node("xen_bench_driver")
        self.arrivals: list[float] = []
        self.states: list[int] = []
        self.complete: list[bool] = []
        self.fresh: list[bool] = []
        self.stale_cols: list[tuple[str, ...]] = []
        self.diag: dict[str, dict[str, str]] = {}
        node.create_subscription(Float32, "anomaly_score", lambda m: self.arrivals.append(time.time()), 1000)
        node.create_subscription(DiagnosticArray, "xen/fusion/state", self._on_state, 1000)
        node.create_subscription(DiagnosticArray, "diagnostics", self._on_diag, 100)
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import CameraInfo, Image, PointCloud2

        self.pub_img = node.create_publisher(Image, "camera/image_raw", qos_profile_sensor_data)
        self.pub_box = node.create_publisher(PointCloud2, "tracks", 100)
        self.pub_info = node.create_publisher(CameraInfo, "camera/camera_info", 10)

    def _on_state(self, msg) -> None:
        stamp, st = self._fusion_state(msg)
        if not st.get("fused", True):  # a watchdog heartbeat (fusion blind), not a frame
            return
        self.states.append(stamp)
        self.complete.append(len(st.get("contributed", ())) == len(ALL_COLUMNS))
        now_fresh = set(st.get("fresh", st.get("contributed", ())))
        self.fresh.append(now_fresh >= set(ALL_COLUMNS))
        self.stale_cols.append(tuple(c for c in ALL_COLUMNS if c not in now_fresh))

    def _on_diag(self, msg) -> None:
        for st in msg.status:
            self.diag[st.name] = {kv.key: kv.value for kv in st.values}

    def spin_once(self, timeout: float) -> None:
        self._rclpy.spin_once(self.node, timeout_sec=timeout)

    def wait_active(self, graph: subprocess.Popen, wanted: set[str], startup: float, log: str) -> float:
        """Spin until every node of ``wanted`` is up, then until each reports lifecycle state ``active`` in
        ``/diagnostics`` (configured: weights loaded, the scene's runtime compiled and checked; and spinning), so
        that the clock starts after that, not at a guess. Returns the seconds it took.

        Raises:
            XenError: The graph exited, or did not come up or become active within ``startup`` s.
        """
        t0 = time.monotonic()
        while time.monotonic() - t0 < startup:
            names = {n for n, _ in self.node.get_node_names_and_namespaces()}
            if wanted <= names:
                break
            if graph.poll() is not None:
                raise XenError(f"the graph exited during start-up; see {log}")
            self.spin_once(0.2)
        else:
            raise XenError(f"the graph did not come up in {startup:.0f} s; see {log}")

        def active() -> set[str]:
            return {n for n in wanted if self.diag.get(f"xen: {n}", {}).get("lifecycle_state") == "active"}

        while active() != wanted:
            if graph.poll() is not None:
                raise XenError(f"the graph exited during start-up; see {log}")
            if time.monotonic() - t0 > startup:
                raise XenError(f"not every node became active in {startup:.0f} s (active: "
                               f"{', '.join(sorted(active())) or 'none'}); see {log}")
            self.spin_once(0.2)
        return time.monotonic() - t0

    def feed(self, frames, boxes, rate_hz: float, duration: float, tracker: bool) -> tuple[int, list[int], float]:
        """Publish the frames in turn at ``rate_hz`` for ``duration`` s, stamped with the wall clock: camera info,
        the boxes (not with ``tracker``: video only), the image.

        Returns:
            ``(published, stamps in ns, wall seconds of the feed)``.
        """
        from tqdm import tqdm

        from xen_ros.messages.boxes import Boxes, boxes_to_cloud
        from xen_ros.messages.images import camera_info, rgb_to_image

        h, w = FRAME_SIZE
        interval_s, k, published, stamps = 1.0 / rate_hz, 0, 0, []
        bar = tqdm(total=int(round(duration * rate_hz)), desc="  live input", unit="frame", mininterval=1.0,
                   leave=False, disable=not sys.stderr.isatty())
        t_start = time.monotonic()
        wall0 = time.time()
        while time.monotonic() - t_start < duration:
            due = t_start + k * interval_s
            while time.monotonic() < due:
                self.spin_once(max(0.0, min(0.005, due - time.monotonic())))
            ns = time.time_ns()
            i = k % len(frames)
            self.pub_info.publish(camera_info(w, h, ns))
            if not tracker:
                b = Boxes.from_pixels([(tid, x * w, y * h, bw * w, bh * h)
                                       for tid, (x, y, bw, bh) in boxes[i].items()])
                self.pub_box.publish(boxes_to_cloud(b, ns))
            self.pub_img.publish(rgb_to_image(frames[i], ns))
            stamps.append(ns)
            published += 1
            k += 1
            bar.update(1)
        bar.close()
        return published, stamps, time.time() - wall0

    def drain(self, seconds: float) -> None:
        """Spin for ``seconds`` more: the scores of the last frames arrive."""
        t_end = time.monotonic() + seconds
        while time.monotonic() < t_end:
            self.spin_once(0.05)

    def close(self) -> None:
        self.node.destroy_node()
        self._rclpy.try_shutdown()


def _frame_metrics(d: DriverNode, stamps: list[int], published: int, stats: dict[str, tuple[float, int]],
                   log: str) -> dict[str, Any]:
    """The row's fused frames (warm-up, freshness, drops), its end-to-end latency and its total peak RSS; ``nodes``
    is left empty for the per-node rows."""
    from xen_core.inputs.timing import RateSubsampler

    sub = RateSubsampler(MODEL_RATE_HZ)
    expected = sum(sub.update(s / 1e9) for s in stamps)
    lat = [1e3 * (a - s / 1e9) for a, s in zip(d.arrivals, d.states)]
    fresh, states, complete = d.fresh, d.states, d.complete
    # warm-up: the fused frames before the first one with a fresh score from every expert (an expert needs a
    # history before its first score: the scene T_ffp - 1 flows, the behavior expert a whole horizon; in
    # lockstep, where speed plays no part, 10 frames: README). Reported, never dropped from the totals.
    warm = fresh.index(True) if any(fresh) else len(fresh)
    return {
        "warmup_frames": warm, "fused_after_warmup": len(fresh) - warm,
        "fused_with_all_fresh_after_warmup": int(sum(fresh[warm:])),
        "not_fresh_after_warmup": {c: sum(c in m for m in d.stale_cols[warm:]) for c in ALL_COLUMNS},
        "all_fresh_fraction_after_warmup": float(sum(fresh[warm:])) / max(len(fresh) - warm, 1),
        "published": published, "expected_model_frames": expected, "fused": len(states),
        "fused_with_all_experts": int(sum(complete)), "fused_with_all_fresh": int(sum(fresh)),
        "all_fresh_fraction": float(sum(fresh)) / max(len(states), 1),
        "dropped": max(expected - len(states), 0), "drop_ratio": max(expected - len(states), 0) / max(expected, 1),
        "latency_p50_ms": pct(lat, 50), "latency_p99_ms": pct(lat, 99), "latency_max_ms": pct(lat, 100),
        "latency_ms": [round(v, 1) for v in lat], "nodes": {}, "log": log,
        "all_experts_fraction": float(sum(complete)) / max(len(states), 1),
        "total_peak_rss_mb": sum(peak for _, peak in stats.values()) / 2**20,
    }


def _process_rows(stats: dict[str, tuple[float, int]], cpu0: dict[str, float],
                  threads0: dict[str, dict[int, tuple[str, float]]], threads1: dict[str, dict[int, tuple[str, float]]],
                  wall: float, diag: dict[str, dict[str, str]]) -> dict[str, dict[str, Any]]:
    """Per process of the graph: its CPU percent per second of input, peak RSS, threads and the busy ones, and the
    compute time of the node it runs (from its /diagnostics)."""
    out = {}
    for name, (cpu, peak) in stats.items():
        d = diag.get(f"xen: {name}", {})
        out[name] = {
            "cpu_percent": 100 * (cpu - cpu0.get(name, 0.0)) / max(wall, 1e-9), "peak_rss_mb": peak / 2**20,
            "threads": len(threads1[name]),
            "busy_threads": busy_threads(threads0.get(name, {}), threads1[name], wall),
            **_node_timing(d),
        }
    return out


def _executor_threads(log: str) -> int | None:
    """The executor threads ``xen run --single-process`` says it runs on in its log (None: not said)."""
    m = re.search(r"single process \((?:one thread|(\d+) threads)", Path(log).read_text(errors="replace"))
    return (int(m.group(1)) if m.group(1) else 1) if m else None


def _node_config(diag: dict[str, dict[str, str]]) -> dict[str, dict[str, str]]:
    """What each node ran with (``runtime``, ``threads``, ``period``; the fusion's ``period_wait``, ``max_wait``),
    from its /diagnostics (single process: one status per node all the same)."""
    config = {n.removeprefix("xen: "): {k: d[k] for k in ("runtime", "threads", "period") if k in d}
              for n, d in sorted(diag.items()) if n.startswith("xen: ")}
    fus = diag.get("xen: fusion", {})
    config.setdefault("fusion", {}).update({k: fus[k] for k in ("period_wait", "max_wait") if k in fus})
    return config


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


def graph_run(params: Path, rate_hz: float, duration: float, frames, boxes, env: dict[str, str],
              startup: float = 90.0, single: bool = False, run_profile: str | None = None,
              tracker: bool = False, executor_threads: int | None = None) -> dict[str, Any]:
    """Start the graph (``single``: ``xen run --single-process``; ``run_profile``: ``--profile``; ``tracker``:
    ``--tracker``, fed images only), feed it live at ``rate_hz`` for ``duration`` s, and measure.

    In steps: :func:`start_graph`; the :class:`DriverNode` waits until every node is active, plus 3 s, feeds the
    input and drains 5 s; the graph's processes are read in /proc (:func:`sample`) before the feed and after the
    drain; the row is what the driver recorded (:func:`_frame_metrics`) and the per-process readings.
    """
    graph, log = start_graph(graph_command(params, single, run_profile, tracker, executor_threads), env)
    driver = DriverNode()
    result: dict[str, Any] = {"rate_hz": rate_hz, "duration_s": duration,
                              "mode": "single process" if single else "one process per node",
                              "run_profile": run_profile or "none", "tracker": tracker,
                              "input": "video only (tracker node)" if tracker else "video + boxes"}
    wanted = {"fusion", "scene_expert", "interaction_expert", "behavior_expert"} | ({"tracker"} if tracker else set())
    try:
        result["ready_after_s"] = driver.wait_active(graph, wanted, startup, log.name)
        time.sleep(3.0)  # and let the first periodic work (diagnostics, discovery of the driver) settle
        pids = {"graph (one process)": graph.pid} if single else _children(graph.pid)
        before, threads0 = sample(pids)
        # CPU % is per second of input: the CPU seconds of the whole run (the feed and the drain after it) over
        # the feed's duration, the share of a core a node needs at this input rate (docs/ros.md)
        published, stamps, wall = driver.feed(frames, boxes, rate_hz, duration, tracker)
        driver.drain(5.0)
        stats, threads1 = sample(pids)
    finally:
        driver.close()
        stop_group(graph)
        log.close()
    cpu0 = {n: cpu for n, (cpu, _) in before.items()}
    result.update(_frame_metrics(driver, stamps, published, stats, log.name))
    result["nodes"].update(_process_rows(stats, cpu0, threads0, threads1, wall, driver.diag))
    if single:
        result["executor_threads"] = _executor_threads(log.name)
    result["config"] = _node_config(driver.diag)
    if single:  # one process: each node's own timing from its /diagnostics (CPU and RSS are the process's)
        for n, d in sorted(driver.diag.items()):
            if n.startswith("xen: "):
                result["nodes"][n.removeprefix("xen: ")] = {"cpu_percent": math.nan, "peak_rss_mb": math.nan,
                                                            **_node_timing(d)}
    return result
