"""The CLI's module level stays light: building the whole ``xen`` parser imports none of torch,
scipy, numpy, matplotlib, cv2, rclpy (``xen --help`` must start fast), and the defaults that
``--help`` shows without importing their owners equal the owners' values."""
from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

HEAVY = ("torch", "scipy", "numpy", "matplotlib", "cv2", "rclpy", "rosbags")


def _probe(code: str) -> set[str]:
    r = subprocess.run([sys.executable, "-c", code + f"; import sys; print(','.join(m for m in {HEAVY!r} "
                        "if m in sys.modules))"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return {m for m in r.stdout.strip().split(",") if m}


def test_import_cli_is_light():
    assert _probe("import xen_ros.cli") == set()


def test_building_every_parser_is_light():
    # every command's add_parser runs: the parser is what `xen --help` and `xen bag ...` build first
    assert _probe("import xen_ros.cli as c; c.core_cli.build_parser([c.register])") == set()


def test_bag_tools_module_is_light():
    assert _probe("import xen_ros.tools.bag, xen_ros.tools.launcher, xen_ros.tools.install") == set()


def test_help_still_runs():
    r = subprocess.run([sys.executable, "-m", "xen_ros.cli", "bag", "play", "--help"], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0 and "--boxes-type" in r.stdout and "pointcloud2" in r.stdout


@pytest.mark.parametrize("owner,name,mirror", __import__("xen_core.cli.defaults", fromlist=["MIRRORS"]).MIRRORS)
def test_mirrored_defaults_equal_their_owner(owner, name, mirror):
    from xen_core.cli import defaults

    assert getattr(defaults, mirror) == getattr(importlib.import_module(owner), name)
