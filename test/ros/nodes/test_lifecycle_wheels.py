"""``rclpy.lifecycle`` works from the pip wheels (ros-jazzy-rclpy), which the lifecycle nodes of xen rely on.

A LifecycleNode is configured and activated through its own API, then driven through the standard
``get_state`` / ``change_state`` services from a second node, as ``ros2 lifecycle`` would.
"""
from __future__ import annotations

import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")
lifecycle = pytest.importorskip("rclpy.lifecycle", reason="rclpy.lifecycle not importable")


def test_lifecycle_node_configure_activate_and_services():
    import rclpy
    from lifecycle_msgs.msg import Transition
    from lifecycle_msgs.srv import ChangeState, GetState
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
    from std_msgs.msg import String

    calls = []

    class Probe(LifecycleNode):
        def on_configure(self, state):
            calls.append(("configure", state.label))
            return TransitionCallbackReturn.SUCCESS

        def on_activate(self, state):
            calls.append(("activate", state.label))
            return super().on_activate(state)

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = Probe("xen_lifecycle_probe", context=ctx)
        pub = node.create_lifecycle_publisher(String, "xen_lifecycle_probe/out", 10)
        assert node.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert node.trigger_activate() == TransitionCallbackReturn.SUCCESS
        assert calls == [("configure", "unconfigured"), ("activate", "inactive")]
        assert pub.is_activated
        client = rclpy.create_node("xen_lifecycle_client", context=ctx)
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        ex.add_node(client)
        get = client.create_client(GetState, "/xen_lifecycle_probe/get_state")
        change = client.create_client(ChangeState, "/xen_lifecycle_probe/change_state")
        assert get.wait_for_service(timeout_sec=30) and change.wait_for_service(timeout_sec=30)

        def call(cli, req):
            f = cli.call_async(req)
            ex.spin_until_future_complete(f, timeout_sec=30)
            assert f.done()
            return f.result()

        assert call(get, GetState.Request()).current_state.label == "active"
        assert call(change, ChangeState.Request(transition=Transition(id=Transition.TRANSITION_DEACTIVATE))).success
        assert call(get, GetState.Request()).current_state.label == "inactive"
        assert not pub.is_activated
        ex.shutdown()
        client.destroy_node()
        node.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)
