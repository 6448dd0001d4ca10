"""What every message family shares: :class:`ConversionError` and the stamps (``builtin_interfaces/Time``)."""
from __future__ import annotations

from typing import Any

from xen_core.errors import XenError


class ConversionError(XenError):
    """A message that cannot be converted; ``reason`` is the diagnostics counter key."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


def stamp_to_ns(stamp: Any) -> int:
    """``builtin_interfaces/Time`` (rclpy or rosbags) -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def ns_to_stamp(ns: int):
    """Integer nanoseconds -> ``builtin_interfaces/Time``."""
    from builtin_interfaces.msg import Time

    ns = int(ns)
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def sec_to_ns(t: float) -> int:
    """Seconds (float) -> integer nanoseconds, rounded to the nearest ns."""
    return int(round(float(t) * 1e9))


def header(stamp_ns: int, frame_id: str):
    """A ``std_msgs/Header`` of ``stamp_ns`` and ``frame_id``."""
    from std_msgs.msg import Header

    return Header(stamp=ns_to_stamp(stamp_ns), frame_id=frame_id)
