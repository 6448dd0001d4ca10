"""``xen bag play --wait-for-subscribers``: every subscriber of a topic, not the first.

The ``tracks`` topic is read by two experts (interaction and behavior). A replay that starts when only one of
them is matched loses the other's first box message (reliable QoS delivers only to matched readers), so
:func:`xen_ros.tools.bag_play.wait_for_subscribers` waits for as many as expected and as many as the ROS graph
knows. The graph itself may know only the first reader when the wait starts (the second expert's scores would
start one frame late), so a lockstep replay also expects one subscriber per expert that is up on each of its
input topics (:func:`expert_subscribers`).
"""
from __future__ import annotations

import time

import pytest

pytest.importorskip("rclpy")

from xen_ros.tools.bag_play import expert_subscribers, wait_for_subscribers


class FakePub:
    """A publisher whose matched count grows by one every ``step`` polls, up to ``final``."""

    def __init__(self, final: int, step: int = 3) -> None:
        self.final, self.step, self.calls = final, step, 0

    def get_subscription_count(self) -> int:
        self.calls += 1
        return min(self.final, self.calls // self.step)


class FakeNode:
    def __init__(self, graph: dict[str, int]) -> None:
        self.graph = graph

    def count_subscribers(self, topic: str) -> int:
        return self.graph.get(topic, 0)


def test_waits_for_every_subscriber_the_graph_knows():
    pub = FakePub(final=2)
    short = wait_for_subscribers(FakeNode({"/tracks": 2}), {"/tracks": pub}, timeout=10.0, poll=0.001)
    assert short == {}
    assert pub.calls >= 6  # the first matched subscriber (call 3) was not enough: it went on to the second


def test_one_expected_subscriber_returns_at_the_first_match():
    """Same fake with one subscriber in the graph: the wait returns at the first match (with two it goes on)."""
    pub = FakePub(final=2)
    assert wait_for_subscribers(FakeNode({"/tracks": 1}), {"/tracks": pub}, timeout=10.0, poll=0.001) == {}
    assert pub.calls == 3


def test_expected_count_beyond_the_graph_and_timeout_reports_short():
    pub = FakePub(final=1, step=1)
    t0 = time.monotonic()
    short = wait_for_subscribers(FakeNode({"/tracks": 1}), {"/tracks": pub}, timeout=0.2,
                                 expected={"/tracks": 2}, poll=0.01)
    assert short == {"/tracks": (1, 2)}
    assert 0.15 <= time.monotonic() - t0 < 5.0
    assert wait_for_subscribers(FakeNode({}), {"/tracks": FakePub(0)}, timeout=0.0) == {}  # no wait asked


def test_real_graph_two_subscriptions():
    """rclpy: the publisher's wait ends only once both subscriptions of the topic are matched."""
    import rclpy
    from sensor_msgs.msg import PointCloud2

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = rclpy.create_node("xen_test_wait_pub", context=ctx)
        reader = rclpy.create_node("xen_test_wait_sub", context=ctx)
        pub = node.create_publisher(PointCloud2, "/tracks", 10)
        reader.create_subscription(PointCloud2, "/tracks", lambda m: None, 10)
        assert wait_for_subscribers(node, {"/tracks": pub}, timeout=20.0) == {}
        assert wait_for_subscribers(node, {"/tracks": pub}, timeout=0.3, expected={"/tracks": 2}) == {
            "/tracks": (1, 2)}
        reader.create_subscription(PointCloud2, "/tracks", lambda m: None, 10)
        assert wait_for_subscribers(node, {"/tracks": pub}, timeout=20.0) == {}
        assert pub.get_subscription_count() == 2
    finally:
        rclpy.shutdown(context=ctx)


def test_lockstep_expects_one_subscriber_per_expert_on_its_inputs():
    from xen_core.experts import fused_experts, get

    assert expert_subscribers(fused_experts()) == {"/tracks": 2}
    assert expert_subscribers([get("scene")]) == {}
    # the graph knows one reader of /tracks, the experts say two: the wait goes on for the second
    pub = FakePub(final=2, step=3)
    assert wait_for_subscribers(FakeNode({"/tracks": 1}), {"/tracks": pub}, timeout=5.0,
                                expected=expert_subscribers(fused_experts()), poll=0.001) == {}
    assert pub.calls >= 6
