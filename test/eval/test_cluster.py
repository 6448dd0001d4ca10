"""A real two-node Ray cluster on this machine: ``xen evaluate --ray-address`` and ``xen calibrate --clips
--ray-address`` run on both nodes and give the serial reports, and the cluster is gone afterwards.

The cluster is started as a user would (docs/scale.md): ``ray start --head`` and a second ``ray start
--address=...``, one CPU each, with the ``ray`` of this Python's environment, each node in a temporary folder
of its own. Only that cluster's processes are stopped (those whose command line names one of its folders, and
their children): ``ray stop`` would stop every Ray instance of the machine.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from harness import demo_frames, folder_bytes, make_clips, without_timing

REPO = Path(__file__).resolve().parents[2]
RAY = Path(sys.executable).with_name("ray")
#: Environment variables of this process that must not reach a child started from another environment.
DROP = ("_ROS_WHEELS_BOOTSTRAP_COMPLETE", "LD_LIBRARY_PATH", "RAY_ADDRESS")
#: Seconds for a node to start and for a command to finish (a loaded 2-core machine); the grace a process of the
#: cluster gets after SIGTERM before SIGKILL (``ray stop`` gives 16 s; the GCS and the autoscaler's monitor do not
#: exit on SIGTERM at all once their raylets are gone, so ``ray stop --force`` kills at once).
START_S, RUN_S, STOP_S = 300, 900, 10


def child_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in DROP}
    env.update(PYTHONPATH=str(REPO), RAY_USAGE_STATS_ENABLED="0", PYTHONUNBUFFERED="1")
    return env


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stat(pid: int) -> tuple[int, str, str] | None:
    """``(ppid, state, start time)`` of a process, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    rest = text[text.rindex(")") + 2:].split()
    return int(rest[1]), rest[0], rest[19]


def cluster_processes(marks: list[str]) -> dict[int, str]:
    """``{pid: start time}`` of the live processes whose command line holds one of ``marks`` (the nodes'
    folders), and of all their descendants (Ray renames its agents and workers: ``ray::IDLE``)."""
    table = {}
    for p in Path("/proc").iterdir():
        if not p.name.isdigit() or int(p.name) == os.getpid():
            continue
        st = _stat(int(p.name))
        try:
            cmd = (p / "cmdline").read_bytes().decode(errors="replace")
        except OSError:
            continue
        if st is not None and st[1] != "Z":
            table[int(p.name)] = (st[0], st[2], cmd)
    found = {pid for pid, (_, _, cmd) in table.items() if any(m in cmd for m in marks)}
    while True:
        kids = {pid for pid, (ppid, _, _) in table.items() if ppid in found} - found
        if not kids:
            break
        found |= kids
    return {pid: table[pid][1] for pid in found}


def _alive(procs: dict[int, str]) -> list[int]:
    out = []
    for pid, start in procs.items():
        st = _stat(pid)
        if st is not None and st[1] != "Z" and st[2] == start:
            out.append(pid)
    return out


@dataclass
class Cluster:
    """Two Ray nodes on this machine (head + one worker node), one CPU each."""

    folders: list[str]
    address: str = ""
    log: list[str] = field(default_factory=list)

    def ray(self, *args: str, timeout: float = START_S) -> str:
        p = subprocess.run([str(RAY), *args], env=child_env(), cwd=self.folders[0], capture_output=True,
                           text=True, timeout=timeout)
        self.log.append(f"$ ray {' '.join(args)}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
        assert p.returncode == 0, self.log[-1]
        return p.stdout

    def start(self) -> None:
        port = free_port()
        common = ["--num-cpus", "1", "--disable-usage-stats", "--object-store-memory", str(100 * 1024 ** 2),
                  "--node-ip-address", "127.0.0.1"]
        self.ray("start", "--head", "--port", str(port), "--temp-dir", self.folders[0], "--include-dashboard=false",
                 "--dashboard-port", str(free_port()), "--dashboard-agent-listen-port", str(free_port()), *common)
        self.address = f"127.0.0.1:{port}"
        self.ray("start", "--address", self.address, "--temp-dir", self.folders[1],
                 "--dashboard-agent-listen-port", str(free_port()), *common)

    def node_ids(self, want: int, timeout: float = START_S) -> list[str]:
        """The alive nodes' ids, once there are ``want`` of them."""
        code = ("import json, ray; ray.init(address=%r, log_to_driver=False); "
                "print(json.dumps(sorted(n['NodeID'] for n in ray.nodes() if n['Alive'])))" % self.address)
        t = time.monotonic()
        while True:
            p = subprocess.run([sys.executable, "-c", code], env=child_env(), cwd=self.folders[0],
                               capture_output=True, text=True, timeout=timeout)
            ids = json.loads(p.stdout.strip().splitlines()[-1]) if p.returncode == 0 and p.stdout.strip() else []
            if len(ids) >= want:
                return ids
            assert time.monotonic() - t < timeout, f"{len(ids)} of {want} Ray nodes up: {p.stderr[-2000:]}"
            time.sleep(2)

    def stop(self) -> list[int]:
        """SIGTERM every process of this cluster, SIGKILL what is left after :data:`STOP_S`; returns the pids of
        this cluster still running after that (none expected)."""
        procs = cluster_processes(self.folders)
        for pid in procs:
            with _ignored():
                os.kill(pid, signal.SIGTERM)
        t = time.monotonic()
        while _alive(procs) and time.monotonic() - t < STOP_S:
            time.sleep(0.2)
        for pid in _alive(procs):
            with _ignored():
                os.kill(pid, signal.SIGKILL)
        t = time.monotonic()
        while (_alive(procs) or cluster_processes(self.folders)) and time.monotonic() - t < 10:
            time.sleep(0.2)
        return sorted(set(_alive(procs)) | set(cluster_processes(self.folders)))


class _ignored:
    def __enter__(self):
        return self

    def __exit__(self, kind, *_):
        return kind is ProcessLookupError


@pytest.fixture()
def cluster():
    """A started two-node cluster; stopped (and its folders removed) also when the test fails."""
    pytest.importorskip("ray", reason="Ray is the optional extra xen[scale] (scripts/setup.sh installs it)")
    if not RAY.is_file():
        pytest.skip(f"no ray executable next to {sys.executable}")
    folders = [tempfile.mkdtemp(prefix="xc-h-"), tempfile.mkdtemp(prefix="xc-w-")]  # short: Ray's socket paths
    c = Cluster(folders)
    try:
        c.start()
        yield c
    finally:
        left = c.stop()
        for d in folders:
            shutil.rmtree(d, ignore_errors=True)
    assert not left, f"processes of the test's Ray cluster left running: {left}"


def xen(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", *args], env=child_env(), cwd=cwd, capture_output=True,
                       text=True, timeout=RUN_S)
    assert p.returncode == 0, f"xen {' '.join(args)}: {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-3000:]}"
    return p


@pytest.mark.slow
def test_two_node_cluster_evaluate_and_calibrate_equal_serial(cluster, tmp_path):
    """The shipped checkpoints and detector on four tiny clips, one of road frames without tracks (``--tracks
    auto``: its front-end tracks are made on a worker of the cluster)."""
    root = make_clips(tmp_path / "clips", n=4)
    (root / "c02" / "tracks.csv").unlink()
    demo_frames(root / "c02")
    nodes = cluster.node_ids(2)
    assert len(nodes) == 2
    ev = ["evaluate", "--dataset", str(root), "--format", "clips", "--tracks", "auto", "--variants", "S,SIB",
          "--no-progress"]
    xen(*ev, "-o", str(tmp_path / "serial"), "--threads", "1", cwd=tmp_path)
    xen(*ev, "-o", str(tmp_path / "cluster"), "--workers", "2", "--ray-address", cluster.address, cwd=tmp_path)
    assert without_timing(tmp_path / "cluster" / "report.json") == without_timing(tmp_path / "serial" / "report.json")
    assert (tmp_path / "cluster" / "scores.csv").read_bytes() == (tmp_path / "serial" / "scores.csv").read_bytes()
    assert folder_bytes(tmp_path / "cluster" / "tracks") == folder_bytes(tmp_path / "serial" / "tracks")
    made = folder_bytes(tmp_path / "cluster" / "tracks")
    assert list(made) == ["c02.tracks.csv"] and len(made["c02.tracks.csv"].splitlines()) > 10
    timing = json.loads((tmp_path / "cluster" / "report.json").read_text())["timing"]
    # one single-CPU actor per single-CPU node: both nodes scored clips
    assert sorted(timing["nodes"]) == nodes and sum(timing["nodes"].values()) == 4, timing["nodes"]
    assert timing["clips"]["c02"]["tracks_made"] and timing["clips"]["c02"]["node"] in nodes
    cal = ["calibrate", "--clips", str(root), "--no-progress", "--tracks", "auto"]
    xen(*cal, "-o", str(tmp_path / "a.json"), "--threads", "1", "--save-scores", str(tmp_path / "a.csv"), cwd=tmp_path)
    p = xen(*cal, "-o", str(tmp_path / "b.json"), "--save-scores", str(tmp_path / "b.csv"), "--workers", "2",
            "--ray-address", cluster.address, cwd=tmp_path)
    assert "xen calibrate: scored 4 clip(s) on 2 Ray node(s), front-end tracks made for 1" in p.stdout, p.stdout
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text()
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert folder_bytes(tmp_path / "b.tracks") == folder_bytes(tmp_path / "a.tracks")
    before = cluster_processes(cluster.folders)
    assert len(before) >= 4, before  # two raylets, the GCS, their agents: what stop() must find
    assert cluster.stop() == []
    assert cluster_processes(cluster.folders) == {}
