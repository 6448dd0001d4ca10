"""The one scaffolding of the ROS tests: in-process graphs, spinning, test publishers and collectors, the
environment of child processes, the ``xen`` command in a child, and process polling.

Every ROS test (``test/ros``) builds on this module (``test/`` is on ``sys.path`` through ``test/conftest.py``)
and on the ROS-free fakes of ``harness``, so that a rule of the test set-up lives in one place:

* :class:`InProcess`: one ``rclpy.Context``, nodes on one ``SingleThreadedExecutor`` and a test node ``io``
  with :meth:`~InProcess.publisher` / :meth:`~InProcess.collect`; :meth:`~InProcess.spin_until` polls a
  condition (never a fixed sleep); :meth:`~InProcess.close` stops it all. :func:`ros_context` is the bare
  context for a test that builds its nodes itself.
* :class:`Graph`: the expert nodes with the fake scorers and the fusion node in one :class:`InProcess`.
  :class:`FusionHarness`: the fusion node alone, fed score and calibration messages (and ``/clock``).
* :func:`closing`: the body of a fixture that hands out harnesses and closes every one after the test.
* :func:`ros_env`: a child process's environment: localhost-only discovery, the test run's domain
  (``XEN_TEST_DOMAIN_ID`` pins it), a log folder of the test, the repository on ``PYTHONPATH``.
  :func:`xen_cli` runs ``xen`` in such a child; :func:`offline_reference` is the offline scoring of a clip and
  its bag, :func:`read_fused_csv` reads what ``xen fuse`` / ``xen bag to-csv`` wrote.
* :func:`alive`, :func:`gone_within`, :func:`write_params`, :func:`level_name`, :func:`param`.

rclpy and the message packages are imported inside the functions: importing this module needs no ROS.
"""
from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable, Iterator

import numpy as np

from harness import REPO, FakeBehavior, FakeInteraction, FakeScene
from xen_core.scores.calibration import Calibration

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
    ``ROS_DOMAIN_ID``; ``ROS_LOG_DIR`` under ``tmp``; the repository and ``test`` on ``PYTHONPATH`` (children
    import the fakes of ``harness``); unbuffered output; xen's own Fast DDS profile (a user's is dropped).
    ``extra`` variables are set last.
    """
    env = dict(os.environ)
    dom = os.environ.get("XEN_TEST_DOMAIN_ID") or domain or os.environ.get("ROS_DOMAIN_ID") \
        or str(1 + os.getpid() % 100)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(dom), ROS_LOG_DIR=str(Path(tmp) / "roslog"),
               PYTHONPATH=os.pathsep.join([str(REPO / "test"), str(REPO), env.get("PYTHONPATH", "")]),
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


def param(name: str, value: Any):
    """An ``rclpy.parameter.Parameter`` ``name`` of ``value`` (its type from the value)."""
    from rclpy.parameter import Parameter

    return Parameter(name, value=value)


# ----------------------------------------------------------------------------------------------- in-process graphs
class Graph(InProcess):
    """The four nodes plus a test node in one executor."""

    def __init__(self, overrides=None, cal=None, interaction=None):
        from rclpy.parameter import Parameter

        from xen_ros.nodes.expert_node import GenericExpertNode
        from xen_ros.nodes.fusion_node import FusionNode

        super().__init__("xen_test_io")
        # every expert fused (the shipped alarm leaves the scene out): the graph's mechanics on all four columns
        ov = {"image_width": 32, "image_height": 18, "qos_depth": 50, "max_wait": 2.0, "stale_after": 100.0,
              "experts": "ffp,str,int,beh", **(overrides or {})}

        def params(*names):
            return [Parameter(k, value=v) for k, v in ov.items() if k in names]

        common = ("qos_depth", "jump_threshold", "diagnostics_period")
        box = common + ("image_width", "image_height", "max_boxes", "boxes_type")
        self.scene = GenericExpertNode("scene", scorer=FakeScene(), context=self.ctx,
                                       parameter_overrides=params(*common))
        self.inter = GenericExpertNode("interaction", scorer=interaction or FakeInteraction(), context=self.ctx,
                                       parameter_overrides=params(*box))
        self.beh = GenericExpertNode("behavior", scorer=FakeBehavior(), context=self.ctx,
                                     parameter_overrides=params(*box))
        if cal is None:
            cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
        # cal=False: the fusion gets the calibrations the expert nodes publish (xen/<expert>/calibration)
        self.fusion = FusionNode(calibration=cal or None, context=self.ctx, parameter_overrides=params(
            *common, "max_wait", "stale_after", "alarm_mode", "experts"))
        from diagnostic_msgs.msg import DiagnosticArray
        from sensor_msgs.msg import Image, PointCloud2
        from std_msgs.msg import Float32

        q = reliable(50)
        self.img_pub = self.publisher(Image, "camera/image_raw", q)
        self.box_pub = self.publisher(PointCloud2, "tracks", q)
        self.scores = self.collect(Float32, "anomaly_score", q, lambda m: m.data)
        self.states = self.collect(DiagnosticArray, "xen/fusion/state", q)
        self.diags = self.collect(DiagnosticArray, "diagnostics", q)
        self.add(self.scene, self.inter, self.beh, self.fusion, self.io)
        self.spin_until(lambda: self.img_pub.get_subscription_count() and self.box_pub.get_subscription_count() >= 2,
                        5.0)

    def publish(self, k, rgb, boxes_px, stamp_ns=None, image=None, cloud=None):
        from xen_ros.messages.boxes import Boxes, boxes_to_cloud
        from xen_ros.messages.images import rgb_to_image

        stamp = k * 100_000_000 if stamp_ns is None else stamp_ns
        self.img_pub.publish(image if image is not None else rgb_to_image(rgb, stamp))
        self.box_pub.publish(cloud if cloud is not None else boxes_to_cloud(
            Boxes.from_pixels([(t, *b) for t, b in boxes_px.items()]), stamp))


#: The score sources of :class:`FusionHarness` and their columns.
SOURCES = {"scene": ("ffp", "str"), "interaction": ("int",), "behavior": ("beh",)}
#: One frame of :class:`FusionHarness` (100 ms), in ns.
FRAME = 100_000_000


def row(k: int) -> dict[str, float]:
    """The raw scores :meth:`FusionHarness.frame` publishes for frame ``k``."""
    return {"ffp": -0.5 + 0.1 * np.sin(k), "str": 0.3 + 0.05 * np.cos(0.7 * k), "int": 0.5 + 0.02 * k,
            "beh": 0.2 + 0.01 * (k % 3)}


class FusionHarness(InProcess):
    """A FusionNode and a test node (score, calibration and /clock publishers; output subscribers)."""

    def __init__(self, overrides: dict | None = None, calibration: Calibration | None = None,
                 sim_time: bool = False) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.parameter import Parameter
        from rosgraph_msgs.msg import Clock
        from std_msgs.msg import Bool, Float32, String

        from xen_ros.nodes.fusion_node import FusionNode

        super().__init__("xen_fusion_test_io")
        # every expert fused (the shipped alarm leaves the scene out): the node's mechanics on all four columns
        ov = {"max_wait": 2.0, "stale_after": 100.0, "experts": "ffp,str,int,beh", **(overrides or {})}
        if sim_time:
            ov["use_sim_time"] = True
        self.clock_pub = self.io.create_publisher(Clock, "/clock", 10)
        self.fusion = FusionNode(calibration=calibration, context=self.ctx,
                                 parameter_overrides=[Parameter(k, value=v) for k, v in ov.items()])
        q = reliable(100)
        self.score_pubs = {s: self.publisher(DiagnosticArray, f"xen/{s}/scores", q) for s in SOURCES}
        self.cal_pubs = {s: self.publisher(String, f"xen/{s}/calibration", latched()) for s in SOURCES}
        self.states = self.collect(DiagnosticArray, "xen/fusion/state", q)
        self.alarms = self.collect(Bool, "anomaly_alarm", latched(), lambda m: m.data)
        self.scores = self.collect(Float32, "anomaly_score", q, lambda m: m.data)
        self.diags = self.collect(DiagnosticArray, "diagnostics", q)
        self.add(self.fusion, self.io)
        assert self.spin_until(lambda: all(p.get_subscription_count() for p in self.score_pubs.values()), 10.0)

    def set_clock(self, t: float) -> None:
        from builtin_interfaces.msg import Time
        from rosgraph_msgs.msg import Clock

        ns = int(round(t * 1e9))
        self.clock_pub.publish(Clock(clock=Time(sec=ns // 10**9, nanosec=ns % 10**9)))
        assert self.spin_until(lambda: self.fusion.now_ns() == ns), f"clock {t} not received"

    def publish_calibrations(self, c: Calibration, sources=SOURCES) -> None:
        from xen_ros.messages.calibration import calibration_to_msg

        for s in sources:
            self.cal_pubs[s].publish(calibration_to_msg(c, SOURCES[s]))

    def publish(self, src: str, stamp: int, values: dict[str, float]) -> None:
        from xen_ros.messages.diagnostics import scores_to_diagnostic, ScoreValue

        self.score_pubs[src].publish(scores_to_diagnostic(
            stamp, "camera", {c: ScoreValue(values[c]) for c in SOURCES[src]}))

    def frame(self, k: int, stamp: int | None = None) -> None:
        for s in SOURCES:
            self.publish(s, k * FRAME if stamp is None else stamp, row(k))

    def state(self, i: int):
        from xen_ros.messages.diagnostics import msg_to_fusion_state

        return msg_to_fusion_state(self.states[i])

    def fused(self):
        return [self.state(i) for i in range(len(self.states)) if self.state(i)[1]["fused"]]

    def fusion_diag(self):
        out = []
        for m in self.diags:
            for s in m.status:
                if s.name == "xen: fusion":
                    out.append((s.level, s.message, {kv.key: kv.value for kv in s.values}))
        return out


# ----------------------------------------------------------------------------------------------- xen in a child
def xen_cli(*args, env, timeout=300, check=True) -> subprocess.CompletedProcess:
    """``xen ARGS`` (``python -m xen_ros.cli``) in a child with ``env``; ``check``: an AssertionError with its
    output when it fails."""
    r = subprocess.run([sys.executable, "-m", "xen_ros.cli", *map(str, args)], env=env, capture_output=True,
                       text=True, timeout=timeout)
    if check and r.returncode != 0:
        raise AssertionError(f"xen {' '.join(map(str, args))} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return r


def read_fused_csv(path: Path):
    """The one clip of a fused scores CSV (``score``, ``threshold``, ``alarm``)."""
    from xen_core.scores.io import read_scores_csv

    return next(iter(read_scores_csv(path, ["score", "threshold", "alarm"]).values()))


def offline_reference(tmp_path: Path, clip: Path, tracks: Path, experts, variant: str, env: dict):
    """The offline reference of a 20 fps clip and its bag: ``(raw ClipScores, fused rows, bag path)``.

    Offline, the clip's frames drive the clock and each frame's boxes go to the box experts, exactly as
    ``xen evaluate`` and ``xen calibrate --clips`` score a clip (a tracks-only ``xen score`` cannot know that the
    video goes on after its last box); ``xen fuse`` with the checkpoints' calibrations (``variant``) fuses them;
    ``xen bag from-video`` makes the bag the graph replays.
    """
    from xen_core.checkpoint import WEIGHTS_DIR
    from xen_core.eval.datasets import EvalClip
    from xen_core.eval.evaluate import score_clip
    from xen_core.experts.offline import load_scorers
    from xen_core.scores.io import ClipScores, write_scores_csv

    raw = score_clip(EvalClip(clip.name, clip, 20.0, None, tracks), load_scorers(list(experts), threads=1))
    write_scores_csv(tmp_path / "offline_scores.csv", {"clip": ClipScores(raw.frames, dict(raw.columns))})
    xen_cli("calibration", "show", *(WEIGHTS_DIR / f"{e}.pt" for e in experts), "-o", tmp_path / "cal.json", env=env)
    xen_cli("fuse", tmp_path / "offline_scores.csv", "--calibration", tmp_path / "cal.json", "--experts", variant,
            "-o", tmp_path / "offline_fused.csv", env=env)
    bag = tmp_path / "bag"
    xen_cli("bag", "from-video", clip, "--fps", 20, "--tracks", tracks, "-o", bag, env=env)
    return raw, read_fused_csv(tmp_path / "offline_fused.csv"), bag


def offline_contributed(raw: Any, calibration_json: Path, experts: tuple[str, ...]) -> list[set[str]]:
    """Per frame, the experts the offline fusion observes (its ``contributed``): a raw score, normalised under
    the calibration (not before its temporal novelty is ready), as the fusion node's state says."""
    import numpy as np

    from xen_core.fusion.kalman import XenFusion, fuse_clip
    from xen_core.scores.calibration import Calibration

    z = fuse_clip(XenFusion(Calibration.load(calibration_json), experts), raw, normalized=True).columns
    return [{c for c in experts if np.isfinite(z[f"z_{c}"][k])} for k in range(len(raw))]
