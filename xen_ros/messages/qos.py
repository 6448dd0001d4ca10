"""QoS of the xen subscriptions (REP 2003) and of the fusion's outputs: :func:`subscription_qos`,
:func:`output_qos` and :func:`qos_compatible`."""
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


def output_qos(depth: int, deadline_s: float = 0.0, lease_s: float = 0.0, latched: bool = False):
    """The QoS a fusion output offers (``anomaly_score``, ``anomaly_alarm``, ``xen/fusion/state``).

    Reliable, keep last ``depth``, transient local when ``latched`` (the alarm: a late subscriber gets the
    latest value). It *offers* a deadline of ``deadline_s`` (the longest gap between two messages) and
    ``AUTOMATIC`` liveliness with a lease of ``lease_s`` (the middleware asserts it for the process), so
    that a subscriber that requests them learns from the middleware itself when the fusion stalls (a
    requested-deadline-missed event) or its process is gone (a liveliness-changed event). A subscriber that
    requests neither still matches (an unset deadline or lease is infinite, and any offer satisfies it);
    one that requests a shorter deadline or lease than offered does not (:func:`qos_compatible`).

    Args:
        depth: History depth (>= 1).
        deadline_s: Offered deadline in seconds; 0: none (infinite).
        lease_s: Liveliness lease duration in seconds; 0: the middleware's default (infinite).
        latched: Transient local durability.
    """
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy

    kw = {}
    if deadline_s > 0:
        kw["deadline"] = Duration(nanoseconds=int(round(deadline_s * 1e9)))
    if lease_s > 0:
        kw.update(liveliness=LivelinessPolicy.AUTOMATIC,
                  liveliness_lease_duration=Duration(nanoseconds=int(round(lease_s * 1e9))))
    return QoSProfile(depth=int(depth), reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE, **kw)


def qos_compatible(publisher: Any, subscription: Any) -> bool:
    """Whether a publisher and a subscription QoS connect (the request-vs-offered rule of DDS / ROS 2).

    A subscription asking for more than the publisher offers does not match: a reliable subscription
    needs a reliable publisher, a transient-local subscription a transient-local publisher; a requested
    deadline must be at least the offered one, a requested liveliness lease at least the offered lease,
    and ``MANUAL_BY_TOPIC`` liveliness a publisher that offers it (a zero duration is unset: infinite).
    """
    from rclpy.qos import DurabilityPolicy, LivelinessPolicy, ReliabilityPolicy

    if (subscription.reliability == ReliabilityPolicy.RELIABLE
            and publisher.reliability == ReliabilityPolicy.BEST_EFFORT):
        return False
    if (subscription.durability == DurabilityPolicy.TRANSIENT_LOCAL
            and publisher.durability == DurabilityPolicy.VOLATILE):
        return False

    def ns(d: Any) -> float:
        n = int(d.nanoseconds)
        return float("inf") if n == 0 else float(n)

    if ns(subscription.deadline) < ns(publisher.deadline):
        return False
    if ns(subscription.liveliness_lease_duration) < ns(publisher.liveliness_lease_duration):
        return False
    if (subscription.liveliness == LivelinessPolicy.MANUAL_BY_TOPIC
            and publisher.liveliness != LivelinessPolicy.MANUAL_BY_TOPIC):
        return False
    return True
