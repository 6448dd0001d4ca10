"""The install path: config lookup order (ament index, pip share, source tree) and the launch file's
Fast DDS profile (launch / launch_ros are stubbed: they are not in the pip wheels)."""
from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path

import pytest

from harness import REPO
from xen_core.errors import XenError
from xen_ros.tools import install


def _share(tmp: Path, name: str) -> Path:
    d = tmp / name / "config"
    d.mkdir(parents=True)
    (d / "xen.yaml").write_text(f"# {name}\n")
    return d.parent


def test_config_lookup_order(tmp_path, monkeypatch):
    ament = _share(tmp_path, "ament")
    prefix = tmp_path / "prefix"
    _share(prefix / "share", "xen")
    monkeypatch.setattr(install, "ament_share_dir", lambda package="xen": ament)
    monkeypatch.setattr(sys, "prefix", str(prefix))
    assert install.config_file("xen.yaml") == ament / "config" / "xen.yaml"
    monkeypatch.setattr(install, "ament_share_dir", lambda package="xen": None)  # not a ROS install
    assert install.config_file("xen.yaml") == prefix / "share" / "xen" / "config" / "xen.yaml"
    monkeypatch.setattr(sys, "prefix", str(tmp_path / "empty"))  # editable install / checkout
    assert install.config_file("xen.yaml") == REPO / "config" / "xen.yaml"
    with pytest.raises(XenError, match=r"cannot find config/nope.yaml \(looked in pip install .*source tree"):
        install.config_file("nope.yaml")


def test_ament_index_is_asked(tmp_path, monkeypatch):
    share = _share(tmp_path, "xen")
    index = tmp_path / "index"
    (index / "share" / "ament_index" / "resource_index" / "packages").mkdir(parents=True)
    (index / "share" / "ament_index" / "resource_index" / "packages" / "xen").write_text("")
    (index / "share" / "xen").symlink_to(share)
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(index))
    assert install.ament_share_dir() == index / "share" / "xen"
    assert install.config_file("xen.yaml") == index / "share" / "xen" / "config" / "xen.yaml"
    monkeypatch.delenv("AMENT_PREFIX_PATH")  # ament_index_python raises: treated as "not installed"
    assert install.ament_share_dir() is None


def test_fastdds_profile_respects_the_user(tmp_path):
    env = {}
    assert install.ensure_fastdds_profile(env) == str(REPO / "config" / "fastdds_shm.xml")
    assert env["FASTRTPS_DEFAULT_PROFILES_FILE"].endswith("fastdds_shm.xml")
    mine = {"FASTRTPS_DEFAULT_PROFILES_FILE": "/my/profile.xml"}
    assert install.ensure_fastdds_profile(mine) == "/my/profile.xml" and len(mine) == 1


def _load_launch_file(monkeypatch, share: Path):
    class Action:
        def __init__(self, *args, **kwargs):
            self.args, self.kwargs = args, kwargs

    stubs = {
        "launch": types.SimpleNamespace(LaunchDescription=lambda actions: list(actions)),
        "launch.actions": types.SimpleNamespace(DeclareLaunchArgument=type("Declare", (Action,), {}),
                                                OpaqueFunction=type("Opaque", (Action,), {}),
                                                SetEnvironmentVariable=type("SetEnv", (Action,), {})),
        "launch.substitutions": types.SimpleNamespace(LaunchConfiguration=Action),
        "launch_ros": types.SimpleNamespace(),
        "launch_ros.actions": types.SimpleNamespace(Node=type("Node", (Action,), {})),
        "ament_index_python.packages": types.SimpleNamespace(get_package_share_directory=lambda p: str(share)),
    }
    for k, v in stubs.items():
        monkeypatch.setitem(sys.modules, k, v)
    spec = importlib.util.spec_from_file_location("xen_launch_under_test", REPO / "launch" / "xen.launch.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_launch_file_sets_the_shm_profile_unless_set(tmp_path, monkeypatch):
    share = tmp_path / "share" / "xen"
    (share / "config").mkdir(parents=True)
    (share / "config" / "fastdds_shm.xml").write_text("<profiles/>")
    mod = _load_launch_file(monkeypatch, share)
    monkeypatch.delenv("FASTRTPS_DEFAULT_PROFILES_FILE", raising=False)
    actions = mod.generate_launch_description()
    env = [a for a in actions if type(a).__name__ == "SetEnv"]
    assert len(env) == 1 and env[0].args == ("FASTRTPS_DEFAULT_PROFILES_FILE", str(share / "config" / "fastdds_shm.xml"))
    assert actions[0] is env[0]  # before any node starts
    monkeypatch.setenv("FASTRTPS_DEFAULT_PROFILES_FILE", "/my/profile.xml")
    assert not [a for a in mod.generate_launch_description() if type(a).__name__ == "SetEnv"]
