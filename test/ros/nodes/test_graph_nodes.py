"""The nodes in-process: parameter sets all-or-nothing, lifecycle nodes, empty clouds, the recent window of bad
boxes, boxes before the first camera_info, the fusion's first /diagnostics, the lost-message counter.

Uses the fakes of ``harness`` and the graphs of ``ros_harness`` (one executor, no subprocess).
"""
from __future__ import annotations

import math
import time

import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import fake_calibration as cal, FakeInteraction, FakeScene, make_clip  # noqa: E402
from ros_harness import closing, FusionHarness, Graph, level_name as _lv, param as _p, ros_context  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture()
def harness():
    yield from closing(FusionHarness)


# ----------------------------------------------------------------------------------------------- parameters
def test_refused_atomic_set_has_no_side_effect(harness):
    """``[alarm_on_margin=0.7, alarm_n=2]`` with ``alarm_k = 3``: refused as a whole; the gate in use is the
    same object with the same values as ``get`` reports (no gate of the refused margin is built)."""
    h = harness(calibration=cal())
    f = h.fusion
    gate, cfg = f.gate, dict(f.alarm_cfg)
    r = f.set_parameters_atomically([_p("alarm_on_margin", 0.7), _p("alarm_n", 2)])
    assert not r.successful and "k <= n" in r.reason, r.reason
    assert f.gate is gate and f.alarm_cfg == cfg
    assert f.get_parameter("alarm_on_margin").value == 0.0 and f.get_parameter("alarm_n").value == 5
    # a consistent batch that a one-by-one application would refuse (k = 7 before n = 8): accepted, one gate
    r = f.set_parameters_atomically([_p("alarm_k", 7), _p("alarm_n", 8), _p("alarm_mode", "k_of_n")])
    assert r.successful, r.reason
    assert f.gate is not gate and (f.gate.mode, f.gate.k, f.gate.n) == ("k_of_n", 7, 8)
    assert {k: f.get_parameter(f"alarm_{k}").value for k in ("k", "n", "mode")} == {"k": 7, "n": 8,
                                                                                    "mode": "k_of_n"}


def test_alarm_k_above_n_refused_in_every_mode(harness):
    """``alarm_k > alarm_n`` is refused also in threshold mode (so that a later switch to k_of_n cannot fail)."""
    h = harness(calibration=cal())
    f = h.fusion
    (r,) = f.set_parameters([_p("alarm_k", 9)])
    assert not r.successful and "k <= n" in r.reason
    (r,) = f.set_parameters([_p("alarm_mode", "k_of_n")])
    assert r.successful, r.reason
    from xen_core.errors import XenError

    with pytest.raises(XenError, match="k <= n"):
        harness(calibration=cal(), overrides={"alarm_k": 7, "alarm_n": 5})  # threshold mode, at start too


def test_fusion_first_diagnostics_not_ok_before_calibration(harness):
    """No calibration yet, well within ``stale_after``: the first /diagnostics is WARN naming what it waits for."""
    h = harness(overrides={"diagnostics_period": 0.1})
    assert h.spin_until(lambda: len(h.fusion_diag()) >= 1, 10.0)
    level, msg, values = h.fusion_diag()[0]
    assert _lv(level) == "WARN" and "waiting for calibration" in msg, (level, msg)
    h.publish_calibrations(cal())
    assert h.spin_until(lambda: h.fusion.fusion is not None, 10.0)
    n = len(h.fusion_diag())
    assert h.spin_until(lambda: len(h.fusion_diag()) > n and _lv(h.fusion_diag()[-1][0]) == "OK", 10.0)


# ----------------------------------------------------------------------------------------------- lifecycle
def test_lifecycle_transitions_of_a_managed_expert_and_fusion():
    """``autostart:=false``: the node is unconfigured (no scorer, no topic); configure builds the scorer and the
    topics, activate publishes the latched calibration and scores, deactivate stops them, cleanup destroys
    them; the fusion takes a latched calibration also while inactive."""
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from diagnostic_msgs.msg import DiagnosticArray
    from lifecycle_msgs.msg import State
    from rclpy.lifecycle import TransitionCallbackReturn
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import PointCloud2

    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.nodes.expert_node import GenericExpertNode
    from xen_ros.nodes.fusion_node import FusionNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    off = [Parameter("autostart", value=False), Parameter("image_width", value=32),
           Parameter("image_height", value=18)]
    inter = GenericExpertNode("interaction", scorer=FakeInteraction(), context=ctx, parameter_overrides=off)
    fusion = FusionNode(context=ctx, parameter_overrides=[Parameter("autostart", value=False),
                                                          Parameter("experts", value="int")])
    io = rclpy.create_node("xen_lc_io", context=ctx)
    q = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    pub = io.create_publisher(PointCloud2, "tracks", q)
    got = []
    io.create_subscription(DiagnosticArray, "xen/interaction/scores", got.append, q)
    ex = SingleThreadedExecutor(context=ctx)
    for n in (inter, fusion, io):
        ex.add_node(n)

    def spin_until(cond, timeout=10.0):
        t_end = time.monotonic() + timeout
        while time.monotonic() < t_end and not cond():
            ex.spin_once(timeout_sec=0.02)
        return bool(cond())

    def send(k):
        pub.publish(boxes_to_cloud(Boxes.from_pixels([(1, 3 + k, 4, 5, 6)]), k * 100_000_000))

    try:
        assert inter.lifecycle_state() == "unconfigured" and fusion.lifecycle_state() == "unconfigured"
        assert not any(s.topic_name.endswith("tracks") for s in inter.subscriptions)
        assert inter.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert fusion.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert inter.lifecycle_state() == "inactive" and inter.scorer is not None
        assert any(s.topic_name.endswith("tracks") for s in inter.subscriptions)
        send(0)  # inactive: dropped, counted
        assert spin_until(lambda: inter.inactive_drops >= 1)
        assert not got
        assert inter.trigger_activate() == TransitionCallbackReturn.SUCCESS
        # the fusion (inactive) took the latched calibration the expert published on activate
        assert spin_until(lambda: "interaction" in fusion.calibrations.received), \
            "calibration not taken while inactive"
        assert fusion.trigger_activate() == TransitionCallbackReturn.SUCCESS
        assert spin_until(lambda: pub.get_subscription_count() >= 1)
        send(1)
        assert spin_until(lambda: len(got) == 1), "no score while active"
        assert inter.trigger_deactivate() == TransitionCallbackReturn.SUCCESS
        send(2)
        assert spin_until(lambda: inter.inactive_drops >= 2)
        assert len(got) == 1
        assert inter.trigger_cleanup() == TransitionCallbackReturn.SUCCESS
        assert inter.lifecycle_state() == "unconfigured"
        assert not any(s.topic_name.endswith("tracks") for s in inter.subscriptions)
        assert not any(p.topic_name.endswith("interaction/scores") for p in inter.publishers)
        # configured and activated again: scores again
        assert inter.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert inter.trigger_activate() == TransitionCallbackReturn.SUCCESS
        assert spin_until(lambda: pub.get_subscription_count() >= 1)
        send(3)
        assert spin_until(lambda: len(got) == 2)
        assert inter.trigger_shutdown() == TransitionCallbackReturn.SUCCESS
        assert inter._state_machine.current_state[0] == State.PRIMARY_STATE_FINALIZED
    finally:
        ex.shutdown()
        for n in (inter, fusion, io):
            n.destroy_node()
        rclpy.shutdown(context=ctx)


def test_configure_error_of_a_managed_node_is_one_line_and_stays_unconfigured(tmp_path):
    from rclpy.lifecycle import TransitionCallbackReturn
    from rclpy.parameter import Parameter

    from xen_ros.nodes.expert_node import GenericExpertNode

    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with ros_context() as ctx:
        n = GenericExpertNode("interaction", context=ctx, parameter_overrides=[
            Parameter("autostart", value=False), Parameter("checkpoint", value=str(bad))])
        assert n.trigger_configure() == TransitionCallbackReturn.FAILURE
        assert n.lifecycle_state() == "unconfigured" and n.config_error is not None
        assert "\n" not in str(n.config_error)
        n.destroy_node()


# ----------------------------------------------------------------------------------------------- box inputs
def test_empty_pointcloud_is_a_frame_without_objects():
    """An empty ``PointCloud2`` with no fields (what trackers send for "no objects"): not a bad ``fields``
    message; int and beh score it as a frame with no boxes, exactly like xen's own empty cloud."""
    from sensor_msgs.msg import PointCloud2

    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    frames, boxes = make_clip(6)
    runs = []
    for empty in (lambda s: boxes_to_cloud(Boxes(), s), lambda s: _bare_cloud(PointCloud2(), s)):
        g = Graph()
        try:
            for k, (rgb, fb) in enumerate(zip(frames, boxes)):
                s = k * 100_000_000
                g.publish(k, rgb, fb, cloud=empty(s) if k == 3 else None)
                assert g.spin_until(lambda: len(g.states) > k, 10.0), f"frame {k} not fused"
            st = [msg_to_fusion_state(m)[1] for m in g.states]
            assert g.inter.bad_counts.get("fields", 0) == 0 and g.beh.bad_counts.get("fields", 0) == 0
            assert {"int", "beh"} <= set(st[3]["contributed"]), st[3]
            runs.append([(x["x_int"], x["x_beh"]) for x in st])
        finally:
            g.close()
    assert runs[0] == runs[1]


def _bare_cloud(msg, stamp_ns: int):
    from xen_ros.messages.common import ns_to_stamp

    msg.header.stamp = ns_to_stamp(stamp_ns)
    return msg


def test_one_nan_box_warns_for_the_window_not_forever():
    """One NaN box: the box experts WARN for ``diagnostics_window`` seconds, then OK (the lifetime count stays
    in the values), not for the rest of the run."""
    from xen_ros.messages.boxes import Boxes, boxes_to_cloud

    g = Graph(overrides={"diagnostics_window": 0.5})
    try:
        g.inter.set_parameters([_p("diagnostics_window", 0.5)])
        frames, boxes = make_clip(3)
        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            s = k * 100_000_000
            cloud = boxes_to_cloud(Boxes.from_pixels([(1, math.nan, 1, 1, 1), (2, 5, 5, 2, 2)]), s) \
                if k == 1 else None
            g.publish(k, rgb, fb, cloud=cloud)
            assert g.spin_until(lambda: len(g.states) > k, 10.0)
        level, msg, values = g.inter.diagnostics_values()
        assert level == "warn" and "bad_boxes" in msg and values["bad_boxes"] == 1, (level, msg)
        t_end = time.monotonic() + 0.6
        while time.monotonic() < t_end:
            g.ex.spin_once(timeout_sec=0.05)
        level, msg, values = g.inter.diagnostics_values()
        assert level == "ok" and values["bad_boxes"] == 1, (level, msg)
    finally:
        g.close()


def test_boxes_before_the_first_camera_info_are_scored():
    """No image_width/height: box messages that come before the first camera_info wait for it and are scored
    with its size (not dropped as no_image_size: int starts on the first frame, as with the sizes given)."""
    from sensor_msgs.msg import CameraInfo, PointCloud2
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.diagnostics import msg_to_fusion_state
    from xen_ros.messages.images import rgb_to_image

    frames, boxes = make_clip(5)
    ref = Graph()  # with the sizes as parameters: the reference
    try:
        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            ref.publish(k, rgb, fb)
            assert ref.spin_until(lambda: len(ref.states) > k, 10.0)
        want = [msg_to_fusion_state(m)[1] for m in ref.states]
    finally:
        ref.close()
    g = Graph(overrides={"image_width": 0, "image_height": 0})
    try:
        q = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        info_pub = g.io.create_publisher(CameraInfo, "camera/camera_info", q)
        assert g.spin_until(lambda: info_pub.get_subscription_count() >= 2, 5.0)

        def info(s):
            m = CameraInfo(width=32, height=18)
            m.header.stamp.sec, m.header.stamp.nanosec = s // 10**9, s % 10**9
            return m

        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            s = k * 100_000_000
            g.box_pub.publish(boxes_to_cloud(Boxes.from_pixels([(t, *b) for t, b in fb.items()]), s))
            if k == 0:  # the boxes of frame 0 reach the expert before its camera_info
                assert g.spin_until(lambda: len(g.inter.boxes_in.waiting) == 1, 5.0)
            info_pub.publish(info(s))
            g.img_pub.publish(rgb_to_image(rgb, s))
            assert g.spin_until(lambda: len(g.states) > k, 10.0), f"frame {k} not fused"
        got = [msg_to_fusion_state(m)[1] for m in g.states]
        assert g.inter.bad_counts.get("no_image_size", 0) == 0
        assert [x["contributed"] for x in got] == [x["contributed"] for x in want]
        assert [x["x_int"] for x in got] == [x["x_int"] for x in want]
        assert g.inter.boxes_in.waited >= 1
    finally:
        g.close()


def test_message_lost_is_counted_at_the_input():
    """A message the middleware lost (a huge best-effort image) is counted as ``message_lost`` on the input."""
    from xen_ros.nodes.expert_node import GenericExpertNode

    with ros_context() as ctx:
        n = GenericExpertNode("scene", scorer=FakeScene(), context=ctx)

        class Info:
            total_count, total_count_change = 3, 2

        n.image_in.on_lost(Info())
        level, msg, values = n.diagnostics_values()
        assert n.bad_counts["message_lost"] == 2 and level == "warn" and "message_lost" in msg
        n.destroy_node()
