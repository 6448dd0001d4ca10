"""``xen run --single-process`` on more than one executor thread: :class:`NodeParallelExecutor`.

* ``test_nodes_run_side_by_side_one_callback_per_node_in_order``: three nodes whose callbacks sleep (the GIL
  released, as the networks release it) on a 2-thread executor: two callbacks run at once, never more, never
  two of one node, and each node takes its messages in order; the thread that waits is not busy meanwhile.
* ``test_shutdown_waits_for_the_running_callback`` and ``test_a_callback_error_is_raised_by_spin_once``.
* ``test_check_one_group_per_node``: a node with an entity outside its default callback group is refused.
* ``test_sigterm_and_sigint_stop_the_single_process_graph_cleanly``: ``xen run --single-process
  --executor-threads 2`` with the fake scorers, fed frames: SIGTERM (then, in a second run, SIGINT) while
  frames flow stops it with status 0 and ``stopped``.

The lockstep equality of the single process on two threads is ``test_ros_e2e.py``'s ``[single-2]`` tests.
"""
from __future__ import annotations

import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import FakeBehavior, FakeInteraction, FakeScene  # noqa: E402
from ros_harness import reliable, ros_context, ros_env, write_params  # noqa: E402

pytestmark = pytest.mark.ros

SLEEP = 0.05  # each callback's "work" (time.sleep releases the GIL, as the networks do)


def _make_nodes(ctx, names, log, lock):
    import rclpy
    from std_msgs.msg import Int32

    nodes = []
    for name in names:
        node = rclpy.create_node(name, context=ctx)

        def cb(msg, name=name):
            t0 = time.monotonic()
            time.sleep(SLEEP)
            with lock:
                log.append((name, msg.data, t0, time.monotonic(), threading.get_ident()))

        node.create_subscription(Int32, f"t_{name}", cb, reliable(100))
        nodes.append(node)
    return nodes


def _max_overlap(intervals) -> int:
    events = sorted([(a, 1) for a, _ in intervals] + [(b, -1) for _, b in intervals], key=lambda e: (e[0], e[1]))
    now = best = 0
    for _, d in events:
        now += d
        best = max(best, now)
    return best


def test_nodes_run_side_by_side_one_callback_per_node_in_order():
    import rclpy
    from std_msgs.msg import Int32

    from xen_ros.tools.single_process import NodeParallelExecutor, check_one_group_per_node

    names, n = ("a", "b", "c"), 8
    log: list = []
    lock = threading.Lock()
    with ros_context() as ctx:
        nodes = _make_nodes(ctx, names, log, lock)
        io = rclpy.create_node("xen_test_io", context=ctx)
        pubs = {m: io.create_publisher(Int32, f"t_{m}", reliable(100)) for m in names}
        ex = NodeParallelExecutor(2, context=ctx)
        for node in nodes:
            check_one_group_per_node(node)
            ex.add_node(node)
        try:
            t_end = time.monotonic() + 30
            while any(p.get_subscription_count() < 1 for p in pubs.values()) and time.monotonic() < t_end:
                time.sleep(0.02)
            for k in range(n):
                for p in pubs.values():
                    p.publish(Int32(data=k))
            t0, c0 = time.monotonic(), time.thread_time()
            while len(log) < n * len(names) and time.monotonic() < t_end:
                ex.spin_once(timeout_sec=0.1)
            wall, cpu = time.monotonic() - t0, time.thread_time() - c0
        finally:
            ex.shutdown()
            for node in [*nodes, io]:
                node.destroy_node()
    assert len(log) == n * len(names), log
    for m in names:
        mine = [r for r in log if r[0] == m]
        assert [r[1] for r in mine] == list(range(n)), f"node {m} took its messages out of order: {mine}"
        assert _max_overlap([(r[2], r[3]) for r in mine]) == 1, f"node {m} ran two callbacks at once"
    every = [(r[2], r[3]) for r in log]
    assert _max_overlap(every) == 2  # two at once (the pool), never three
    assert len({r[4] for r in log}) == 2  # on the two worker threads, not the waiting one
    # the waiting thread blocks while both workers are busy (~1 % of the wall time here); rclpy 7.1's
    # MultiThreadedExecutor yields and resubmits a queued task (ros2/rclpy#1452): 11 % in this very test.
    # Thread CPU time, not wall: a loaded machine makes the wall time longer, not this thread's CPU.
    assert cpu < 0.05 * wall, (cpu, wall)


def test_shutdown_waits_for_the_running_callback():
    import rclpy
    from std_msgs.msg import Int32

    from xen_ros.tools.single_process import NodeParallelExecutor

    log: list = []
    with ros_context() as ctx:
        (node,) = _make_nodes(ctx, ("a",), log, threading.Lock())
        io = rclpy.create_node("xen_test_io", context=ctx)
        pub = io.create_publisher(Int32, "t_a", reliable(10))
        ex = NodeParallelExecutor(2, context=ctx)
        ex.add_node(node)
        t_end = time.monotonic() + 30
        while pub.get_subscription_count() < 1 and time.monotonic() < t_end:
            time.sleep(0.02)
        pub.publish(Int32(data=1))
        while not ex._queued and time.monotonic() < t_end:  # until the callback is handed to a worker
            ex.spin_once(timeout_sec=0.05)
        ex.shutdown()
        assert len(log) == 1  # it finished before shutdown returned
        node.destroy_node()
        io.destroy_node()


def test_a_callback_error_is_raised_by_spin_once():
    import rclpy
    from std_msgs.msg import Int32

    from xen_ros.tools.single_process import NodeParallelExecutor

    with ros_context() as ctx:
        node = rclpy.create_node("a", context=ctx)

        def boom(msg):
            raise RuntimeError(f"bad {msg.data}")

        node.create_subscription(Int32, "t_a", boom, reliable(10))
        io = rclpy.create_node("xen_test_io", context=ctx)
        pub = io.create_publisher(Int32, "t_a", reliable(10))
        ex = NodeParallelExecutor(2, context=ctx)
        ex.add_node(node)
        try:
            t_end = time.monotonic() + 30
            while pub.get_subscription_count() < 1 and time.monotonic() < t_end:
                time.sleep(0.02)
            pub.publish(Int32(data=7))
            with pytest.raises(RuntimeError, match="bad 7"):
                while time.monotonic() < t_end:
                    ex.spin_once(timeout_sec=0.05)
        finally:
            ex.shutdown()
            node.destroy_node()
            io.destroy_node()


def test_check_one_group_per_node():
    import rclpy
    from rclpy.callback_groups import ReentrantCallbackGroup
    from std_msgs.msg import Int32

    from xen_core.errors import XenError
    from xen_ros.tools.single_process import check_one_group_per_node, make_executor

    with ros_context() as ctx:
        node = rclpy.create_node("a", context=ctx)
        node.create_subscription(Int32, "t", lambda m: None, 10)
        node.create_timer(1.0, lambda: None)
        check_one_group_per_node(node)
        node.create_subscription(Int32, "u", lambda m: None, 10, callback_group=ReentrantCallbackGroup())
        with pytest.raises(XenError, match="a: a subscription outside the node's callback group"):
            check_one_group_per_node(node)
        node.destroy_node()
    with pytest.raises(XenError, match=r"--executor-threads must be 1\.\.16, got 0"):
        make_executor(0)


def _fake_params(tmp: Path) -> Path:
    cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
    cal.save(tmp / "cal.json")
    box = {"image_width": 64, "image_height": 48}
    return write_params(tmp / "params.yaml", {
        "scene_expert": {"scorer_class": "harness:FakeScene"},
        "interaction_expert": {"scorer_class": "harness:FakeInteraction", **box},
        "behavior_expert": {"scorer_class": "harness:FakeBehavior", **box},
        "fusion": {"calibration_file": str(tmp / "cal.json"), "max_wait": 0.5}})


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_sigterm_and_sigint_stop_the_single_process_graph_cleanly(tmp_path, sig):
    import os

    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from sensor_msgs.msg import Image, PointCloud2

    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.images import rgb_to_image

    env = ros_env(tmp_path)
    params = _fake_params(tmp_path)
    log = tmp_path / "run.log"
    with open(log, "w") as lf:
        run = subprocess.Popen([sys.executable, "-m", "xen_ros.cli", "run", "--params", str(params),
                                "--fusion-experts", "ffp,str,int,beh",  # every expert fused
                                "--single-process", "--executor-threads", "2"], env=env, stdout=lf,
                               stderr=subprocess.STDOUT)
    os.environ["ROS_DOMAIN_ID"] = env["ROS_DOMAIN_ID"]
    fused: list = []
    try:
        with ros_context() as ctx:
            io = rclpy.create_node("xen_test_feed", context=ctx)
            io.create_subscription(DiagnosticArray, "xen/fusion/state", fused.append, reliable(100))
            img = io.create_publisher(Image, "camera/image_raw", reliable(10))
            box = io.create_publisher(PointCloud2, "tracks", reliable(10))
            from rclpy.executors import SingleThreadedExecutor

            ex = SingleThreadedExecutor(context=ctx)
            ex.add_node(io)
            rgb = np.zeros((48, 64, 3), np.uint8)
            k, t_end = 0, time.monotonic() + 240
            while len(fused) < 10 and time.monotonic() < t_end and run.poll() is None:
                ns = time.time_ns()
                box.publish(boxes_to_cloud(Boxes.from_pixels([(1, 10.0 + k, 20.0, 8.0, 6.0)]), ns))
                rgb[...] = k % 255
                img.publish(rgb_to_image(rgb, ns))
                k += 1
                ex.spin_once(timeout_sec=0.1)
            assert len(fused) >= 10, log.read_text()
            run.send_signal(sig)  # while frames still flow
            for _ in range(5):
                ns = time.time_ns()
                box.publish(boxes_to_cloud(Boxes.from_pixels([(1, 10.0, 20.0, 8.0, 6.0)]), ns))
                img.publish(rgb_to_image(rgb, ns))
                ex.spin_once(timeout_sec=0.02)
            ex.shutdown()
            io.destroy_node()
        rc = run.wait(timeout=60)
    finally:
        if run.poll() is None:
            run.kill()
            run.wait()
    text = log.read_text()
    assert rc == 0, text
    assert "single process (2 threads, one callback per node)" in text and "[xen run] stopped" in text, text
    assert "Traceback" not in text, text
