"""What every bag tool shares: topic names, storages, the typestore, opening bags for reading and writing.

Module level stays light (no numpy, rclpy or rosbags): ``xen bag --help`` builds its parser from
these constants.

A ROS 2 bag is a folder with ``metadata.yaml`` (or a single ``.mcap`` / ``.db3`` file). Its name may
end in ``.bag``: rosbags' ``AnyReader`` takes every ``*.bag`` path for a ROS 1 bag file, so
:func:`open_reader` picks the ROS 2 reader itself for a folder.
"""
from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from xen_core.errors import XenError

STORAGES = ("mcap", "sqlite3")
CUSTOM_KEYS = ("xen.fps", "xen.first_frame", "xen.start", "xen.clip")
DEFAULT_TOPICS = {"image": "/camera/image_raw", "info": "/camera/camera_info", "boxes": "/tracks"}
SCORE_TOPICS = ("/xen/scene/scores", "/xen/interaction/scores", "/xen/behavior/scores")
STATE_TOPIC = "/xen/fusion/state"
ANOMALY_TOPIC = "/anomaly_score"
VISION_DETECTIONS = "vision_msgs/msg/Detection2DArray"
POINTCLOUD2 = "sensor_msgs/msg/PointCloud2"
#: ``--boxes-type`` choices: the box cloud (every shipped tool) or vision_msgs detections.
BOX_TYPES = ("pointcloud2", "vision_msgs")


def typestore():
    """The rosbags typestore of ROS 2 Jazzy (message definitions for bags that carry none)."""
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def msg_class(msgtype: str) -> type | None:
    """``pkg/msg/Type`` -> the rclpy message class, or None when the package is not installed."""
    pkg, kind, name = msgtype.split("/")
    try:
        return getattr(importlib.import_module(f"{pkg}.{kind}"), name)
    except (ImportError, AttributeError):
        return None


def storage_plugin(name: str):
    """``mcap`` / ``sqlite3`` -> the rosbags ``StoragePlugin``."""
    from rosbags.rosbag2 import StoragePlugin

    if name not in STORAGES:
        raise XenError(f"storage must be one of {','.join(STORAGES)}, got {name!r}")
    return StoragePlugin.MCAP if name == "mcap" else StoragePlugin.SQLITE3


def abs_topic(topic: str) -> str:
    """``a/b`` -> ``/a/b`` (bags store absolute names)."""
    return topic if topic.startswith("/") else "/" + topic


def open_writer(path: str | Path, storage: str = "mcap"):
    """A rosbags ``Writer`` (bag version 8) for a new bag folder (any name, ``run.bag`` included).

    Raises:
        XenError: The path exists already.
    """
    from rosbags.rosbag2 import Writer

    path = Path(path)
    if path.exists():
        raise XenError(f"{path}: already exists; choose a new bag path")
    path.parent.mkdir(parents=True, exist_ok=True)
    w = Writer(path, version=8, storage_plugin=storage_plugin(storage))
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


def check_bag(path: str | Path) -> Path:
    """The path of an existing ROS 2 bag (folder with metadata.yaml, or a .mcap / .db3 file)."""
    path = Path(path)
    if not path.exists():
        raise XenError(f"{path}: no such bag")
    if path.is_dir() and not (path / "metadata.yaml").is_file():
        raise XenError(f"{path}: not a ROS 2 bag folder (no metadata.yaml)")
    if path.is_file() and path.suffix == ".bag":
        raise XenError(f"{path}: a ROS 1 bag file; xen reads ROS 2 bags (a folder, or a .mcap / .db3 file)")
    return path


def open_reader(path: str | Path):
    """An open rosbags ``AnyReader`` of a ROS 2 bag; a folder named ``*.bag`` works too.

    Raises:
        XenError: The bag is missing or unreadable (one line with the cause).
    """
    from rosbags.highlevel import AnyReader
    from rosbags.rosbag2 import Reader as Reader2

    path = check_bag(path)
    try:
        r = AnyReader([path], default_typestore=typestore())
        if not r.is2:
            # AnyReader decides ROS 1 vs 2 by the ``.bag`` suffix alone; check_bag made sure this is
            # a ROS 2 folder, so read it as one.
            r.is2, r.readers = True, [Reader2(path)]
        r.open()
    except XenError:
        raise
    except Exception as e:
        raise XenError(f"{path}: cannot read the bag ({type(e).__name__}: {e})") from None
    return r


def connection_summary(reader: Any) -> dict[str, str]:
    """``{topic: msgtype}`` of an open reader."""
    return {c.topic: c.msgtype for c in reader.connections}


def bag_info(path: str | Path) -> dict[str, Any]:
    """What a bag holds (``xen bag info``): storage, time span, message count per topic, xen metadata.

    Returns:
        ``{"path", "storage", "start_s", "end_s", "duration_s", "messages", "topics": [{"topic", "type",
        "count", "rate_hz"}], "camera": (width, height) | None, "custom_data": {...}}``.

    Raises:
        XenError: The bag is missing or unreadable.
    """
    path = check_bag(path)
    reader = open_reader(path)
    try:
        counts = {c.id: int(getattr(c, "msgcount", 0) or 0) for c in reader.connections}
        start, end = int(reader.start_time), int(reader.end_time)
        if not any(counts.values()) and reader.message_count:  # a storage without per-connection counts
            for c, _, _ in reader.messages():
                counts[c.id] += 1
        span = max(end - start, 0) * 1e-9
        topics: dict[str, dict[str, Any]] = {}
        for c in reader.connections:
            t = topics.setdefault(c.topic, {"topic": c.topic, "type": c.msgtype, "count": 0})
            t["count"] += counts.get(c.id, 0)
        for t in topics.values():
            t["rate_hz"] = (t["count"] - 1) / span if t["count"] > 1 and span > 0 else None
        camera = None
        infos = [c for c in reader.connections if c.msgtype == "sensor_msgs/msg/CameraInfo"]
        if infos:
            for c, _, raw in reader.messages(connections=infos[:1]):
                msg = reader.deserialize(raw, c.msgtype)
                camera = (int(msg.width), int(msg.height))
                break
        storage = "mcap" if any(Path(path).glob("*.mcap")) or str(path).endswith(".mcap") else "sqlite3"
        return {"path": str(path), "storage": storage, "start_s": start * 1e-9, "end_s": end * 1e-9,
                "duration_s": span, "messages": sum(t["count"] for t in topics.values()),
                "topics": sorted(topics.values(), key=lambda t: t["topic"]), "camera": camera,
                "custom_data": read_custom_data(path) if Path(path).is_dir() else {}}
    finally:
        reader.close()
