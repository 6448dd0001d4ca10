"""``xen bench`` (xen_ros/tools/benchmark.py): the quiet-machine check, the row labels, the busy threads, the
scorers timed in turn, the malloc thresholds, the latency plots. No timing is asserted here (speed targets live in
bench/)."""
from __future__ import annotations

import numpy as np
import pytest

from harness import REPO
from xen_core.errors import XenError


def test_bench_refuses_a_loaded_machine_or_warns_loudly(monkeypatch):
    import os

    from xen_ros.tools import benchmark as b

    cores = os.cpu_count() or 1
    monkeypatch.setattr(os, "getloadavg", lambda: (1.6 * cores, 1.0, 1.0))
    with pytest.raises(XenError, match=r"above 1\.5 per core.*--allow-load"):
        b.check_load()
    st = b.check_load(allow=True)
    assert st["per_core"] == pytest.approx(1.6) and "above 1.5 per core" in st["warning"]
    md = b.markdown({"machine": {"cpu": "x", "cores": cores, "python": "3"}, "time": "t", "load_start": st,
                     "load_end": b.load_state(), "models": [], "profiles": {}})
    assert md.startswith("> **WARNING: NOT A QUIET MACHINE.**")
    monkeypatch.setattr(os, "getloadavg", lambda: (1.4 * cores, 1.0, 1.0))
    assert "warning" not in b.check_load()


def test_bench_rows_name_runtime_threads_period_and_profile():
    from xen_ros.tools import benchmark as b
    from xen_ros.tools.benchmark.driver import _node_timing

    g = {"mode": "one process per node", "run_profile": "edge2", "input": "video only (tracker node)",
         "rate_hz": 10.0, "latency_p50_ms": 50.0, "latency_p99_ms": 90.0, "fused": 99, "expected_model_frames": 100,
         "fused_with_all_experts": 50, "all_experts_fraction": 0.5, "fused_with_all_fresh": 97,
         "all_fresh_fraction": 0.97, "warmup_frames": 2, "fused_after_warmup": 97,
         "fused_with_all_fresh_after_warmup": 95, "all_fresh_fraction_after_warmup": 95 / 97,
         "not_fresh_after_warmup": {"ffp": 0, "str": 0, "int": 2, "beh": 1}, "dropped": 1, "drop_ratio": 0.01, "total_peak_rss_mb": 900.0,
         "config": {"scene_expert": {"runtime": "openvino", "threads": "1", "period": "2"},
                    "fusion": {"period_wait": "1"}},
         "nodes": {"fusion": {"cpu_percent": 3.0, "peak_rss_mb": 80.0, "threads": 12,
                              "busy_threads": [("python3", 2.5)], **_node_timing(
             {"compute_p50_ms": "0.4", "compute_p99_ms": "0.9", "latency_p50_ms": "105", "latency_p99_ms": "900",
              "cpu_p50_ms": "0.3", "cpu_p99_ms": "0.8"})},
                   "tracker": {"cpu_percent": 35.0, "peak_rss_mb": 300.0, **_node_timing(
                       {"latency_p50_ms": "47.5", "latency_p99_ms": "59.4", "cpu_p50_ms": "35.1"})}}}
    md = b.markdown({"machine": {"cpu": "x", "cores": 2, "python": "3"}, "time": "t", "models": [],
                     "profiles": {"edge": {"offline": {"scene": {"p50_ms": 1.0, "p99_ms": 2.0, "fps": 3.0,
                                                                 "runtime": "openvino", "threads": 1}},
                                           "graph": [g]}}})
    row = next(line for line in md.splitlines() if line.startswith("| one process"))
    assert "| edge2 | video only (tracker node) | 10 Hz | fusion: period_wait 1; scene: openvino/threads 1/period 2 |" in row
    assert "97 (97%)" in row and "fusion: 0.4/0.9, CPU 0.3 (wait 105.0/900.0), 3%, 80, 1 of 12 threads busy (python3 2%)" in row
    # wall time (latency_*) beside the thread CPU time of the same work (cpu_*): cost apart from contention
    assert "tracker: 47.5/59.4, CPU 35.1, 35%, 300" in row
    assert "| 2 | 95/97 (98%; not fresh: int 2, beh 1) |" in row  # warm-up counted, and shown apart
    assert "| scene | openvino | 1 |" in md
    single = dict(g, mode="single process", executor_threads=2)
    md = b.markdown({"machine": {"cpu": "x", "cores": 2, "python": "3"}, "time": "t", "models": [],
                     "profiles": {"edge": {"offline": {}, "graph": [single]}}})
    row = next(line for line in md.splitlines() if line.startswith("| single process"))
    assert "scene: openvino/threads 1/period 2; executor: 2 threads |" in row


def test_busy_threads_counts_the_threads_that_used_a_core_share():
    from xen_ros.tools.benchmark import busy_threads
    from xen_ros.tools.benchmark.system import thread_cpu

    before = {1: ("python3", 10.0), 2: ("dds", 5.0), 3: ("x", 1.0)}
    after = {1: ("python3", 14.0), 2: ("dds", 5.1), 3: ("x", 1.0), 4: ("xen-executor-1", 2.0)}
    # 10 s: 40 %, 1 %, 0 %, and a thread started since at 20 %
    assert busy_threads(before, after, 10.0) == [("python3", pytest.approx(40.0)), ("xen-executor-1", pytest.approx(20.0))]
    assert [n for n, _ in busy_threads(before, after, 10.0, min_share=0.005)] == ["python3", "xen-executor-1", "dds"]
    import os

    me = thread_cpu(os.getpid())
    assert os.getpid() in me and me[os.getpid()][1] >= 0.0  # the main thread's tid is the pid


def test_scorers_timed_in_turn_see_every_frame_in_order_and_alternate_who_goes_first():
    """The scene-vs-eager comparison times two scorers frame by frame in turn (ABBA): each is reset per pass
    and streams every frame in order (its causal state stays right), and neither always runs first."""
    from xen_ros.tools import benchmark

    calls: list[tuple[str, int]] = []

    class Rec:
        def __init__(self, name):
            self.name = name

        def reset(self):
            calls.append((self.name, -1))

        def update(self, frame):
            calls.append((self.name, frame.index))

    frames, boxes = [np.zeros((4, 4, 3), np.uint8)] * 5, [{}] * 5
    ms = benchmark.timed_updates({"a": Rec("a"), "b": Rec("b")}, frames, boxes, passes=2)
    for n in "ab":
        seq = [k for m, k in calls if m == n]
        assert seq == [-1, 0, 1, 2, 3, 4] * 2
        assert len(ms[n]) == 2 * 3  # the first 2 calls of each pass dropped
    first_pass = calls[: len(calls) // 2]
    firsts = ["a" if first_pass.index(("a", f)) < first_pass.index(("b", f)) else "b" for f in range(5)]
    assert firsts == ["a", "b", "a", "b", "a"]


def test_fixed_malloc_thresholds_take_effect_on_glibc():
    """``mallopt`` accepts both thresholds (in a child process: it lasts for the process)."""
    import platform
    import subprocess
    import sys

    if platform.libc_ver()[0] != "glibc":
        pytest.skip("mallopt is glibc's")
    r = subprocess.run([sys.executable, "-c", "from xen_ros.tools.benchmark import fix_malloc_thresholds as f; "
                        "print(f(64 << 20))"], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert r.stdout.strip().splitlines()[-1] == "True", r.stderr[-2000:]


def test_bench_plots_the_latency_of_every_graph_row(tmp_path):
    from xen_ros.tools import benchmark

    g = {"mode": "one process per node", "input": "video + boxes", "rate_hz": 10.0, "latency_ms": [40.0, 50.0, 61.0],
         "all_fresh_fraction": 0.975}
    report = {"time": "now", "load_start": {"per_core": 0.3}, "profiles": {"edge": {"graph": [g]}}}
    assert benchmark.plot_latency(report, tmp_path / "lat.png")
    assert (tmp_path / "lat.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not benchmark.plot_latency({"time": "now", "profiles": {"edge": {"graph": []}}}, tmp_path / "none.png")
    assert not (tmp_path / "none.png").exists()
