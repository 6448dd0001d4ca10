"""Offline timing of every scorer: streaming ``update`` wall time on the bench's frames, the scene expert's
shipped runtime against eager torch in a fresh process (glibc's malloc defaults, then fixed thresholds), and
the optical flow."""
from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_ros.tools.benchmark.report import pct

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


def timed_updates(scorers: dict[str, Any], frames, boxes, passes: int = 1) -> dict[str, list[float]]:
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
    """An offline row: p50 / p99 ms and frames per second of the ``update`` times ``ms``."""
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
        ms = timed_updates(pair, frames, boxes, passes)
        out[f"scene{label}"] = _row(ms["shipped"], runtime)
        out[f"scene (eager torch){label}"] = _row(ms["eager"], "torch")
        out[f"scene speed-up vs eager torch (p50 ratio){label}"] = {
            "p50_ms": pct(ms["eager"], 50) / max(pct(ms["shipped"], 50), 1e-9), "p99_ms": math.nan, "fps": math.nan,
            "frames": len(ms["eager"]), "runtime": f"{runtime} / torch, in turn"}
    return out


def scene_vs_eager_fresh(scene_ckpt: Path | None, n_frames: int = 60, timeout: float = 1800.0) -> dict[str, Any]:
    """:func:`scene_vs_eager` in a fresh Python process (the bench's own process has built and freed every model
    for the parameter counts, which puts eager torch's allocator in its fast state), on
    :func:`xen_ros.tools.benchmark.inputs.demo_frames`."""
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
        out[name] = _row(timed_updates({name: s}, frames, boxes)[name], runtime)
    from xen_core.inputs.flow import DISFlow

    flow, t = DISFlow(), []
    for a, b in zip(frames[:-1], frames[1:]):
        t0 = time.perf_counter()
        flow.compute(a, b)
        t.append(1e3 * (time.perf_counter() - t0))
    out["dis_flow"] = _row(t, "opencv")
    return out

