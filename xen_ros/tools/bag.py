"""ROS 2 bags through the pure-Python ``rosbags`` library (sqlite3 and mcap; no rosbag2 needed).

* :func:`from_video` writes a bag of camera images (+ ``CameraInfo``) and,
  with a tracks file, the box cloud of every frame. Stamps are
  ``start + t`` with ``t = (number - first number) / fps`` the frame's stamp
  from :func:`xen_core.inputs.video.iter_frames`; the bag's metadata records
  ``xen.fps``, ``xen.first_frame``, ``xen.start`` and ``xen.clip`` so that
  :func:`to_csv` can map stamps back to frame numbers:
  ``frame = first_frame + round((stamp - start) * fps)``.
* :func:`play` publishes a bag at its timing (scaled by ``rate``), optionally
  with ``/clock``, looping, and converting ``vision_msgs/Detection2DArray``
  (read from the bag's own message definitions) to the box cloud when
  vision_msgs is not installed.
* :func:`record` writes raw messages of the given topics until interrupted.
* :func:`to_csv` turns a recorded bag into the scores CSV (``clip,frame,ffp,
  str,int,beh``) and the fused CSV of ``xen fuse`` (``clip,frame,score,
  threshold,alarm,x_<expert>...``).
"""
from __future__ import annotations

import importlib
import math
import os
import signal
import sys
import time
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from xen_core import EXPERTS
from xen_core.errors import XenError

STORAGES = ("mcap", "sqlite3")
CUSTOM_KEYS = ("xen.fps", "xen.first_frame", "xen.start", "xen.clip")
DEFAULT_TOPICS = {"image": "/camera/image_raw", "info": "/camera/camera_info", "boxes": "/tracks"}
SCORE_TOPICS = ("/xen/scene/scores", "/xen/interaction/scores", "/xen/behavior/scores")
STATE_TOPIC = "/xen/fusion/state"
VISION_DETECTIONS = "vision_msgs/msg/Detection2DArray"


# ----------------------------------------------------------------------------------------------- helpers
def typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def config_file(name: str) -> Path:
    """A file of the shipped ``config/`` folder (source tree or ``share/xen/config``)."""
    for base in (Path(__file__).resolve().parents[2] / "config", Path(sys.prefix) / "share" / "xen" / "config"):
        if (base / name).is_file():
            return base / name
    raise XenError(f"cannot find config/{name} (looked in the source tree and {sys.prefix}/share/xen/config)")


def ensure_fastdds_profile(env: dict | None = None) -> str | None:
    """Set ``FASTRTPS_DEFAULT_PROFILES_FILE`` to the shipped large-SHM profile unless the user set one.

    Must run before ``rclpy.init``. Returns the profile in use (None if none could be found).
    """
    env = os.environ if env is None else env
    if env.get("FASTRTPS_DEFAULT_PROFILES_FILE"):
        return env["FASTRTPS_DEFAULT_PROFILES_FILE"]
    try:
        path = str(config_file("fastdds_shm.xml"))
    except XenError:
        return None
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = path
    return path


def msg_class(msgtype: str) -> type | None:
    """``pkg/msg/Type`` -> the rclpy message class, or None when the package is not installed."""
    pkg, kind, name = msgtype.split("/")
    try:
        return getattr(importlib.import_module(f"{pkg}.{kind}"), name)
    except (ImportError, AttributeError):
        return None


def _storage(name: str):
    from rosbags.rosbag2 import StoragePlugin

    if name not in STORAGES:
        raise XenError(f"storage must be one of {','.join(STORAGES)}, got {name!r}")
    return StoragePlugin.MCAP if name == "mcap" else StoragePlugin.SQLITE3


def _abs(topic: str) -> str:
    return topic if topic.startswith("/") else "/" + topic


def open_writer(path: str | Path, storage: str = "mcap"):
    """A rosbags ``Writer`` (bag version 8), refusing to overwrite an existing bag."""
    from rosbags.rosbag2 import Writer

    path = Path(path)
    if path.exists():
        raise XenError(f"{path}: already exists; choose a new bag path")
    path.parent.mkdir(parents=True, exist_ok=True)
    w = Writer(path, version=8, storage_plugin=_storage(storage))
    w.open()
    return w


def read_custom_data(path: str | Path) -> dict[str, str]:
    """The ``custom_data`` of a bag's ``metadata.yaml`` (empty when none)."""
    import yaml

    meta = Path(path) / "metadata.yaml"
    if not meta.is_file():
        return {}
    d = yaml.safe_load(meta.read_text()) or {}
    return dict((d.get("rosbag2_bagfile_information") or {}).get("custom_data") or {})


def _check_bag(path: str | Path) -> Path:
    path = Path(path)
    if not path.exists():
        raise XenError(f"{path}: no such bag")
    if path.is_dir() and not (path / "metadata.yaml").is_file():
        raise XenError(f"{path}: not a ROS 2 bag folder (no metadata.yaml)")
    return path


def _any_reader(path: str | Path):
    from rosbags.highlevel import AnyReader

    try:
        r = AnyReader([_check_bag(path)], default_typestore=typestore())
        r.open()
    except XenError:
        raise
    except Exception as e:
        raise XenError(f"{path}: cannot read the bag ({type(e).__name__}: {e})") from None
    return r


# ----------------------------------------------------------------------------------------------- from-video
def from_video(source: str, output: str | Path, tracks: str | None = None, tracks_format: str = "csv",
               fps: float | None = None, rate: float | None = None, start: float = 0.0,
               image_topic: str = DEFAULT_TOPICS["image"], info_topic: str = DEFAULT_TOPICS["info"],
               boxes_topic: str = DEFAULT_TOPICS["boxes"], transport: str = "raw", encoding: str = "rgb8",
               frame_id: str = "camera", storage: str = "mcap", progress: bool = True) -> dict[str, Any]:
    """Write a bag of a clip's frames (and tracked boxes).

    Args:
        source: Video file or frame folder (``PATH[@FPS][:FIRST-LAST]``).
        output: Bag folder to create.
        tracks: Optional tracks file (``xen_core.inputs.tracks`` formats); a box cloud is
            written for **every** frame (empty when the frame has no object).
        fps: Frame rate of a folder (a video's own rate wins).
        rate: Subsample to this rate in the bag (default: keep every frame; the
            nodes subsample by stamp themselves).
        start: Stamp (s) of the first frame.
        transport: ``raw`` (sensor_msgs/Image) or ``compressed`` (JPEG on ``<image_topic>/compressed``).
        encoding: Raw image encoding (rgb8, bgr8, mono8).

    Returns:
        Summary: frames, boxes, fps, first frame, image size, topics.
    """
    from rclpy.serialization import serialize_message
    from tqdm import tqdm

    from xen_core.inputs.video import iter_frames, parse_source, source_fps
    from xen_ros import conversions as cv

    src = parse_source(source, fps)
    in_fps = source_fps(src)
    frames = iter_frames(src, in_fps, rate or None)
    try:
        first = next(frames)
    except StopIteration:
        raise XenError(f"{source}: no frames") from None
    h, w = first.rgb.shape[:2]
    track_boxes = None
    if tracks:
        from xen_core.inputs.tracks import read_tracks

        clips = read_tracks(tracks, tracks_format, (w, h), in_fps)
        track_boxes = next(iter(clips.values())).boxes
    ts = typestore()
    writer = open_writer(output, storage)
    image_topic, info_topic, boxes_topic = _abs(image_topic), _abs(info_topic), _abs(boxes_topic)
    try:
        if transport == "compressed":
            img_conn = writer.add_connection(image_topic + "/compressed", "sensor_msgs/msg/CompressedImage",
                                             typestore=ts)
        elif transport == "raw":
            img_conn = writer.add_connection(image_topic, "sensor_msgs/msg/Image", typestore=ts)
        else:
            raise XenError(f"transport must be raw or compressed, got {transport!r}")
        info_conn = writer.add_connection(info_topic, "sensor_msgs/msg/CameraInfo", typestore=ts)
        box_conn = (writer.add_connection(boxes_topic, "sensor_msgs/msg/PointCloud2", typestore=ts)
                    if track_boxes is not None else None)
        n = nboxes = 0
        bar = tqdm(desc=f"writing {output}", unit="frame", disable=not progress)

        def frames_all():
            yield first
            yield from frames

        for fr in frames_all():
            stamp = cv.sec_to_ns(start + fr.t)
            if transport == "compressed":
                img = cv.rgb_to_compressed(fr.rgb, stamp, frame_id)
            else:
                img = cv.rgb_to_image(fr.rgb, stamp, frame_id, encoding)
            writer.write(img_conn, stamp, serialize_message(img))
            writer.write(info_conn, stamp, serialize_message(cv.camera_info(fr.rgb.shape[1], fr.rgb.shape[0],
                                                                            stamp, frame_id)))
            if box_conn is not None:
                b = cv.Boxes.from_normalized(track_boxes.get(fr.number, {}), w, h)
                nboxes += len(b)
                writer.write(box_conn, stamp, serialize_message(cv.boxes_to_cloud(b, stamp, frame_id)))
            n += 1
            bar.update()
        bar.close()
        # Frame numbers follow the input's rate, also when the bag is subsampled (--rate).
        for k, v in zip(CUSTOM_KEYS, (repr(float(in_fps)), str(first.number), repr(float(start)), src.clip)):
            writer.set_custom_data(k, v)
    except BaseException:
        writer.close()
        raise
    writer.close()
    return {"frames": n, "boxes": nboxes, "fps": in_fps, "first_frame": first.number, "size": (w, h),
            "topics": [c.topic for c in (img_conn, info_conn, box_conn) if c is not None]}


# ----------------------------------------------------------------------------------------------- play
class _Converter:
    """A bag connection whose type is not installed: vision_msgs detections -> box cloud."""

    def __init__(self, reader: Any) -> None:
        self.reader = reader

    def __call__(self, raw: bytes, msgtype: str):
        from rclpy.serialization import serialize_message

        from xen_ros import conversions as cv

        msg = self.reader.deserialize(raw, msgtype)
        boxes = cv.detections_to_boxes(msg)
        return serialize_message(cv.boxes_to_cloud(boxes, cv.stamp_to_ns(msg.header.stamp), msg.header.frame_id))


def play(bag: str | Path, rate: float = 1.0, clock: bool = False, loop: bool = False,
         topics: Sequence[str] | None = None, delay: float = 0.5, wait_subscribers: float = 0.0,
         clock_hz: float = 50.0, qos_depth: int = 100, progress: bool = True, loops: int | None = None) -> int:
    """Publish a bag at its timing. Returns the number of messages published.

    Args:
        rate: Speed factor (2 = twice as fast).
        clock: Also publish ``/clock`` (rosgraph_msgs/Clock) from the bag time.
        loop: Start again at the end (until interrupted or ``loops`` passes).
        topics: Only these topics (default: all).
        delay: Seconds to wait after creating the publishers (discovery).
        wait_subscribers: Up to this many seconds, wait until every data topic has a subscriber.
        clock_hz: ``/clock`` rate between messages.
        qos_depth: History depth of the (reliable) publishers.
    """
    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from tqdm import tqdm

    if not rate > 0:
        raise XenError(f"--rate must be > 0, got {rate}")
    ensure_fastdds_profile()
    reader = _any_reader(bag)
    want = {_abs(t) for t in topics} if topics else None
    conns, converters, skipped = [], {}, []
    for c in reader.connections:
        if want is not None and c.topic not in want:
            continue
        if msg_class(c.msgtype) is None:
            if c.msgtype == VISION_DETECTIONS:
                converters[c.id] = _Converter(reader)
            else:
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
    rclpy.init()
    node = rclpy.create_node("xen_bag_player")
    published = 0
    try:
        pubs: dict[int, Any] = {}
        by_topic: dict[str, Any] = {}
        for c in conns:
            if c.topic in by_topic:
                pubs[c.id] = by_topic[c.topic]
                continue
            cls = msg_class("sensor_msgs/msg/PointCloud2") if c.id in converters else msg_class(c.msgtype)
            qos = QoSProfile(depth=qos_depth, reliability=ReliabilityPolicy.RELIABLE)
            if _latched(c):
                qos.durability = DurabilityPolicy.TRANSIENT_LOCAL
            pubs[c.id] = by_topic[c.topic] = node.create_publisher(cls, c.topic, qos)
            if c.id in converters:
                print(f"xen bag play: {c.topic}: vision_msgs not installed, publishing the box cloud "
                      "(sensor_msgs/PointCloud2)", file=sys.stderr)
        clock_pub = None
        if clock:
            from rosgraph_msgs.msg import Clock
            from rclpy.qos import QoSProfile as Q

            clock_pub = node.create_publisher(Clock, "/clock", Q(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        _wait(node, list(by_topic.values()), delay, wait_subscribers)
        total = sum(1 for _ in reader.messages(connections=conns))
        n_pass = 0
        while True:
            n_pass += 1
            bar = tqdm(total=total, desc=f"playing {Path(bag).name}" + (f" (loop {n_pass})" if loop else ""),
                       unit="msg", disable=not progress)
            t0_bag = None
            t0_wall = time.monotonic()
            for c, ts_ns, raw in reader.messages(connections=conns):
                if t0_bag is None:
                    t0_bag = ts_ns
                target = t0_wall + (ts_ns - t0_bag) * 1e-9 / rate
                _sleep_until(target, clock_pub, t0_bag, t0_wall, rate, clock_hz)
                if clock_pub is not None:
                    clock_pub.publish(_clock_msg(ts_ns))
                data = converters[c.id](raw, c.msgtype) if c.id in converters else raw
                pubs[c.id].publish(bytes(data))
                published += 1
                bar.update()
            bar.close()
            if not loop or (loops is not None and n_pass >= loops):
                break
        for p in by_topic.values():
            p.wait_for_all_acked(rclpy.duration.Duration(seconds=5.0))
    except KeyboardInterrupt:
        pass
    finally:
        reader.close()
        node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return published


def _latched(conn: Any) -> bool:
    try:
        qos = conn.ext.offered_qos_profiles
        return bool(qos) and all(str(getattr(q, "durability", "")).lower().endswith("transient_local") for q in qos)
    except AttributeError:
        return False


def _clock_msg(ns: int):
    from rosgraph_msgs.msg import Clock

    from xen_ros import conversions as cv

    return Clock(clock=cv.ns_to_stamp(ns))


def _wait(node: Any, pubs: list, delay: float, wait_subscribers: float) -> None:
    t_end = time.monotonic() + max(wait_subscribers, 0.0)
    while wait_subscribers > 0 and time.monotonic() < t_end:
        if all(p.get_subscription_count() > 0 for p in pubs):
            break
        time.sleep(0.05)
    if delay > 0:
        time.sleep(delay)


def _sleep_until(target: float, clock_pub: Any, t0_bag: int, t0_wall: float, rate: float, clock_hz: float) -> None:
    while True:
        now = time.monotonic()
        if now >= target:
            return
        if clock_pub is None:
            time.sleep(target - now)
            return
        time.sleep(min(target - now, 1.0 / clock_hz))
        now = min(time.monotonic(), target)
        clock_pub.publish(_clock_msg(t0_bag + int((now - t0_wall) * rate * 1e9)))


# ----------------------------------------------------------------------------------------------- record
def record(output: str | Path, topics: Sequence[str], storage: str = "mcap", duration: float | None = None,
           use_sim_time: bool = False, qos_depth: int = 1000, quiet: bool = False) -> dict[str, int]:
    """Record raw messages of ``topics`` until Ctrl-C / SIGTERM (or ``duration`` s); the bag is closed cleanly.

    Topics may appear later: they are subscribed as soon as a publisher shows up.
    The QoS follows the publishers (best effort if any publisher is, transient
    local if all are). Returns ``{topic: message count}``.
    """
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    if not topics:
        raise XenError("give at least one topic to record")
    ensure_fastdds_profile()
    ts = typestore()
    writer = open_writer(output, storage)
    wanted = [_abs(t) for t in topics]
    counts = {t: 0 for t in wanted}
    stop = {"flag": False}

    def on_signal(*_: Any) -> None:
        stop["flag"] = True

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    rclpy.init()
    node = rclpy.create_node("xen_bag_recorder", parameter_overrides=[
        Parameter("use_sim_time", Parameter.Type.BOOL, bool(use_sim_time))])
    subs: dict[str, Any] = {}
    try:
        t_end = None if not duration else time.monotonic() + duration
        last_scan = 0.0
        while not stop["flag"] and (t_end is None or time.monotonic() < t_end):
            if len(subs) < len(wanted) and time.monotonic() - last_scan > 0.2:
                last_scan = time.monotonic()
                types = dict(node.get_topic_names_and_types())
                for t in wanted:
                    if t in subs or t not in types:
                        continue
                    msgtype = types[t][0]
                    cls = msg_class(msgtype)
                    if cls is None or msgtype not in ts.fielddefs:
                        print(f"xen bag record: cannot record {t}: type {msgtype} unknown", file=sys.stderr)
                        subs[t] = None
                        continue
                    infos = node.get_publishers_info_by_topic(t)
                    qos = QoSProfile(depth=qos_depth)
                    qos.reliability = (ReliabilityPolicy.BEST_EFFORT if any(
                        i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
                        else ReliabilityPolicy.RELIABLE)
                    qos.durability = (DurabilityPolicy.TRANSIENT_LOCAL if infos and all(
                        i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
                        else DurabilityPolicy.VOLATILE)
                    conn = writer.add_connection(t, msgtype, typestore=ts)

                    def cb(data: bytes, conn=conn, t=t) -> None:
                        stamp = node.get_clock().now().nanoseconds if use_sim_time else time.time_ns()
                        writer.write(conn, stamp, bytes(data))
                        counts[t] += 1

                    subs[t] = node.create_subscription(cls, t, cb, qos, raw=True)
                    if not quiet:
                        print(f"xen bag record: recording {t} ({msgtype})", file=sys.stderr, flush=True)
            rclpy.spin_once(node, timeout_sec=0.05)
        # drain what has already arrived
        for _ in range(20):
            rclpy.spin_once(node, timeout_sec=0.0)
    finally:
        writer.close()
        node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
        for s, h in old.items():
            signal.signal(s, h)
    if not quiet:
        print(f"xen bag record: wrote {output}: " + ", ".join(f"{t} {n}" for t, n in counts.items()),
              file=sys.stderr, flush=True)
    return counts


# ----------------------------------------------------------------------------------------------- to-csv
def read_outputs(bag: str | Path) -> tuple[dict[str, list], list[tuple[int, dict[str, Any]]], list[float]]:
    """Scores and fusion states of a recorded bag, by stamp (ns); also the ``/anomaly_score`` values.

    Returns:
        ``(scores, states, anomaly_scores)``: ``{topic: [(stamp, {expert: raw or None})]}`` of
        the score messages (each topic in arrival order), ``[(stamp, fusion state)]`` from
        ``xen/fusion/state``, and the ``/anomaly_score`` values, in bag order.
    """
    from xen_ros import conversions as cv

    reader = _any_reader(bag)
    scores: dict[str, list[tuple[int, dict]]] = {}
    states: list[tuple[int, dict]] = []
    anomaly: list[float] = []
    try:
        for c, _, raw in reader.messages():
            if c.msgtype == "diagnostic_msgs/msg/DiagnosticArray" and c.topic not in ("/diagnostics",):
                msg = reader.deserialize(raw, c.msgtype)
                names = {s.name for s in msg.status}
                if cv.FUSION_STATUS in names:
                    states.append(cv.msg_to_fusion_state(msg))
                elif any(n.startswith(cv.SCORE_PREFIX) for n in names):
                    try:
                        scores.setdefault(c.topic, []).append(cv.diagnostic_to_scores(msg))
                    except cv.ConversionError:
                        continue
            elif c.msgtype == "std_msgs/msg/Float32" and c.topic.endswith("anomaly_score"):
                anomaly.append(float(reader.deserialize(raw, c.msgtype).data))
    finally:
        reader.close()
    return scores, states, anomaly


def _merge(items: list[tuple[int, dict]]) -> list[dict[int, dict]]:
    """Group ``(stamp, values)`` by stamp, in segments split where stamps jump back by more than 1 s (a loop)."""
    segments: list[dict[int, dict]] = []
    seg: dict[int, dict] | None = None
    top = 0
    for stamp, vals in items:
        if seg is None or stamp < top - 1_000_000_000:
            seg, top = {}, stamp
            segments.append(seg)
        top = max(top, stamp)
        d = seg.setdefault(stamp, {})
        for k, v in vals.items():
            if v is not None or k not in d:
                d[k] = v
    return segments


def to_csv(bag: str | Path, output: str | Path | None, fused: str | Path | None = None,
           fps: float | None = None, first_frame: int | None = None, start: float | None = None,
           clip: str | None = None, like: str | Path | None = None) -> dict[str, int]:
    """Write the expert scores (and the fused output) recorded in ``bag`` as CSV.

    Frame numbers: ``first_frame + round((stamp - start) * fps)``; each of the
    three comes from the argument, else the ``custom_data`` of ``like`` (the
    bag made by ``xen bag from-video``), else of ``bag``, else 10 Hz / 1 / 0 s.
    A bag loop (stamps jumping back) gives clips ``<clip>``, ``<clip>_2``, ...
    """
    from xen_core.scores.io import ClipScores, write_scores_csv

    meta = {**read_custom_data(bag), **(read_custom_data(like) if like else {})}
    fps = float(fps if fps is not None else meta.get("xen.fps", 10.0))
    first_frame = int(first_frame if first_frame is not None else meta.get("xen.first_frame", 1))
    start = float(start if start is not None else meta.get("xen.start", 0.0))
    clip = clip or meta.get("xen.clip") or Path(bag).name
    if not fps > 0:
        raise XenError(f"fps must be > 0, got {fps}")

    def frame_of(stamp: int) -> int:
        return first_frame + int(round((stamp * 1e-9 - start) * fps))

    def clips_of(segments: list[dict[int, dict]], columns: Iterable[str], bool_cols=()) -> dict[str, ClipScores]:
        out = {}
        for i, seg in enumerate(segments):
            stamps = sorted(seg)
            frames = np.array([frame_of(s) for s in stamps], np.int64)
            if len(set(frames.tolist())) != len(frames):
                raise XenError(f"{bag}: two stamps map to the same frame at {fps:g} fps; pass the right --fps")
            cols = {}
            for c in columns:
                vals = [seg[s].get(c) for s in stamps]
                if c in bool_cols:
                    cols[c] = np.array([int(bool(v)) for v in vals])
                else:
                    cols[c] = np.array([np.nan if v is None or (isinstance(v, float) and math.isnan(v)) else float(v)
                                        for v in vals])
            out[clip if i == 0 else f"{clip}_{i + 1}"] = ClipScores(frames, cols)
        return out

    scores, states, _ = read_outputs(bag)
    result = {"score_frames": 0, "fused_frames": 0}
    if output is not None:
        if not scores:
            raise XenError(f"{bag}: no expert score messages (xen/<expert> statuses)")
        # Segment each topic on its own (experts lag differently), then join segment k of every topic.
        per_topic = [_merge(items) for items in scores.values()]
        segs = []
        for k in range(max(len(p) for p in per_topic)):
            seg: dict[int, dict] = {}
            for p in per_topic:
                for stamp, vals in (p[k] if k < len(p) else {}).items():
                    seg.setdefault(stamp, {}).update(vals)
            segs.append(seg)
        columns = [e for e in EXPERTS if any(e in v for seg in segs for v in seg.values())]
        clips = clips_of(segs, columns)
        write_scores_csv(output, clips, columns)
        result["score_frames"] = sum(len(c) for c in clips.values())
    if fused is not None:
        if not states:
            raise XenError(f"{bag}: no fusion state messages ({STATE_TOPIC})")
        segs = _merge(states)
        experts = [e for e in EXPERTS if any(f"x_{e}" in v for seg in segs for v in seg.values())]
        columns = ["score", "threshold", "alarm"] + [f"x_{e}" for e in experts]
        # the alarm column of `xen fuse` is the paper's rule: alarm_raw
        for seg in segs:
            for v in seg.values():
                v["alarm"] = v.get("alarm_raw", v.get("alarm"))
        clips = clips_of(segs, columns, bool_cols=("alarm",))
        write_scores_csv(fused, clips, columns)
        result["fused_frames"] = sum(len(c) for c in clips.values())
    return result


# ----------------------------------------------------------------------------------------------- camera out
def read_camera(bag: str | Path, frames_dir: str | Path, tracks_csv: str | Path | None = None,
                image_topic: str | None = None, boxes_topic: str | None = None,
                progress: bool = True) -> dict[str, Any]:
    """Write a camera bag's images as numbered PNG files (and its box clouds as a ``tracks.csv``).

    The inverse of :func:`from_video` for ``xen calibrate --bag``: frame numbers come from the stamps and the
    bag's ``custom_data`` (``frame = first_frame + round((stamp - start) * fps)``, 10 Hz / 1 / 0 s when absent);
    the tracks file is ``frame,track_id,label,x1,y1,x2,y2,score`` in pixels.

    Returns:
        ``{"clip", "fps", "frames", "boxes", "image_topic", "boxes_topic"}`` (``boxes_topic`` None: no boxes).

    Raises:
        XenError: When the bag has no image topic.
    """
    import cv2
    from tqdm import tqdm

    from xen_ros import conversions as cv

    meta = read_custom_data(bag)
    fps = float(meta.get("xen.fps", 10.0))
    first = int(meta.get("xen.first_frame", 1))
    start = float(meta.get("xen.start", 0.0))
    frames_dir = Path(frames_dir)
    frames_dir.mkdir(parents=True, exist_ok=True)
    reader = _any_reader(bag)
    try:
        images = [c for c in reader.connections
                  if c.msgtype in ("sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage")
                  and (image_topic is None or c.topic in (_abs(image_topic), _abs(image_topic) + "/compressed"))]
        if not images:
            raise XenError(f"{bag}: no camera image topic (sensor_msgs Image / CompressedImage)")
        images = images[:1]
        boxes = [c for c in reader.connections
                 if c.msgtype in ("sensor_msgs/msg/PointCloud2", VISION_DETECTIONS)
                 and (c.topic == _abs(boxes_topic or DEFAULT_TOPICS["boxes"]))]
        clouds: dict[int, Any] = {}
        for c, stamp, raw in reader.messages(connections=boxes):
            msg = reader.deserialize(raw, c.msgtype)
            b = cv.cloud_to_boxes(msg) if c.msgtype.endswith("PointCloud2") else cv.detections_to_boxes(msg)
            clouds[cv.stamp_to_ns(msg.header.stamp)] = b
        rows, n, seen = [], 0, set()
        for c, stamp, raw in tqdm(reader.messages(connections=images), desc=f"reading {Path(bag).name}",
                                  unit="frame", disable=not progress):
            msg = reader.deserialize(raw, c.msgtype)
            ns = cv.stamp_to_ns(msg.header.stamp)
            rgb = cv.compressed_to_rgb(msg) if c.msgtype.endswith("CompressedImage") else cv.image_to_rgb(msg)
            number = first + int(round((ns * 1e-9 - start) * fps))
            if number in seen:
                raise XenError(f"{bag}: two images map to frame {number} at {fps:g} fps")
            seen.add(number)
            cv2.imwrite(str(frames_dir / f"{number:06d}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
            for tid, (x, y, w, h), sc in zip(*(getattr(clouds.get(ns, cv.Boxes()), k)
                                               for k in ("track_id", "xywh", "score"))):
                rows.append(f"{number},{int(tid)},object,{x - w / 2:.3f},{y - h / 2:.3f},{x + w / 2:.3f},"
                            f"{y + h / 2:.3f},{sc:.4f}")
            n += 1
    finally:
        reader.close()
    if tracks_csv is not None and boxes:
        Path(tracks_csv).write_text("frame,track_id,label,x1,y1,x2,y2,score\n" + "".join(r + "\n" for r in rows))
    return {"clip": meta.get("xen.clip") or Path(bag).name, "fps": fps, "frames": n, "boxes": len(rows),
            "image_topic": images[0].topic, "boxes_topic": boxes[0].topic if boxes else None}
