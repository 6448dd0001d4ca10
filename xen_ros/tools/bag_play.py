"""``xen bag play``: publish a bag at its recorded timing, optionally with ``/clock``.

Types come from the bag's own message definitions. Box topics are published as the box cloud
(``sensor_msgs/PointCloud2``) by default: ``vision_msgs/Detection2DArray`` detections of the bag are
converted (``--boxes-type vision_msgs`` keeps them as they are).
"""
from __future__ import annotations

import signal
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from xen_core.errors import XenError
from xen_ros.tools.bag_common import BOX_TYPES, POINTCLOUD2, VISION_DETECTIONS, abs_topic, msg_class, open_reader
from xen_ros.tools.install import ensure_fastdds_profile
from xen_ros.tools.lockstep import LockstepGate, header_stamp_ns


class _Converter:
    """A bag connection whose type is not installed: vision_msgs detections -> box cloud."""

    def __init__(self, reader: Any) -> None:
        self.reader = reader

    def __call__(self, raw: bytes, msgtype: str):
        from rclpy.serialization import serialize_message

        from xen_ros.messages.boxes import boxes_to_cloud, detections_to_boxes
        from xen_ros.messages.common import stamp_to_ns

        msg = self.reader.deserialize(raw, msgtype)
        boxes = detections_to_boxes(msg)
        return serialize_message(boxes_to_cloud(boxes, stamp_to_ns(msg.header.stamp), msg.header.frame_id))


def play(bag: str | Path, speed: float = 1.0, clock: bool = False, loop: bool = False,
         topics: Sequence[str] | None = None, delay: float = 0.5, wait_subscribers: float = 0.0,
         clock_hz: float = 50.0, qos_depth: int = 100, progress: bool = True, loops: int | None = None,
         boxes_type: str = "pointcloud2", lockstep: bool = False, lockstep_timeout: float = 10.0,
         lockstep_experts: str | None = None, state_topic: str = "/xen/fusion/state",
         subscribers: dict[str, int] | None = None) -> int:
    """Publish a bag at its timing. Returns the number of messages published.

    Args:
        speed: Speed factor (2 = twice as fast).
        clock: Also publish ``/clock`` (rosgraph_msgs/Clock) from the bag time.
        loop: Start again at the end (until interrupted or ``loops`` passes).
        topics: Only these topics (default: all).
        delay: Seconds to wait after creating the publishers (discovery).
        wait_subscribers: Up to this many seconds, wait until every data topic has all its subscribers:
            at least ``subscribers[topic]`` (default 1) and at least as many as the ROS graph knows of
            (``count_subscribers``: a topic read by two experts, ``tracks``, waits for both, not the
            first). With ``lockstep`` the wait comes after every expert is up (its calibration received),
            so that the graph knows all their subscriptions, and each box expert that is up counts as one
            subscriber of the tracks (:func:`expert_subscribers`); a lockstep replay always waits (10 s unless
            given).
        clock_hz: ``/clock`` rate between messages.
        qos_depth: History depth of the (reliable) publishers.
        boxes_type: ``pointcloud2`` (default): ``vision_msgs/Detection2DArray`` topics of the bag are
            published as the box cloud (``sensor_msgs/PointCloud2``), whether vision_msgs is installed
            or not; ``vision_msgs``: detections are published as they are (needs vision_msgs).
        lockstep: Publish the next frame only when the fusion has fused the previous model-rate frame
            (:mod:`xen_ros.tools.lockstep`); ``speed`` is then unused and the replay is deterministic.
        lockstep_timeout: Seconds to wait for one fused frame before going on (counted and reported).
        lockstep_experts: Registry names of the experts to wait for before the first frame (default: the
            ensemble's experts).
        state_topic: The fusion-state topic the lockstep waits on.
        subscribers: ``{topic: n}``: subscribers expected per topic (relative or absolute names).
    """
    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.signals import SignalHandlerOptions
    from tqdm import tqdm

    if not speed > 0:
        raise XenError(f"--rate must be > 0, got {speed}")
    if boxes_type not in BOX_TYPES:
        raise XenError(f"boxes type must be one of {'|'.join(BOX_TYPES)}, got {boxes_type!r}")
    if boxes_type == "vision_msgs" and msg_class(VISION_DETECTIONS) is None:
        raise XenError("--boxes-type vision_msgs: vision_msgs is not installed (ros-jazzy-vision-msgs); "
                       "use --boxes-type pointcloud2")
    ensure_fastdds_profile()
    reader = open_reader(bag)
    want = {abs_topic(t) for t in topics} if topics else None
    conns, converters, skipped = [], {}, []
    for c in reader.connections:
        if want is not None and c.topic not in want:
            continue
        if c.msgtype == VISION_DETECTIONS and boxes_type == "pointcloud2":
            converters[c.id] = _Converter(reader)
        elif msg_class(c.msgtype) is None:
            skipped.append(f"{c.topic} ({c.msgtype})")
            continue
        conns.append(c)
    if want is not None:
        missing = want - {c.topic for c in reader.connections}
        if missing:
            raise XenError(f"{bag}: no topic(s) {','.join(sorted(missing))} in the bag")
    if skipped:
        print(f"xen bag play: skipping topics of types not installed: {', '.join(skipped)}", file=sys.stderr)
    if not conns:
        raise XenError(f"{bag}: nothing to play")
    # Our SIGINT/SIGTERM handlers, not rclpy's: a stop ends the replay cleanly (exit 0), whereas
    # rclpy's handler shuts the context down under a publish call.
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    old = {sg: signal.signal(sg, _raise_stop) for sg in (signal.SIGINT, signal.SIGTERM)}
    node = rclpy.create_node("xen_bag_player")
    published = 0
    try:
        pubs: dict[int, Any] = {}
        by_topic: dict[str, Any] = {}
        for c in conns:
            if c.topic in by_topic:
                pubs[c.id] = by_topic[c.topic]
                continue
            cls = msg_class(POINTCLOUD2) if c.id in converters else msg_class(c.msgtype)
            qos = QoSProfile(depth=qos_depth, reliability=ReliabilityPolicy.RELIABLE)
            if _latched(c):
                qos.durability = DurabilityPolicy.TRANSIENT_LOCAL
            pubs[c.id] = by_topic[c.topic] = node.create_publisher(cls, c.topic, qos)
            if c.id in converters:
                print(f"xen bag play: {c.topic}: publishing the vision_msgs detections as the box cloud "
                      "(sensor_msgs/PointCloud2; --boxes-type vision_msgs keeps them)", file=sys.stderr)
        clock_pub = None
        if clock:
            from rosgraph_msgs.msg import Clock
            from rclpy.qos import QoSProfile as Q

            clock_pub = node.create_publisher(Clock, "/clock", Q(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        expected = {abs_topic(t): int(n) for t, n in (subscribers or {}).items()}
        unknown = sorted(set(expected) - set(by_topic))
        if unknown:
            raise XenError(f"--subscribers: topic(s) {','.join(unknown)} not played from {bag}")
        gate = None
        if lockstep:  # the experts first: once each is up, the graph knows all its subscriptions
            gate, up = _lockstep_gate(node, state_topic, lockstep_timeout, lockstep_experts)
            for topic, n in expert_subscribers(up).items():  # and the tracks readers of the box experts up
                if topic in by_topic:
                    expected[topic] = max(expected.get(topic, 0), n)
        # lockstep: a first frame lost to an expert shifts its history, so it always waits (10 s unless given)
        short = wait_for_subscribers(node, by_topic, wait_subscribers if wait_subscribers > 0 or not lockstep
                                     else LOCKSTEP_SUBSCRIBER_WAIT, expected)
        if short:
            print("xen bag play: still waiting for subscribers after the wait: "
                  + ", ".join(f"{t} {have}/{need}" for t, (have, need) in sorted(short.items()))
                  + "; playing anyway", file=sys.stderr, flush=True)
        if delay > 0:
            time.sleep(delay)
        total = sum(1 for _ in reader.messages(connections=conns))
        print(f"xen bag play: playing {bag}: {total} messages on {len(by_topic)} topic(s) at {speed:g}x"
              + (" with /clock" if clock else "") + (" in lockstep" if lockstep else ""), file=sys.stderr,
              flush=True)
        n_pass = 0
        while True:
            n_pass += 1
            bar = tqdm(total=total, desc=f"playing {Path(bag).name}" + (f" (loop {n_pass})" if loop else ""),
                       unit="msg", disable=not progress)
            t0_bag = None
            t0_wall = time.monotonic()
            frame = None  # lockstep: the header stamp of the frame being published
            if gate is not None:
                gate.reset()
            for c, ts_ns, raw in reader.messages(connections=conns):
                if t0_bag is None:
                    t0_bag = ts_ns
                if gate is None:
                    target = t0_wall + (ts_ns - t0_bag) * 1e-9 / speed
                    _sleep_until(target, clock_pub, t0_bag, t0_wall, speed, clock_hz)
                    if clock_pub is not None:
                        clock_pub.publish(_clock_msg(ts_ns))
                else:
                    stamp = header_stamp_ns(bytes(raw), c.msgtype)
                    if stamp is not None and stamp != frame:
                        gate.wait(lambda s: rclpy.spin_once(node, timeout_sec=s))  # the previous frame
                        frame = stamp
                        if clock_pub is not None:
                            clock_pub.publish(_clock_msg(stamp))
                        gate.published(stamp)
                data = converters[c.id](raw, c.msgtype) if c.id in converters else raw
                pubs[c.id].publish(bytes(data))
                published += 1
                bar.update()
            if gate is not None:
                gate.wait(lambda s: rclpy.spin_once(node, timeout_sec=s))
                print(f"xen bag play: {gate.stats.summary()}", file=sys.stderr, flush=True)
            bar.close()
            if not loop or (loops is not None and n_pass >= loops):
                break
        for p in by_topic.values():
            p.wait_for_all_acked(rclpy.duration.Duration(seconds=5.0))
    except (KeyboardInterrupt, _Stop) as e:
        name = signal.Signals(e.signum).name if isinstance(e, _Stop) else "SIGINT"
        print(f"xen bag play: stopped ({name})", file=sys.stderr, flush=True)
    finally:
        for sg, h in old.items():
            signal.signal(sg, h)
        reader.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return published


#: Seconds a lockstep replay waits for the experts' input subscriptions when ``wait_subscribers`` is not given.
LOCKSTEP_SUBSCRIBER_WAIT = 10.0


def expert_subscribers(experts: Sequence[Any]) -> dict[str, int]:
    """``{topic: n}``: the subscriptions the ``experts`` (registry entries) surely make on the default input
    topics (:data:`xen_ros.tools.bag_common.DEFAULT_TOPICS`): one on the tracks per box expert (every box expert
    reads them, whatever its checkpoint). A lockstep replay waits for them: ``tracks`` has two readers, the graph
    may know only the first when the wait starts, and a first frame lost to the second shifts its history, and
    then its scores. The camera's readers depend on the checkpoints (a behavior checkpoint may read images too):
    it waits for the graph's count, at least one.
    """
    from xen_ros.tools.bag_common import DEFAULT_TOPICS

    n = sum("boxes" in spec.inputs for spec in experts)
    return {DEFAULT_TOPICS["boxes"]: n} if n else {}


def _lockstep_gate(node: Any, state_topic: str, timeout: float, experts: str | None) -> tuple[LockstepGate, list]:
    """The lockstep gate, after every expected expert is up (its calibration published), and the experts that
    are up."""
    import rclpy

    from xen_core.experts import parse_expert_names
    from xen_ros.messages.common import ConversionError
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    def fused_stamp(msg: Any) -> int | None:
        try:
            stamp, state = msg_to_fusion_state(msg)
        except ConversionError:
            return None
        return stamp if state.get("fused", True) else None

    gate = LockstepGate(node, state_topic, fused_stamp, timeout=timeout)
    specs = parse_expert_names(experts)
    late = gate.wait_ready(specs, lambda s: rclpy.spin_once(node, timeout_sec=s))
    if late:
        print(f"xen bag play: lockstep: no calibration from {', '.join(late)} yet; playing anyway",
              file=sys.stderr, flush=True)
    return gate, [s for s in specs if s.name not in late]


class _Stop(Exception):
    """Raised by the player's SIGINT/SIGTERM handler."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


def _raise_stop(signum: int, _frame: Any) -> None:
    raise _Stop(signum)


def _latched(conn: Any) -> bool:
    try:
        qos = conn.ext.offered_qos_profiles
        return bool(qos) and all(str(getattr(q, "durability", "")).lower().endswith("transient_local") for q in qos)
    except AttributeError:
        return False


def _clock_msg(ns: int):
    from rosgraph_msgs.msg import Clock

    from xen_ros.messages.common import ns_to_stamp

    return Clock(clock=ns_to_stamp(ns))


def wait_for_subscribers(node: Any, pubs: dict[str, Any], timeout: float,
                         expected: dict[str, int] | None = None, poll: float = 0.05) -> dict[str, tuple[int, int]]:
    """Wait up to ``timeout`` seconds until each publisher has matched all the subscribers of its topic.

    A topic needs ``max(expected.get(topic, 1), node.count_subscribers(topic))`` matched subscriptions
    (``pub.get_subscription_count()``): the graph's count makes a topic with two readers wait for the second
    one too, which may be matched later than the first (a reliable message published before the match is
    lost to it). ``timeout <= 0`` does not wait.

    Returns:
        ``{topic: (matched, needed)}`` of the topics still short (empty when all are matched).
    """
    expected = expected or {}

    def short() -> dict[str, tuple[int, int]]:
        out = {}
        for topic, pub in pubs.items():
            need = max(int(expected.get(topic, 1)), int(node.count_subscribers(topic)))
            have = int(pub.get_subscription_count())
            if have < need:
                out[topic] = (have, need)
        return out

    if timeout <= 0:
        return {}
    t_end = time.monotonic() + timeout
    while True:
        missing = short()
        if not missing or time.monotonic() >= t_end:
            return missing
        time.sleep(poll)


def _sleep_until(target: float, clock_pub: Any, t0_bag: int, t0_wall: float, speed: float, clock_hz: float) -> None:
    while True:
        now = time.monotonic()
        if now >= target:
            return
        if clock_pub is None:
            time.sleep(target - now)
            return
        time.sleep(min(target - now, 1.0 / clock_hz))
        now = min(time.monotonic(), target)
        clock_pub.publish(_clock_msg(t0_bag + int((now - t0_wall) * speed * 1e9)))
