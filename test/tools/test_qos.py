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
