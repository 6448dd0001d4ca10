"""The launcher of ``xen run``: its restart policy with fake node commands (tiny python scripts; no ROS), the
node commands and parameters it builds over the shipped ``config/xen.yaml``, and no node outliving it.

No fixed sleeps: the tests poll for conditions, and check the *scheduled* back-off delays
(``Child.delays``), which the launcher computes, rather than measured times.
"""
from __future__ import annotations

import io
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from harness import FakeBehavior, FakeInteraction, FakeScene, REPO
from xen_ros.tools.launcher import CONFIG_ERROR, Launcher


def _script(tmp: Path, name: str, body: str) -> list[str]:
    path = tmp / f"{name}.py"
    path.write_text(textwrap.dedent(body))
    return [sys.executable, str(path)]


def _launcher(tmp: Path, nodes, **kw) -> tuple[Launcher, io.StringIO, io.StringIO]:
    params = tmp / "params.yaml"
    params.write_text("{}\n")
    out, err = io.StringIO(), io.StringIO()
    kw.setdefault("restart_delay", 0.02)
    kw.setdefault("shutdown_timeout", 5.0)
    return Launcher(params, nodes=nodes, out=out, err=err, **kw), out, err


def _poll(cond, timeout: float = 60.0, what=None) -> None:
    """Wait for ``cond``; ``what()``: the state to show when it is not reached."""
    t_end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > t_end:
            raise AssertionError("condition not reached" + (f": {what()}" if what else ""))
        time.sleep(0.02)


def test_backoff_doubles_and_gives_up_with_last_error(tmp_path):
    crash = _script(tmp_path, "crash", """
        import sys
        print("starting", file=sys.stderr)
        print("RuntimeError: the camera driver vanished", file=sys.stderr)
        sys.exit(1)
    """)
    la, out, err = _launcher(tmp_path, [("crashy", crash)], max_restarts=4, healthy_after=1e9)
    assert la.run() == 1  # every node down for good after crashes
    c = la.children[0]
    assert c.exits == [1] * 5  # first run + 4 restarts
    assert c.delays == pytest.approx([0.02, 0.04, 0.08, 0.16])  # restart_delay * 2**(k-1)
    assert c.given_up
    lines = out.getvalue().splitlines()
    give_up = [ln for ln in lines if "giving up" in ln]
    assert len(give_up) == 1
    assert "crashy" in give_up[0] and "last error: RuntimeError: the camera driver vanished" in give_up[0]
    assert "exited with status 1; restarting in 0.02 s (restart 1/4)" in out.getvalue()
    assert "restarting in 0.16 s (restart 4/4)" in out.getvalue()
    assert err.getvalue().count("starting") == 5  # the node's stderr passes through


def test_backoff_is_capped():
    la = Launcher.__new__(Launcher)
    la.restart_delay, la.max_backoff = 1.0, 10.0
    assert [la.backoff(k) for k in range(1, 7)] == [1.0, 2.0, 4.0, 8.0, 10.0, 10.0]


def test_config_error_is_reported_once_and_not_restarted(tmp_path):
    bad = _script(tmp_path, "bad", """
        import sys
        print("scene_expert: error: /no/such.pt: no such checkpoint", file=sys.stderr)
        sys.exit(2)
    """)
    la, out, _ = _launcher(tmp_path, [("scene_expert", bad)])
    assert la.run() == CONFIG_ERROR
    c = la.children[0]
    assert c.exits == [2] and c.delays == []
    reports = [ln for ln in out.getvalue().splitlines() if "exited" in ln]
    assert len(reports) == 1
    assert "configuration error, not restarting" in reports[0]
    assert "last error: scene_expert: error: /no/such.pt: no such checkpoint" in reports[0]


def test_healthy_run_resets_the_backoff(tmp_path):
    # Runs 1, 2 crash at once (well under healthy_after, even on a loaded machine); run 3 runs
    # "healthy" (twice healthy_after) then crashes;
    # runs 4, 5 crash at once; run 6 is a config error (ends the test).
    counter = tmp_path / "count"
    node = _script(tmp_path, "flaky", f"""
        import sys, time
        from pathlib import Path
        p = Path({str(counter)!r})
        k = int(p.read_text()) + 1 if p.exists() else 1
        p.write_text(str(k))
        if k == 3:
            time.sleep(6.0)
        sys.exit(2 if k == 6 else 1)
    """)
    la, out, _ = _launcher(tmp_path, [("flaky", node)], max_restarts=3, healthy_after=3.0)
    assert la.run() == CONFIG_ERROR
    c = la.children[0]
    assert c.exits == [1, 1, 1, 1, 1, 2]
    # without the reset the third delay would be 0.08 and the node given up after run 4
    assert c.delays == pytest.approx([0.02, 0.04, 0.02, 0.04, 0.08])
    assert not c.given_up


def test_other_nodes_keep_running_and_stop_cleanly(tmp_path):
    ready = tmp_path / "ready"
    good = _script(tmp_path, "good", f"""
        import signal, sys, time
        from pathlib import Path
        stop = []
        signal.signal(signal.SIGINT, lambda *_: stop.append(1))
        Path({str(ready)!r}).write_text("up")
        while not stop:
            time.sleep(0.01)
        sys.exit(0)
    """)
    bad = _script(tmp_path, "bad", "import sys; sys.exit(3)\n")
    la, out, _ = _launcher(tmp_path, [("good", good), ("bad", bad)], max_restarts=1)
    result = {}
    t = threading.Thread(target=lambda: result.setdefault("rc", la.run()))
    t.start()
    try:
        _poll(lambda: ready.exists() and la.children[1].given_up)
        assert la.children[0].proc is not None and la.children[0].proc.poll() is None
    finally:
        la.stop()
        t.join(60)
    assert result["rc"] == 0
    assert la.children[0].proc.returncode == 0  # SIGINT reached it: a clean stop
    assert la.children[1].exits == [3, 3]
    assert "all nodes stopped" in out.getvalue()


def test_no_restart_and_bad_options(tmp_path):
    crash = _script(tmp_path, "crash", "import sys; sys.exit(1)\n")
    la, out, _ = _launcher(tmp_path, [("n", crash)], restart=False)
    assert la.run() == 1 and la.children[0].exits == [1]
    assert "not restarting (--no-restart)" in out.getvalue()
    from xen_core.errors import XenError

    with pytest.raises(XenError, match="max-restarts"):
        _launcher(tmp_path, [("n", crash)], max_restarts=-1)


def test_launcher_starts_the_tracker_node_first(tmp_path):
    from xen_ros.tools.launcher import Launcher

    params = tmp_path / "p.yaml"
    params.write_text("{}\n")
    names = [c.name for c in Launcher(params, ["interaction"], tracker=True, env={}).children]
    assert names == ["tracker", "interaction_expert", "fusion"]
    assert [c.name for c in Launcher(params, ["interaction"], env={}).children] == ["interaction_expert", "fusion"]
    cmd = Launcher(params, ["interaction"], tracker=True, env={}).children[0].cmd
    assert cmd[1:3] == ["-m", "xen_ros.nodes.tracker_node"]


# ----------------------------------------------------------------------------------------------- the graph's commands
SHIPPED = REPO / "config" / "xen.yaml"


def _resolved(cmd: list[str], node: str, names: list[str]) -> dict:
    """The values rcl gives node ``node`` for ``names`` from the ``--ros-args`` of ``cmd`` (the real resolution:
    params file, then the overrides, node sections over ``/**``)."""
    rclpy = pytest.importorskip("rclpy")
    from rclpy.node import Node

    ctx = rclpy.Context()
    rclpy.init(args=["x", *cmd[cmd.index("--ros-args"):]], context=ctx)
    try:
        n = Node(node, context=ctx, automatically_declare_parameters_from_overrides=True)
        try:
            return {k: n.get_parameter(k).value for k in names if n.has_parameter(k)}
        finally:
            n.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)


def test_every_option_reaches_its_node_over_the_shipped_yaml(tmp_path):
    """Against the shipped config/xen.yaml: ``--experts interaction,behavior`` gives a fusion that fuses int,beh
    (over the YAML's ``fusion: experts: ffp,str,int,beh``), a plain ``-p`` reaches every node that has it (over
    the YAML's per-node keys), ``-p NODE:NAME:=V`` only that node, ``--use-sim-time`` and ``--managed`` every
    node, ``--fusion-experts`` the fusion."""
    from xen_ros.tools.launcher import graph_commands

    cal = tmp_path / "cal.json"
    cmds = dict(graph_commands(SHIPPED, ["interaction", "behavior"], [
        "-p", f"calibration_file:={cal}", "-p", "max_boxes:=17", "-p", "behavior_expert:pair_timeout:=0.25",
        "-p", "use_sim_time:=true", "-p", "autostart:=false"]))
    assert list(cmds) == ["interaction_expert", "behavior_expert", "fusion"]
    f = _resolved(cmds["fusion"], "fusion", ["experts", "calibration_file", "use_sim_time", "autostart"])
    assert f == {"experts": "int,beh", "calibration_file": str(cal), "use_sim_time": True, "autostart": False}
    i = _resolved(cmds["interaction_expert"], "interaction_expert", ["max_boxes", "pair_timeout", "use_sim_time"])
    b = _resolved(cmds["behavior_expert"], "behavior_expert", ["max_boxes", "pair_timeout"])
    assert i["max_boxes"] == 17 and b["max_boxes"] == 17 and i["use_sim_time"] is True
    assert b["pair_timeout"] == 0.25 and "pair_timeout" not in i
    cmds = dict(graph_commands(SHIPPED, ["scene", "interaction"], [], fusion_experts="ffp,int"))
    assert _resolved(cmds["fusion"], "fusion", ["experts"]) == {"experts": "ffp,int"}
    cmds = dict(graph_commands(SHIPPED, ["interaction"], ["-p", "experts:=int"], tracker=True))
    assert list(cmds) == ["tracker", "interaction_expert", "fusion"]
    assert _resolved(cmds["fusion"], "fusion", ["experts"]) == {"experts": "int"}


@pytest.mark.parametrize("experts,ros_args,fusion,words", [
    (["interaction"], ["-p", "calibraton_file:=x.json"], None, "no xen node has a parameter 'calibraton_file'"),
    (["interaction"], ["-p", "max_wait"], None, "expected -p NAME:=VALUE"),
    (["interaction"], ["-p"], None, "expected -p NAME:=VALUE"),
    (["interaction"], ["-p", "scene_expert:threads:=2"], None, "node 'scene_expert' is not started"),
    (["interaction"], [], "ffp,int", "the scene expert is not started"),
    (["interaction", "behavior"], ["-p", "experts:=SIB"], None, "the scene expert is not started"),
    (["interaction"], ["-p", "experts:=int"], "int", "give the fused experts once"),
    (["interaction"], [], "int,xyz", "xyz"),
])
def test_options_that_cannot_reach_a_node_are_refused_with_one_line(experts, ros_args, fusion, words):
    from xen_core.errors import XenError
    from xen_ros.tools.launcher import graph_commands

    with pytest.raises(XenError) as e:
        graph_commands(SHIPPED, experts, ros_args, fusion)
    assert words in str(e.value) and "\n" not in str(e.value), str(e.value)


def test_every_declared_parameter_is_in_the_shipped_yaml():
    """The refusal of unknown ``-p`` names relies on config/xen.yaml listing every parameter of every node."""
    rclpy = pytest.importorskip("rclpy")
    from xen_ros.nodes.expert_node import GenericExpertNode
    from xen_ros.nodes.fusion_node import FusionNode
    from xen_ros.tools.launcher import ROS_PARAMETERS, known_parameters

    known = known_parameters(SHIPPED)
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        nodes = [GenericExpertNode("scene", scorer=FakeScene(), context=ctx),
                 GenericExpertNode("interaction", scorer=FakeInteraction(), context=ctx),
                 GenericExpertNode("behavior", scorer=FakeBehavior(), context=ctx), FusionNode(context=ctx)]
        for n in nodes:
            have = set().union(*known.values())  # what graph_ros_args accepts
            missing = sorted(set(n._specs) - have - set(ROS_PARAMETERS))
            assert not missing, f"{n.get_name()}: {missing} not in config/xen.yaml"
            n.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)
    import re

    src = (REPO / "xen_ros" / "nodes" / "tracker_node.py").read_text()
    declared = set(re.findall(r'self\.declare(?:_param)?\(\s*"(\w+)"', src))
    assert declared and declared <= known["tracker"] | known["**"], declared - known["tracker"]


def _owner_graph(tmp: Path, env: dict):
    """A real ``Launcher`` (in its own process) of three nodes that arm the parent-death signal as xen's nodes
    do and then ignore SIGINT (the worst case: only the parent-death SIGTERM or the launcher stops them)."""
    import os
    import subprocess

    node = _script(tmp, "node", f"""
        import signal, sys, time
        sys.path.insert(0, {str(REPO)!r})
        from xen_ros.nodes.process import die_with_parent
        die_with_parent()
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        print("node up", flush=True)
        while True:
            time.sleep(0.05)
    """)
    (tmp / "params.yaml").write_text("{}\n")
    code = ("import sys; sys.path.insert(0, %r)\n"
            "from xen_ros.tools.launcher import Launcher\n"
            "la = Launcher(%r, nodes=[('a', %r), ('b', %r), ('c', %r)], shutdown_timeout=1.0)\n"
            "sys.exit(la.run())\n") % (str(REPO), str(tmp / "params.yaml"), node, node, node)
    return subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env)


def _alive(pid: int) -> bool:
    from ros_harness import alive

    return alive(pid)


@pytest.mark.parametrize("sig", ["SIGHUP", "SIGTERM", "SIGINT", "SIGKILL"])
def test_no_node_outlives_the_launcher(tmp_path, sig):
    """SIGHUP (a closed terminal), SIGTERM, SIGINT or SIGKILL of the launcher: no node left after 5 s (none goes on
    running with parent 1)."""
    import os
    import re
    import signal

    env = dict(os.environ, ROS_DOMAIN_ID=os.environ.get("ROS_DOMAIN_ID", "0"))
    proc = _owner_graph(tmp_path, env)
    lines: list[str] = []
    t = threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")), daemon=True)
    t.start()
    try:
        # three processes share one pipe: two lines can arrive joined, so count occurrences, not lines
        _poll(lambda: sum(ln.count("node up") for ln in lines) == 3, 60.0,
              what=lambda: f"launcher alive: {proc.poll() is None}; its output: {lines[-40:]}")
        pids = [int(m) for ln in lines for m in re.findall(r"started \w+ \(pid (\d+)\)", ln)]
        assert len(pids) == 3
        os.kill(proc.pid, getattr(signal, sig))
        proc.wait(30)
        t_end = time.monotonic() + 5.0
        while any(_alive(p) for p in pids) and time.monotonic() < t_end:
            time.sleep(0.05)
        assert not any(_alive(p) for p in pids), f"{sig}: nodes left: {[p for p in pids if _alive(p)]}"
    finally:
        if proc.poll() is None:
            proc.kill()


def test_second_launcher_on_the_same_domain_warns(tmp_path):
    from xen_ros.tools.launcher import graph_lock

    domain = f"graphtest{time.monotonic_ns()}"
    first, holder = graph_lock(domain)
    assert first is not None and holder is None
    try:
        second, holder = graph_lock(domain)
        assert second is None and holder == str(__import__("os").getpid())
        node = _script(tmp_path, "n", "import sys; sys.exit(0)\n")
        la, out, _ = _launcher(tmp_path, [("n", node)], env={"ROS_DOMAIN_ID": domain, "PATH": "/usr/bin:/bin"})
        la.run()
        assert "a xen graph is already running on ROS_DOMAIN_ID" in out.getvalue()
    finally:
        first.close()
    again, _ = graph_lock(domain)  # released with its holder
    assert again is not None
    again.close()


def test_stop_after_a_configuration_error_exits_2(tmp_path):
    """A node had a configuration error, the others run; Ctrl-C stops them: exit 2, not 0."""
    bad = _script(tmp_path, "bad", "import sys; print('fusion: error: bad', file=sys.stderr); sys.exit(2)\n")
    good = _script(tmp_path, "good", """
        import signal, sys, time
        stop = []
        signal.signal(signal.SIGINT, lambda *_: stop.append(1))
        while not stop:
            time.sleep(0.01)
    """)
    la, out, _ = _launcher(tmp_path, [("good", good), ("fusion", bad)])
    result = {}
    th = threading.Thread(target=lambda: result.setdefault("rc", la.run()))
    th.start()
    try:
        _poll(lambda: la.children[1].exits == [2])
    finally:
        la.stop()
        th.join(60)
    assert result["rc"] == CONFIG_ERROR
