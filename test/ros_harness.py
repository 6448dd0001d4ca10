"""The one scaffolding of the ROS tests: in-process graphs, spinning, test publishers and collectors, the
environment of child processes, and process polling.

Every ROS test (``test/ros``, and the ROS tests of ``test/tools``) builds on this module (``test/`` is on
``sys.path`` through ``test/conftest.py``), so that a rule of the test set-up lives in one place:

* :class:`InProcess`: one ``rclpy.Context``, nodes on one ``SingleThreadedExecutor`` and a test node ``io``
  with :meth:`~InProcess.publisher` / :meth:`~InProcess.collect`; :meth:`~InProcess.spin_until` polls a
  condition (never a fixed sleep); :meth:`~InProcess.close` stops it all. :func:`ros_context` is the bare
  context for a test that builds its nodes itself.
* :func:`closing`: the body of a fixture that hands out harnesses and closes every one after the test.
* :func:`ros_env`: a child process's environment: localhost-only discovery, the test run's domain
  (``XEN_TEST_DOMAIN_ID`` pins it), a log folder of the test, the repository on ``PYTHONPATH``.
* :func:`alive`, :func:`gone_within`, :func:`write_params`, :func:`level_name`.

rclpy and the message packages are imported inside the functions: importing this module is free.
"""
from __future__ import annotations

import contextlib
import os
import sys
import time
from pathlib import Path
from typing import Any, Callable, Iterator

REPO = Path(__file__).resolve().parents[1]

#: ``diagnostic_msgs/DiagnosticStatus`` levels.
LEVEL = {0: "OK", 1: "WARN", 2: "ERROR", 3: "STALE"}


def level_name(level: Any) -> str:
    """A ``DiagnosticStatus.level`` (an int, or one byte as rclpy gives it) as ``OK``/``WARN``/``ERROR``/``STALE``."""
    return LEVEL[int.from_bytes(level, "little") if isinstance(level, bytes) else int(level)]


def reliable(depth: int = 50):
    """A reliable, volatile QoS of ``depth``."""
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)


def latched(depth: int = 1):
    """A reliable, transient-local QoS (the calibration and alarm topics)."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


def spin_until(executor: Any, cond: Callable[[], Any], timeout: float = 20.0) -> bool:
    """Spin ``executor`` until ``cond()`` holds or ``timeout`` s pass; the last ``bool(cond())``."""
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if cond():
            return True
        executor.spin_once(timeout_sec=0.02)
    return bool(cond())


@contextlib.contextmanager
def ros_context(args: list[str] | None = None) -> Iterator[Any]:
    """An initialised ``rclpy.Context`` (with ``args``), shut down on exit."""
    import rclpy

    ctx = rclpy.Context()
    rclpy.init(context=ctx, args=args)
    try:
        yield ctx
    finally:
        rclpy.shutdown(context=ctx)


class InProcess:
    """Nodes under test and a test node ``io`` on one executor of one context.

    Subclasses make their nodes with ``context=self.ctx``, then :meth:`add` them (and ``self.io`` last, as
    every harness here does); :meth:`close` destroys what was added, in that order.

    Args:
        io_name: The test node's name.
    """

    def __init__(self, io_name: str = "xen_test_io") -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor

        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx)
        self.nodes: list[Any] = []
        self.io = rclpy.create_node(io_name, context=self.ctx)
        self.ex = SingleThreadedExecutor(context=self.ctx)

    def add(self, *nodes: Any) -> None:
        """Put ``nodes`` on the executor (and destroy them on :meth:`close`)."""
        for n in nodes:
            self.nodes.append(n)
            self.ex.add_node(n)

    def publisher(self, msg_type: Any, topic: str, qos: Any = None) -> Any:
        """A publisher of the test node (default QoS: :func:`reliable`)."""
        return self.io.create_publisher(msg_type, topic, qos if qos is not None else reliable())

    def collect(self, msg_type: Any, topic: str, qos: Any = None,
                convert: Callable[[Any], Any] | None = None) -> list:
        """A list that fills with the messages of ``topic`` (``convert(msg)`` of each when given)."""
        out: list = []
        take = out.append if convert is None else (lambda m: out.append(convert(m)))
        self.io.create_subscription(msg_type, topic, take, qos if qos is not None else reliable())
        return out

    def spin_until(self, cond: Callable[[], Any], timeout: float = 20.0) -> bool:
        """:func:`spin_until` on this executor."""
        return spin_until(self.ex, cond, timeout)

    def close(self) -> None:
        """Stop the executor, destroy the nodes, shut the context down."""
        import rclpy

        self.ex.shutdown()
        for n in self.nodes:
            n.destroy_node()
        if self.io not in self.nodes:
            self.io.destroy_node()
        rclpy.shutdown(context=self.ctx)


def closing(factory: Callable[..., Any]) -> Iterator[Callable[..., Any]]:
    """The body of a fixture handing out ``factory(**kw)`` objects, each ``close()``-d after the test::

        @pytest.fixture()
        def harness():
            yield from closing(Harness)
    """
    made: list[Any] = []

    def make(**kw: Any) -> Any:
        h = factory(**kw)
        made.append(h)
        return h

    yield make
    for h in made:
        h.close()


def ros_env(tmp: Path, domain: int | str | None = None, **extra: str) -> dict[str, str]:
    """The environment of a child process (``xen run``, a node module, a bag tool).

    Localhost-only discovery; the domain ``XEN_TEST_DOMAIN_ID`` if set, else ``domain``, else this run's
    ``ROS_DOMAIN_ID``; ``ROS_LOG_DIR`` under ``tmp``; the repository, ``test`` and ``test/ros`` on ``PYTHONPATH``
    (children import the test fakes, which import this module); unbuffered output; xen's own Fast DDS profile (a user's is dropped).
    ``extra`` variables are set last.
    """
    env = dict(os.environ)
    dom = os.environ.get("XEN_TEST_DOMAIN_ID") or domain or os.environ.get("ROS_DOMAIN_ID") \
        or str(1 + os.getpid() % 100)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(dom), ROS_LOG_DIR=str(Path(tmp) / "roslog"),
               PYTHONPATH=os.pathsep.join([str(REPO / "test" / "ros"), str(REPO / "test"), str(REPO),
                                           env.get("PYTHONPATH", "")]),
               PYTHONUNBUFFERED="1", **extra)
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)
    if Path(sys.executable).resolve().parents[1] != Path(sys.prefix).resolve():  # another venv's python
        env.pop("_ROS_WHEELS_BOOTSTRAP_COMPLETE", None)
        env.pop("LD_LIBRARY_PATH", None)
    return env


def write_params(path: Path, node_params: dict[str, dict], qos_depth: int = 50) -> Path:
    """``config/xen.yaml`` with ``qos_depth`` for every node and ``node_params`` merged in, written to ``path``."""
    import yaml

    d = yaml.safe_load((REPO / "config" / "xen.yaml").read_text())
    d["/**"]["ros__parameters"].update(qos_depth=qos_depth)
    for node, p in node_params.items():
        d[node]["ros__parameters"].update(p)
    path.write_text(yaml.safe_dump(d))
    return path


def alive(pid: int) -> bool:
    """The process ``pid`` exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def gone_within(pids: list[int], seconds: float = 5.0) -> list[int]:
    """Poll until none of ``pids`` is :func:`alive` (at most ``seconds``); those still alive."""
    t_end = time.monotonic() + seconds
    while any(alive(p) for p in pids) and time.monotonic() < t_end:
        time.sleep(0.05)
    return [p for p in pids if alive(p)]


def offline_contributed(raw: Any, calibration_json: Path, experts: tuple[str, ...]) -> list[set[str]]:
    """Per frame, the experts the offline fusion observes (its ``contributed``): a raw score, normalised under
    the calibration (not before its temporal novelty is ready), as the fusion node's state says."""
    import numpy as np

    from xen_core.fusion.kalman import XenFusion, fuse_clip
    from xen_core.scores.calibration import Calibration

    z = fuse_clip(XenFusion(Calibration.load(calibration_json), experts), raw, normalized=True).columns
    return [{c for c in experts if np.isfinite(z[f"z_{c}"][k])} for k in range(len(raw))]
