"""The subscription QoS helper and the compatibility rule, against rclpy's own ``qos_check_compatible``."""
from __future__ import annotations

import itertools

import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSCompatibility, QoSProfile,  # noqa: E402
                       ReliabilityPolicy, qos_check_compatible)

from xen_core.errors import XenError  # noqa: E402
from xen_ros.messages.qos import qos_compatible, QOS_KINDS, subscription_qos  # noqa: E402

R, D = ReliabilityPolicy, DurabilityPolicy
PUBLISHERS = [QoSProfile(depth=10, reliability=r, durability=d)
              for r, d in itertools.product((R.RELIABLE, R.BEST_EFFORT), (D.VOLATILE, D.TRANSIENT_LOCAL))]


def test_profiles():
    s = subscription_qos("sensor_data", 5)
    assert (s.reliability, s.durability, s.history, s.depth) == (R.BEST_EFFORT, D.VOLATILE, HistoryPolicy.KEEP_LAST, 5)
    r = subscription_qos("reliable", 7)
    assert (r.reliability, r.durability, r.depth) == (R.RELIABLE, D.VOLATILE, 7)
    d = subscription_qos("default", 3)
    assert d.depth == 3 and d.reliability == QoSProfile(depth=1).reliability


def test_sensor_data_connects_to_every_publisher_reliable_not_to_best_effort():
    # hand-written expectations (the issue: a best-effort tracker never connected)
    assert all(qos_compatible(p, subscription_qos("sensor_data")) for p in PUBLISHERS)
    got = [qos_compatible(p, subscription_qos("reliable")) for p in PUBLISHERS]
    assert got == [True, True, False, False]  # reliable publishers only


@pytest.mark.parametrize("kind", QOS_KINDS)
def test_rule_matches_rclpy(kind):
    sub = subscription_qos(kind)
    for sub_ in (sub, QoSProfile(depth=1, reliability=R.RELIABLE, durability=D.TRANSIENT_LOCAL)):
        for pub in PUBLISHERS:
            ok = qos_check_compatible(pub, sub_)[0] != QoSCompatibility.ERROR
            assert qos_compatible(pub, sub_) == ok, (pub, sub_)


def test_bad_kind_is_one_line():
    with pytest.raises(XenError, match="qos must be one of sensor_data"):
        subscription_qos("best_effort")
    with pytest.raises(XenError, match="depth"):
        subscription_qos("reliable", 0)


def _timed(deadline_s: float, lease_s: float, liveliness=None, **kw) -> QoSProfile:
    from rclpy.duration import Duration
    from rclpy.qos import LivelinessPolicy

    q = QoSProfile(depth=10, **kw)
    if deadline_s:
        q.deadline = Duration(nanoseconds=int(deadline_s * 1e9))
    if lease_s:
        q.liveliness_lease_duration = Duration(nanoseconds=int(lease_s * 1e9))
    q.liveliness = liveliness or LivelinessPolicy.AUTOMATIC
    return q


def test_deadline_and_liveliness_rule_matches_rclpy():
    """Requested deadline and lease at least the offered ones (0 = unset: infinite), MANUAL_BY_TOPIC only from
    a publisher that offers it: the rule agrees with rclpy's on every pair of the grid."""
    from rclpy.qos import LivelinessPolicy

    L = LivelinessPolicy
    grid = [(d, s, lv) for d in (0.0, 0.3, 0.5) for s in (0.0, 1.0, 2.0) for lv in (L.AUTOMATIC, L.MANUAL_BY_TOPIC)]
    pairs = 0
    for (pd, ps, plv), (sd, ss, slv) in itertools.product(grid, grid):
        pub, sub = _timed(pd, ps, plv), _timed(sd, ss, slv)
        ok = qos_check_compatible(pub, sub)[0] != QoSCompatibility.ERROR
        assert qos_compatible(pub, sub) == ok, ((pd, ps, plv), (sd, ss, slv), qos_check_compatible(pub, sub))
        pairs += not ok
    assert pairs > 0  # the grid has incompatible pairs: the rule is exercised both ways


def test_fusion_outputs_match_subscribers_with_and_without_deadline_and_liveliness():
    from rclpy.duration import Duration
    from rclpy.qos import LivelinessPolicy

    from xen_ros.messages.qos import output_qos

    offered = output_qos(10, 0.3, 1.0)
    alarm = output_qos(1, 0.3, 1.0, latched=True)
    assert (alarm.durability, alarm.reliability, alarm.depth) == (D.TRANSIENT_LOCAL, R.RELIABLE, 1)
    assert offered.deadline == Duration(seconds=0.3) and offered.liveliness == LivelinessPolicy.AUTOMATIC
    assert offered.liveliness_lease_duration == Duration(seconds=1)
    plain = [QoSProfile(depth=10), subscription_qos("reliable"), subscription_qos("sensor_data")]
    latched = QoSProfile(depth=1, reliability=R.RELIABLE, durability=D.TRANSIENT_LOCAL)
    watch = _timed(0.5, 2.0, reliability=R.RELIABLE)  # the planner of docs/ros.md: longer deadline and lease
    latched_watch = _timed(0.5, 2.0, durability=D.TRANSIENT_LOCAL, reliability=R.RELIABLE)
    for sub in plain + [watch]:
        assert qos_compatible(offered, sub) and qos_check_compatible(offered, sub)[0] != QoSCompatibility.ERROR
    for sub in plain + [latched, watch, latched_watch]:  # the alarm stays transient local
        assert qos_compatible(alarm, sub) and qos_check_compatible(alarm, sub)[0] != QoSCompatibility.ERROR
    assert not qos_compatible(offered, latched_watch)
    assert not qos_compatible(offered, _timed(0.2, 2.0)) and not qos_compatible(offered, _timed(0.5, 0.5))
    none = output_qos(10)  # deadline and lease 0: nothing offered, as before
    assert none.deadline.nanoseconds == 0 and none.liveliness_lease_duration.nanoseconds == 0
