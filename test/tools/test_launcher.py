"""``xen run``'s restart policy with fake node commands (tiny python scripts; no ROS).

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


def _poll(cond, timeout: float = 60.0) -> None:
    t_end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > t_end:
            raise AssertionError("condition not reached")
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
