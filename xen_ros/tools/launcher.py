"""``xen run``: start the xen graph without ``ros2 launch``, one process per node.

* Every node runs as ``python -m xen_ros.<node>_node --ros-args --params-file
  PARAMS`` in its own session, so a terminal Ctrl-C reaches only the launcher,
  which forwards SIGINT to every node, waits ``shutdown_timeout`` seconds, then
  escalates to SIGTERM and SIGKILL.
* A node that dies is reported (``[xen run] interaction_expert (pid N) exited
  with status S; restarting``) and restarted after ``restart_delay`` seconds.
* The fusion node is told which experts run (``-p experts:=...``) unless the
  params file or ``--fusion-experts`` says otherwise.
* ``FASTRTPS_DEFAULT_PROFILES_FILE`` is set to ``config/fastdds_shm.xml`` (the
  32 MB shared-memory segment) when the user has not set it.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence, TextIO

from xen_core.errors import XenError

#: Expert name on the command line -> (node name, module, scores fused).
EXPERT_NODES = {
    "scene": ("scene_expert", "xen_ros.nodes.scene_node", ("ffp", "str")),
    "interaction": ("interaction_expert", "xen_ros.nodes.interaction_node", ("int",)),
    "behavior": ("behavior_expert", "xen_ros.nodes.behavior_node", ("beh",)),
}
FUSION = ("fusion", "xen_ros.nodes.fusion_node")
#: The track front-end node (``xen run --tracker``): camera in, the box cloud on ``tracks`` out.
TRACKER = ("tracker", "xen_ros.nodes.tracker_node")


def stop_group(proc: subprocess.Popen, timeout: float = 20.0) -> None:
    """Ctrl-C a process started with ``start_new_session=True`` (and its children); kill it after ``timeout``."""
    if proc.poll() is not None:
        return
    os.killpg(proc.pid, signal.SIGINT)
    try:
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def parse_expert_nodes(text: str) -> list[str]:
    names = [t.strip() for t in text.split(",") if t.strip()]
    bad = [n for n in names if n not in EXPERT_NODES]
    if bad or not names:
        raise XenError(f"unknown expert node(s) {','.join(bad) or '(none)'}; choose from {','.join(EXPERT_NODES)}")
    return [n for n in EXPERT_NODES if n in names]


@dataclass
class Child:
    name: str
    cmd: list[str]
    proc: subprocess.Popen | None = None
    restarts: int = 0
    due: float = 0.0  # restart time (monotonic) after a death
    exits: list[int] = field(default_factory=list)


class Launcher:
    """Start, watch, restart and stop the xen nodes.

    Args:
        params: The params YAML (``config/xen.yaml`` by default).
        experts: Expert nodes to run (fusion always runs).
        ros_args: Extra ``--ros-args`` arguments for every node (e.g. ``-p use_sim_time:=true``).
        restart: Restart nodes that die.
        restart_delay: Seconds before a restart.
        max_restarts: Give up on a node after this many restarts (None: never).
        shutdown_timeout: Seconds to wait after SIGINT before SIGTERM (and again before SIGKILL).
        fusion_experts: Override of the fusion's ``experts`` (default: the scores of ``experts``).
        out: Where the launcher reports.
        tracker: Also run the ``tracker`` node (detector + tracker), so that a camera topic alone feeds the
            box experts.
    """

    def __init__(self, params: str | Path, experts: Sequence[str] = tuple(EXPERT_NODES), ros_args: Sequence[str] = (),
                 restart: bool = True, restart_delay: float = 1.0, max_restarts: int | None = None,
                 shutdown_timeout: float = 5.0, fusion_experts: str | None = None, out: TextIO = sys.stdout,
                 env: dict | None = None, tracker: bool = False) -> None:
        self.params = Path(params)
        if not self.params.is_file():
            raise XenError(f"{self.params}: no such params file")
        self.restart, self.restart_delay, self.max_restarts = restart, restart_delay, max_restarts
        self.shutdown_timeout = shutdown_timeout
        self.out = out
        self.env = dict(os.environ if env is None else env)
        from xen_ros.tools.bag import ensure_fastdds_profile

        self.profile = ensure_fastdds_profile(self.env)
        # Four processes share the CPU: torch's OpenMP workers must sleep, not spin, when idle, or a
        # waiting node steals the cores of a computing one. The user's own setting wins.
        self.env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
        base = ["--ros-args", "--params-file", str(self.params), *ros_args]
        scores = fusion_experts or ",".join(s for e in experts for s in EXPERT_NODES[e][2])
        self.children = [Child(EXPERT_NODES[e][0], [sys.executable, "-m", EXPERT_NODES[e][1], *base])
                         for e in experts]
        if tracker:
            self.children.insert(0, Child(TRACKER[0], [sys.executable, "-m", TRACKER[1], *base]))
        self.children.append(Child(FUSION[0], [sys.executable, "-m", FUSION[1], *base, "-p", f"experts:={scores}"]))
        self.stopping = False

    def say(self, text: str) -> None:
        print(f"[xen run] {text}", file=self.out, flush=True)

    def start(self, c: Child) -> None:
        c.proc = subprocess.Popen(c.cmd, env=self.env, start_new_session=True)
        self.say(f"started {c.name} (pid {c.proc.pid})")

    def _on_signal(self, signum: int, _frame) -> None:
        self.stopping = True

    def run(self) -> int:
        """Run until SIGINT/SIGTERM; returns 0 on a clean shutdown, 1 if a node had to be killed."""
        old = {s: signal.signal(s, self._on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            if self.profile:
                self.say(f"Fast DDS profile {self.profile}")
            for c in self.children:
                self.start(c)
            while not self.stopping:
                self.poll()
                time.sleep(0.1)
            return self.shutdown()
        finally:
            for s, h in old.items():
                signal.signal(s, h)

    def poll(self) -> None:
        now = time.monotonic()
        for c in self.children:
            if c.proc is None:
                if c.due and now >= c.due and not self.stopping:
                    c.due = 0.0
                    c.restarts += 1
                    self.start(c)
                continue
            rc = c.proc.poll()
            if rc is None:
                continue
            c.exits.append(rc)
            pid = c.proc.pid
            c.proc = None
            if self.restart and (self.max_restarts is None or c.restarts < self.max_restarts):
                self.say(f"{c.name} (pid {pid}) exited with status {rc}; restarting in {self.restart_delay:g} s")
                c.due = now + self.restart_delay
            else:
                self.say(f"{c.name} (pid {pid}) exited with status {rc}; not restarting")

    def shutdown(self) -> int:
        self.say("shutting down")
        live = [c for c in self.children if c.proc is not None and c.proc.poll() is None]
        for c in live:
            _signal(c.proc, signal.SIGINT)
        forced = False
        for sig in (signal.SIGTERM, signal.SIGKILL):
            t_end = time.monotonic() + self.shutdown_timeout
            while time.monotonic() < t_end and any(c.proc.poll() is None for c in live):
                time.sleep(0.05)
            rest = [c for c in live if c.proc.poll() is None]
            if not rest:
                break
            forced = True
            for c in rest:
                self.say(f"{c.name} did not stop; sending {signal.Signals(sig).name}")
                _signal(c.proc, sig)
        for c in live:
            try:
                c.proc.wait(timeout=self.shutdown_timeout)
            except subprocess.TimeoutExpired:
                forced = True
        self.say("all nodes stopped")
        return 1 if forced else 0


def _signal(proc: subprocess.Popen, sig: int) -> None:
    try:
        proc.send_signal(sig)
    except ProcessLookupError:
        pass
