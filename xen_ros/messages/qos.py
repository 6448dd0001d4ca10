"""QoS of the xen subscriptions (REP 2003): :func:`subscription_qos` and :func:`qos_compatible`."""
from __future__ import annotations

from typing import Any

from xen_core.errors import XenError

#: ``qos`` parameter values of a subscription (:func:`subscription_qos`).
QOS_KINDS = ("sensor_data", "reliable", "default")


def subscription_qos(kind: str = "sensor_data", depth: int = 10):
    """The QoS of an input subscription (camera, camera_info, boxes) from a parameter string.

    * ``sensor_data`` (default): best effort, volatile, keep last ``depth`` -- REP 2003's choice for
      sensor subscriptions. It matches **both** reliable and best-effort publishers (a best-effort
      subscription accepts a reliable writer; the converse does not hold), and volatile or
      transient-local ones; a slow node drops old frames instead of stalling the publisher.
    * ``reliable``: reliable, volatile, keep last ``depth``: every message of a reliable publisher
      (a bag replay), but no match with a best-effort publisher (most camera drivers and trackers).
    * ``default``: rclpy's default profile with this depth (reliable, volatile, keep last in Jazzy).

    Args:
        kind: One of :data:`QOS_KINDS`.
        depth: History depth (>= 1).

    Raises:
        XenError: Unknown kind or depth < 1 (one line, for a node parameter).
    """
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    if kind not in QOS_KINDS:
        raise XenError(f"qos must be one of {'|'.join(QOS_KINDS)}, got {kind!r}")
    if int(depth) < 1:
        raise XenError(f"qos depth must be >= 1, got {depth}")
    if kind == "default":
        return QoSProfile(depth=int(depth))
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=int(depth),
                      reliability=ReliabilityPolicy.BEST_EFFORT if kind == "sensor_data" else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


def qos_compatible(publisher: Any, subscription: Any) -> bool:
    """Whether a publisher and a subscription QoS connect (the request-vs-offered rule of DDS / ROS 2).

    A subscription asking for more than the publisher offers does not match: a reliable subscription
    needs a reliable publisher, a transient-local subscription a transient-local publisher. (Deadline
    and liveliness are not used by xen.)
    """
    from rclpy.qos import DurabilityPolicy, ReliabilityPolicy

    if (subscription.reliability == ReliabilityPolicy.RELIABLE
            and publisher.reliability == ReliabilityPolicy.BEST_EFFORT):
        return False
    if (subscription.durability == DurabilityPolicy.TRANSIENT_LOCAL
            and publisher.durability == DurabilityPolicy.VOLATILE):
        return False
    return True
