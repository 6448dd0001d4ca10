"""``xen run``'s command line: an option that cannot work is refused with one line before any node starts."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from harness import REPO


def _cli(*args: str, env: dict | None = None, timeout: float = 120) -> subprocess.CompletedProcess:
    e = dict(os.environ if env is None else env)
    e["PYTHONPATH"] = os.pathsep.join([str(REPO), e.get("PYTHONPATH", "")])
    return subprocess.run([sys.executable, "-m", "xen_ros.cli", "run", *args], capture_output=True, text=True,
                          timeout=timeout, env=e)


@pytest.mark.parametrize("args,words", [
    (["--experts", "interaction", "--ros-args", "-p", "no_such:=1"], "no xen node has a parameter"),
    (["--single-process", "--max-restarts", "3"], "--max-restarts: no effect with --single-process"),
    (["--single-process", "--no-restart"], "--no-restart: no effect with --single-process"),
    (["--shutdown-timeout", "-1"], "--shutdown-timeout must be >= 0"),
    (["--restart-delay", "-1"], "--restart-delay must be >= 0"),
    (["--experts", "lidar"], "unknown expert"),
    (["--params", "/no/such.yaml"], "no such params file"),
])
def test_xen_run_refuses_bad_options_before_starting_anything(args, words):
    r = _cli(*args)
    assert r.returncode != 0 and words in r.stderr, (r.stdout, r.stderr)
    assert "started" not in r.stdout
