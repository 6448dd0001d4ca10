"""``xen run``: start the xen graph without ``ros2 launch``, one process per node.

* Every expert runs as ``python -m xen_ros.nodes.expert_node --expert NAME --ros-args --params-file
  PARAMS`` (the registry entry ``NAME`` of ``xen_core.experts``), the fusion as
  ``python -m xen_ros.nodes.fusion_node ...``, each in
  its own session, so a terminal Ctrl-C reaches only the launcher, which forwards SIGINT to every
  node, waits ``shutdown_timeout`` seconds, then escalates to SIGTERM and SIGKILL.
* Restart policy (a bad config must not crash-loop forever, once a second):

  - exit status 2 is a **configuration error** (a node's ``XenError``: bad checkpoint, bad
    parameter): it is reported once, with the node's last error line, and **never restarted**
    (restarting cannot fix a config file);
  - any other non-zero status (a crash, a signal) is restarted with exponential back-off,
    ``restart_delay * 2**(k-1)`` seconds before the k-th restart in a row (1, 2, 4, 8, ... s),
    capped at ``max_backoff``; after ``max_restarts`` restarts in a row the launcher gives up on
    that node with one line naming it and its last error line;
  - a node that ran ``healthy_after`` seconds or longer before it died is a fresh failure: its
    back-off and restart count start again from the first step;
  - exit status 0 (the node stopped by itself) is reported and not restarted.

  When no node is left running or waiting for a restart, the launcher exits: 2 if a node had a
  configuration error, else 1.
* Each node's stderr passes through the launcher (line by line, unchanged), which keeps the last
  non-empty line for its reports.
* Every option reaches the node it names: a plain ``--ros-args -p NAME:=V`` is rewritten into
  ``-p NODE:NAME:=V`` for every node of the graph, so that it beats the per-node keys of the params file
  (rcl applies a node's own section after ``/**``, whatever the order on the command line); the fusion's
  ``experts`` (from ``--experts`` or ``--fusion-experts``) is passed the same way. A ``-p`` that names no
  parameter of the params file (or a node that is not started), a malformed one, or fused experts whose
  expert node is not started, is refused with one line before anything starts (:func:`graph_ros_args`).
* The launcher owns its children: each node sets ``PR_SET_PDEATHSIG`` (SIGTERM) on itself as it starts
  (``XEN_PARENT_PID``, :func:`xen_ros.nodes.process.die_with_parent`), so a SIGKILL of ``xen run`` stops every
  node; SIGHUP (a closed terminal), SIGTERM and SIGINT shut the graph down cleanly. While it runs, ``xen run``
  holds a lock per ``ROS_DOMAIN_ID`` (:func:`graph_lock`): a second ``xen run`` on the same domain warns that a
  graph is already running there.
* After a node's configuration error, the exit status stays 2 even when the user stops the rest with Ctrl-C.
* ``FASTRTPS_DEFAULT_PROFILES_FILE`` is set to ``config/fastdds_shm.xml`` (the 32 MB
  shared-memory segment) when the user has not set it.
"""
from __future__ import annotations

import fcntl
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence, TextIO

from xen_core.errors import XenError
from xen_core.experts import FUSED_EXPERTS

#: The module of the one generic expert node (``--expert NAME`` picks the registry entry).
EXPERT_MODULE = "xen_ros.nodes.expert_node"
FUSION = ("fusion", "xen_ros.nodes.fusion_node")
#: The track front-end node (``xen run --tracker``): camera in, the box cloud on ``tracks`` out.
TRACKER = ("tracker", "xen_ros.nodes.tracker_node")
#: The overlay node (``xen run --overlay``): the camera image with boxes, score trace and alarm on ``xen/overlay``.
OVERLAY = ("overlay", "xen_ros.nodes.overlay_node")


def expert_command(name: str) -> list[str]:
    """The command line of the expert node ``name`` (a name of ``xen_core.experts.REGISTRY``)."""
    return [sys.executable, "-m", EXPERT_MODULE, "--expert", name]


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
    """``scene,interaction`` -> the registry names of those ensemble experts, in registry order."""
    from xen_core.experts import fused_experts, parse_expert_names

    if not [n for n in text.split(",") if n.strip()]:
        raise XenError(f"no expert given; choose from {','.join(s.name for s in fused_experts())}")
    names = {s.name for s in parse_expert_names(text)}
    return [s.name for s in fused_experts() if s.name in names]


#: Parameters every ROS node has (rclpy), beside those of the params file.
ROS_PARAMETERS = ("use_sim_time", "start_type_description_service")


def known_parameters(*params_files: str | Path) -> dict[str, set[str]]:
    """``{section: parameter names}`` of YAML params files (``/**`` and one section per node)."""
    import yaml

    out: dict[str, set[str]] = {}
    for f in params_files:
        try:
            d = yaml.safe_load(Path(f).read_text()) or {}
        except (OSError, yaml.YAMLError) as e:
            raise XenError(f"{f}: cannot read the params file: {str(e).splitlines()[0]}") from None
        if not isinstance(d, dict):
            raise XenError(f"{f}: a params file is a mapping of node names")
        for node, sec in d.items():
            p = (sec or {}).get("ros__parameters") if isinstance(sec, dict) else None
            out.setdefault(str(node).lstrip("/"), set()).update(p or {})
    return out


def graph_ros_args(ros_args: Sequence[str], nodes: Sequence[str], known: dict[str, set[str]]) -> list[str]:
    """The ``--ros-args`` of every node of the graph, with each ``-p`` made to reach the node(s) it names.

    ``-p NAME:=V`` becomes ``-p NODE:NAME:=V`` for every node of ``nodes`` (a node-named override beats the
    params file's per-node keys; a plain one does not), ``-p NODE:NAME:=V`` stays as it is; every other
    argument (``-r``, ``--params-file``, ``--log-level``...) passes unchanged.

    Args:
        ros_args: The user's ``--ros-args`` arguments.
        nodes: Node names of the graph.
        known: :func:`known_parameters` of the params files in use.

    Raises:
        XenError: A malformed ``-p``, an unknown node, or a parameter that no node of the params files has.
    """
    every = set(ROS_PARAMETERS).union(*known.values()) if known else set(ROS_PARAMETERS)
    out: list[str] = []
    it = iter(list(ros_args))
    for a in it:
        if a not in ("-p", "--param"):
            out.append(a)
            continue
        rule = next(it, None)
        if rule is None or ":=" not in rule:
            raise XenError(f"--ros-args {a} {rule or ''}: expected {a} NAME:=VALUE (or NODE:NAME:=VALUE)".replace(
                "  ", " "))
        name, value = rule.split(":=", 1)
        node, _, pname = name.rpartition(":")
        if not pname:
            raise XenError(f"--ros-args {a} {rule}: no parameter name")
        if not (pname in every or pname.startswith("qos_overrides.")):
            raise XenError(f"--ros-args {a} {rule}: no xen node has a parameter {pname!r} (the params file "
                           "lists them all)")
        if node:
            if node.lstrip("/") not in nodes:
                raise XenError(f"--ros-args {a} {rule}: node {node!r} is not started (nodes: {', '.join(nodes)})")
            out += [a, rule]
        else:
            for n in nodes:
                out += [a, f"{n}:{pname}:={value}"]
    return out


def check_fusion_experts(columns: str, experts: Sequence[str]) -> str:
    """``columns`` (the fusion's ``experts``: a list or a variant) checked against the started expert nodes.

    Raises:
        XenError: A column whose expert node is not started (the fusion would wait for it forever).
    """
    from xen_core.experts import expert_of_column
    from xen_core.fusion.kalman import parse_experts

    cols = parse_experts(columns)
    missing = sorted({expert_of_column(c).name for c in cols} - set(experts))
    if missing:
        raise XenError(f"the fusion would fuse {','.join(cols)} but the {', '.join(missing)} expert is not "
                       f"started (--experts {','.join(experts)})")
    return ",".join(cols)


def _fusion_experts_arg(ros_args: Sequence[str]) -> str | None:
    """The value of a ``-p [fusion:]experts:=V`` among ``ros_args`` (the last one), else None."""
    found = None
    for a, b in zip(ros_args, list(ros_args)[1:]):
        if a in ("-p", "--param") and ":=" in b:
            name, value = b.split(":=", 1)
            if name in ("experts", "fusion:experts"):
                found = value
    return found


def graph_lock(domain: str | None = None):
    """Take the lock of ``xen run`` on this ROS domain; None (and the pid of its holder) when it is taken.

    An ``flock`` on ``<tmp>/xen-run-<uid>-domain-<id>.lock``: released by the kernel when the holder dies,
    however it dies, so a killed launcher never leaves a stale lock.

    Returns:
        ``(file, None)`` with the lock held (keep the file open), or ``(None, holder pid text)``.
    """
    import tempfile

    domain = domain if domain is not None else os.environ.get("ROS_DOMAIN_ID", "0")
    path = Path(tempfile.gettempdir()) / f"xen-run-{os.getuid()}-domain-{domain or '0'}.lock"
    f = open(path, "a+")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.seek(0)
        holder = f.read().strip()
        f.close()
        return None, holder
    f.seek(0)
    f.truncate()
    f.write(str(os.getpid()))
    f.flush()
    return f, None


#: Exit status of a node's configuration error (``XenError`` in ``spin_node``): never restarted.
CONFIG_ERROR = 2


@dataclass
class Child:
    """One node process and its restart state."""

    name: str
    cmd: list[str]
    proc: subprocess.Popen | None = None
    restarts: int = 0  # restarts in a row since the last healthy run
    due: float = 0.0  # restart time (monotonic) after a death; 0: none pending
    started: float = 0.0  # monotonic start time of the running process
    exits: list[int] = field(default_factory=list)
    delays: list[float] = field(default_factory=list)  # scheduled back-off of every restart
    given_up: bool = False
    last_error: str = ""  # last non-empty stderr line
    reader: threading.Thread | None = None


def graph_commands(params: str | Path, experts: Sequence[str], ros_args: Sequence[str] = (),
                   fusion_experts: str | None = None, tracker: bool = False,
                   overlay: bool = False) -> list[tuple[str, list[str]]]:
    """``[(node name, command line)]`` of the graph, every option checked (:func:`graph_ros_args`).

    Raises:
        XenError: An option that would not reach its node (one line saying why).
    """
    from xen_core.experts import get
    from xen_ros.tools.install import config_file

    specs = [get(e) for e in experts]
    names = ([TRACKER[0]] if tracker else []) + [s.node for s in specs] + [FUSION[0]] + \
        ([OVERLAY[0]] if overlay else [])
    files = [Path(params)] + [Path(b) for a, b in zip(ros_args, list(ros_args)[1:]) if a == "--params-file"]
    try:
        files.append(config_file("xen.yaml"))
    except XenError:
        pass
    args = graph_ros_args(ros_args, names, known_parameters(*files))
    in_args = _fusion_experts_arg(ros_args)
    if fusion_experts and in_args is not None:
        raise XenError("give the fused experts once: --fusion-experts or --ros-args -p experts:=, not both")
    from xen_core.experts import alarm_columns

    scores = check_fusion_experts(fusion_experts or in_args or ",".join(alarm_columns(specs)),
                                  [s.name for s in specs])
    base = ["--ros-args", "--params-file", str(params), *args]
    out = [(s.node, [*expert_command(s.name), *base]) for s in specs]
    if tracker:
        out.insert(0, (TRACKER[0], [sys.executable, "-m", TRACKER[1], *base]))
    # node-named, after the user's: the fusion fuses what runs, whatever the params file's fusion section says
    out.append((FUSION[0], [sys.executable, "-m", FUSION[1], *base, "-p", f"{FUSION[0]}:experts:={scores}"]))
    if overlay:
        out.append((OVERLAY[0], [sys.executable, "-m", OVERLAY[1], *base]))
    return out


class Launcher:
    """Start, watch, restart (with back-off) and stop the xen nodes.

    Args:
        params: The params YAML (``config/xen.yaml`` by default).
        experts: Expert nodes to run (fusion always runs).
        ros_args: Extra ``--ros-args`` arguments for every node (e.g. ``-p use_sim_time:=true``).
        restart: Restart nodes that crash.
        restart_delay: Seconds before the first restart; doubled for each further restart in a row.
        max_restarts: Give up on a node after this many restarts in a row (None: never).
        shutdown_timeout: Seconds to wait after SIGINT before SIGTERM (and again before SIGKILL).
        fusion_experts: Override of the fusion's ``experts`` (default: the scores of ``experts`` in the shipped
            alarm, :func:`xen_core.experts.alarm_columns`).
        out: Where the launcher reports.
        env: Environment of the nodes (default: ``os.environ``).
        max_backoff: Upper bound of a restart delay (s).
        healthy_after: A node that ran this long (s) before dying starts its back-off afresh.
        nodes: ``[(name, command)]`` to run instead of the xen nodes (tests, custom graphs).
        err: Where the nodes' stderr lines go (default: ``sys.stderr``).
        tracker: Also run the ``tracker`` node (detector + tracker), so that a camera topic alone feeds the
            box experts.
        overlay: Also run the ``overlay`` node (``xen/overlay``: what xen sees, for rviz / Foxglove).
    """

    def __init__(self, params: str | Path, experts: Sequence[str] = FUSED_EXPERTS,
                 ros_args: Sequence[str] = (),
                 restart: bool = True, restart_delay: float = 1.0, max_restarts: int | None = 5,
                 shutdown_timeout: float = 20.0, fusion_experts: str | None = None, out: TextIO = sys.stdout,
                 env: dict | None = None, max_backoff: float = 60.0, healthy_after: float = 30.0,
                 nodes: Sequence[tuple[str, Sequence[str]]] | None = None, err: TextIO | None = None,
                 tracker: bool = False, overlay: bool = False) -> None:
        self.params = Path(params)
        if not self.params.is_file():
            raise XenError(f"{self.params}: no such params file")
        if max_restarts is not None and max_restarts < 0:
            raise XenError(f"--max-restarts must be >= 0, got {max_restarts}")
        if not restart_delay >= 0:
            raise XenError(f"--restart-delay must be >= 0, got {restart_delay}")
        self.restart, self.restart_delay, self.max_restarts = restart, restart_delay, max_restarts
        self.max_backoff, self.healthy_after = max_backoff, healthy_after
        self.shutdown_timeout = shutdown_timeout
        self.out = out
        self.err = err
        self.env = dict(os.environ if env is None else env)
        from xen_ros.tools.install import ensure_fastdds_profile

        self.profile = ensure_fastdds_profile(self.env)
        # Four processes share the CPU: torch's OpenMP workers must sleep, not spin, when idle, or a
        # waiting node steals the cores of a computing one. The user's own setting wins.
        self.env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
        self.env["XEN_PARENT_PID"] = str(os.getpid())  # each node dies with the launcher (PR_SET_PDEATHSIG)
        if nodes is not None:
            self.children = [Child(name, list(cmd)) for name, cmd in nodes]
        else:
            self.children = [Child(n, cmd) for n, cmd in graph_commands(self.params, experts, ros_args,
                                                                         fusion_experts, tracker, overlay)]
        self.stopping = False
        self._lock = threading.Lock()

    def say(self, text: str) -> None:
        with self._lock:
            print(f"[xen run] {text}", file=self.out, flush=True)

    def start(self, c: Child) -> None:
        c.last_error = ""
        c.proc = subprocess.Popen(c.cmd, env=self.env, start_new_session=True, stderr=subprocess.PIPE)
        c.started = time.monotonic()
        c.reader = threading.Thread(target=self._pump, args=(c, c.proc), daemon=True, name=f"stderr-{c.name}")
        c.reader.start()
        self.say(f"started {c.name} (pid {c.proc.pid})")

    def _pump(self, c: Child, proc: subprocess.Popen) -> None:
        """Copy a node's stderr to ours line by line, remembering its last non-empty line."""
        err = self.err if self.err is not None else sys.stderr
        for raw in iter(proc.stderr.readline, b""):
            line = raw.decode(errors="replace")
            if line.strip():
                c.last_error = line.strip()
            with self._lock:
                err.write(line)
                err.flush()
        proc.stderr.close()

    def _on_signal(self, signum: int, _frame) -> None:
        self.stopping = True

    def config_failed(self) -> bool:
        """A node exited with a configuration error (its last exit)."""
        return any(c.exits and c.exits[-1] == CONFIG_ERROR for c in self.children)

    def stop(self) -> None:
        """Ask :meth:`run` to shut the graph down (what SIGINT / SIGTERM do)."""
        self.stopping = True

    def backoff(self, k: int) -> float:
        """Seconds before the k-th restart in a row (k >= 1): ``restart_delay * 2**(k-1)``, capped."""
        return min(self.restart_delay * 2.0 ** (k - 1), self.max_backoff)

    def run(self) -> int:
        """Run until SIGINT/SIGTERM/SIGHUP (or :meth:`stop`), or until no node is left to run.

        Returns:
            0 after a clean shutdown; 1 if a node had to be killed, or if every node is down for good
            after crashes; 2 if a node had a configuration error (also when the rest is stopped by a signal).
        """
        in_main = threading.current_thread() is threading.main_thread()
        sigs = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
        old = {s: signal.signal(s, self._on_signal) for s in sigs} if in_main else {}
        lock, holder = graph_lock(self.env.get("ROS_DOMAIN_ID", "0"))
        if lock is None:
            self.say(f"warning: a xen graph is already running on ROS_DOMAIN_ID "
                     f"{self.env.get('ROS_DOMAIN_ID', '0')} (xen run pid {holder or '?'}); this one runs beside it "
                     "(stop it, or set another ROS_DOMAIN_ID)")
        try:
            if self.profile:
                self.say(f"Fast DDS profile {self.profile}")
            for c in self.children:
                self.start(c)
            while not self.stopping:
                self.poll()
                if not any(c.proc is not None or c.due for c in self.children):
                    self.say("no node left running; exiting")
                    return CONFIG_ERROR if self.config_failed() else 1
                time.sleep(0.05)
            rc = self.shutdown()
            return CONFIG_ERROR if self.config_failed() else rc
        finally:
            if lock is not None:
                lock.close()
            for c in self.children:
                if c.reader is not None:
                    c.reader.join(timeout=self.shutdown_timeout)
            for s, h in old.items():
                signal.signal(s, h)

    def poll(self) -> None:
        """Reap dead nodes, schedule their restarts (back-off) or give up, and start those due."""
        now = time.monotonic()
        for c in self.children:
            if c.proc is None:
                if c.due and now >= c.due and not self.stopping:
                    c.due = 0.0
                    self.start(c)
                continue
            rc = c.proc.poll()
            if rc is None:
                continue
            if c.reader is not None:
                c.reader.join(timeout=1.0)  # the last lines of stderr, for the report
            c.exits.append(rc)
            pid = c.proc.pid
            c.proc = None
            what = f"{c.name} (pid {pid}) exited with status {rc}"
            last = f"; last error: {c.last_error}" if c.last_error else ""
            if now - c.started >= self.healthy_after:
                c.restarts = 0  # it ran healthy for a while: a fresh failure
            if self.stopping:
                continue
            if rc == 0:
                self.say(f"{what} (stopped by itself); not restarting")
            elif rc == CONFIG_ERROR:
                self.say(f"{what}: configuration error, not restarting (fix the config and start again){last}")
            elif not self.restart:
                self.say(f"{what}; not restarting (--no-restart){last}")
            elif self.max_restarts is not None and c.restarts >= self.max_restarts:
                c.given_up = True
                self.say(f"giving up on {c.name}: {what} after {c.restarts} restart(s) in a row{last}")
            else:
                c.restarts += 1
                delay = self.backoff(c.restarts)
                c.delays.append(delay)
                c.due = now + delay
                self.say(f"{what}; restarting in {delay:g} s (restart {c.restarts}"
                         + (f"/{self.max_restarts}" if self.max_restarts is not None else "") + f"){last}")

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
