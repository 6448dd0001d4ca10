"""What the bench reads of the machine: its description, its load (the quiet-machine check) and, from ``/proc``,
the CPU time and peak memory of a process and the CPU time of each of its threads."""
from __future__ import annotations

import os
import platform
from pathlib import Path
from typing import Any

from xen_core.errors import XenError

TICKS = os.sysconf("SC_CLK_TCK")
#: ``xen bench`` refuses to run above this 1-minute load average per core (``--allow-load`` measures anyway).
LOAD_LIMIT_PER_CORE = 1.5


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


def machine() -> dict[str, Any]:
    """The CPU model, cores, Python version and host name of this machine."""
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "host": platform.node()}


def proc_stats(pid: int) -> tuple[float, int]:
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


def thread_cpu(pid: int) -> dict[int, tuple[str, float]]:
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
    :func:`thread_cpu` readings ``wall`` seconds apart, busiest first: the thread budget, measured (the executor
    threads of ``xen run --single-process`` are named ``xen-executor-K``)."""
    shares = [(name, 100 * (c - before.get(t, ("", 0.0))[1]) / max(wall, 1e-9)) for t, (name, c) in after.items()]
    return sorted(((n, v) for n, v in shares if v > 100 * min_share), key=lambda nv: -nv[1])
