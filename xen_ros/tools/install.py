"""Where an installed xen finds its shipped files (``config/``), and the Fast DDS profile.

:func:`config_file` is the one lookup of a shipped config file. It tries, in order:

1. the ament index (``ament_index_python.get_package_share_directory('xen')``/config) when xen is
   installed as a ROS 2 package (``colcon build`` + ``source install/setup.bash``);
2. the pip install's data files, ``<sys.prefix>/share/xen/config`` (``pip install .``);
3. the source tree, ``<repo>/config`` (an editable install or a plain checkout).

Nothing here imports rclpy, numpy or torch: the ``xen`` CLI calls it while it starts.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from xen_core.errors import XenError

PACKAGE = "xen"
#: The shared-memory Fast DDS profile (a 32 MB segment: a 1080p rgb8 image fits; the default does not).
FASTDDS_PROFILE = "fastdds_shm.xml"
FASTDDS_ENV = "FASTRTPS_DEFAULT_PROFILES_FILE"


def ament_share_dir(package: str = PACKAGE) -> Path | None:
    """The package's share folder from the ament index, or None when it is not installed there.

    ``get_package_share_directory`` raises when ``AMENT_PREFIX_PATH`` is unset (``OSError``/
    ``EnvironmentError``), or when the package is not indexed (``PackageNotFoundError``, a ``KeyError``).
    """
    try:
        from ament_index_python.packages import get_package_share_directory
    except ImportError:
        return None
    try:
        return Path(get_package_share_directory(package))
    except (LookupError, OSError, ValueError):
        return None


def config_dirs() -> list[tuple[str, Path]]:
    """The folders :func:`config_file` searches, in order, each with the name of its origin."""
    dirs: list[tuple[str, Path]] = []
    share = ament_share_dir()
    if share is not None:
        dirs.append(("ament index", share / "config"))
    dirs.append(("pip install", Path(sys.prefix) / "share" / PACKAGE / "config"))
    dirs.append(("source tree", Path(__file__).resolve().parents[2] / "config"))
    return dirs


def config_file(name: str) -> Path:
    """A file of xen's shipped ``config/`` folder: ament index, then ``share/xen/config``, then the source tree.

    Raises:
        XenError: The file is in none of them (the line names every folder searched).
    """
    dirs = config_dirs()
    for _, base in dirs:
        if (base / name).is_file():
            return base / name
    raise XenError(f"cannot find config/{name} (looked in " + ", ".join(f"{o} {d}" for o, d in dirs) + ")")


def ensure_fastdds_profile(env: dict | None = None) -> str | None:
    """Set ``FASTRTPS_DEFAULT_PROFILES_FILE`` to the shipped shared-memory profile unless the user set one.

    Must run before ``rclpy.init`` (Fast DDS reads it when the participant is created).

    Args:
        env: The environment to change (default: ``os.environ``).

    Returns:
        The profile in use (the user's, or the shipped one), None when none could be found.
    """
    env = os.environ if env is None else env
    if env.get(FASTDDS_ENV):
        return env[FASTDDS_ENV]
    try:
        path = str(config_file(FASTDDS_PROFILE))
    except XenError:
        return None
    env[FASTDDS_ENV] = path
    return path


def ros_env() -> dict[str, str]:
    """The environment for a graph xen starts (``xen demo``, ``xen bench``): localhost-only discovery, a private
    domain, a temp log dir (each unless already set) and the shipped Fast DDS profile."""
    import tempfile

    env = dict(os.environ)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    env.setdefault("ROS_DOMAIN_ID", str(50 + os.getpid() % 50))
    env.setdefault("ROS_LOG_DIR", tempfile.mkdtemp(prefix="xen-demo-roslog-"))
    ensure_fastdds_profile(env)
    return env
