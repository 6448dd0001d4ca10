"""Eager torch's scene ``update`` and glibc's malloc: the reference of the 2x target depends on the process's history.

Three measurements of the eager-torch ``SceneScorer.update`` (shipped checkpoint, one thread, the bundled clip's
640x480 frames), five passes each, in one process:

1. as the process comes, with the shipped (OpenVINO) scorer built beside it;
2. after the shipped scorer is deleted (a large free raises glibc's dynamic mmap threshold);
3. (``--fixed``, a second process) with the thresholds fixed from the start
   (:func:`xen_ros.tools.benchmark.fix_malloc_thresholds`).

Prints p50 ms per pass and the process's minor page faults; asserts nothing (``docs/runtime.md``, "eager torch's
allocator").

    python bench/bench_eager_malloc.py
"""
from __future__ import annotations

import gc
import subprocess
import sys

import numpy as np


def passes(scorer, frames, boxes, n: int = 5) -> list[float]:
    """p50 ms of ``n`` passes over the frames (``xen bench``'s timing loop, one scorer)."""
    from xen_ros.tools.benchmark import timed_updates

    return [round(float(np.median(timed_updates({"s": scorer}, frames, boxes)["s"])), 1) for _ in range(n)]


def minflt() -> int:
    return int(open("/proc/self/stat").read().rsplit(")", 1)[1].split()[7])


def main() -> None:
    from xen_core.experts import REGISTRY
    from xen_ros.tools.benchmark import demo_frames, fix_malloc_thresholds

    fixed = "--fixed" in sys.argv
    if fixed:
        fix_malloc_thresholds()
    frames, boxes = demo_frames(60)
    eager = REGISTRY["scene"].build(None, threads=1, runtime="torch")
    shipped = REGISTRY["scene"].build(None, threads=1)
    label = "thresholds fixed" if fixed else "glibc default"
    print(f"{label}: eager, shipped scorer alive: {passes(eager, frames, boxes)} ms; minor faults {minflt()}",
          flush=True)
    del shipped
    gc.collect()
    print(f"{label}: eager, shipped scorer deleted: {passes(eager, frames, boxes)} ms; minor faults {minflt()}",
          flush=True)
    if not fixed:
        subprocess.run([sys.executable, __file__, "--fixed"], check=True)


if __name__ == "__main__":
    main()
