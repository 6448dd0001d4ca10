"""``xen run --single-process``: every node of the graph in one process, on one executor.

The nodes, their names, topics and parameters are exactly those of the multi-process graph (``xen run``), so
outside tools (a planner, ``xen bag record``, ``ros2 topic``) see the same graph; only the process layout
differs. One process loads torch and the inference runtime once.

``executor_threads`` (``xen run --executor-threads``, set by a profile: ``edge2`` 2) chooses the executor:

* 1: rclpy's ``SingleThreadedExecutor``: one callback at a time, so the nodes never compete for the cores,
  and a frame's work (scene + tracker + box experts) runs one node after the other on one core.
* N >= 2: :class:`NodeParallelExecutor`: up to N callbacks at once, **one per node**. Every entity of a xen node
  is in the node's own (default, mutually exclusive) callback group (checked by :func:`check_one_group_per_node`),
  so one node never runs two callbacks at once: each expert's stream is processed in order, exactly as on one
  thread, and lockstep replay still equals offline; different nodes run side by side, while the networks
  (OpenVINO, ONNX Runtime, torch, OpenCV) compute with the GIL released.
"""
from __future__ import annotations

import signal
import sys
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Sequence

from rclpy.executors import (ConditionReachedException, Executor, ExternalShutdownException, ShutdownException,
                             TimeoutException)

from xen_core.errors import XenError
from xen_ros.tools.profiles import MAX_EXECUTOR_THREADS


class NodeParallelExecutor(Executor):
    """Runs ready callbacks on ``threads`` worker threads; a node's callbacks stay mutually exclusive.

    The waiting thread (the one that calls :meth:`spin_once`) takes a free worker slot before it waits, so it
    blocks, without spinning, while every worker is busy; the middleware keeps the messages that come
    meanwhile (each subscription's ``qos_depth``) and they are taken in order when a node is free. rclpy's own
    ``MultiThreadedExecutor`` (Jazzy 7.1) yields a task again, without waiting, for as long as it is queued in
    its pool and not started, and submits it again (ros2/rclpy#1452, fixed upstream by #1547): a loop that
    holds the GIL while the workers want it. Here a task is submitted once, and the spinning thread waits until
    a worker has started it before it waits again (a task yielded again before its start is waited for too).

    Worker threads are created by :meth:`spin_once` in the thread that spins (after the nodes are built), so
    they inherit its floating-point environment (``torch.set_flush_denormal`` of the scene expert: the MXCSR
    flags are per thread and copied to a new thread). Under ``--managed`` the scene expert is configured later,
    in a callback on one worker; its ``update`` sets the flag on whichever worker runs it
    (:func:`~xen_core.experts.scene.scorer.flush_denormals_in_this_thread`).

    Args:
        threads: Worker threads (callbacks running at once), >= 1.
        context: The rclpy context.
    """

    def __init__(self, threads: int, *, context: Any = None) -> None:
        super().__init__(context=context)
        if int(threads) < 1:
            raise XenError(f"executor threads must be >= 1, got {threads}")
        self.threads = int(threads)
        self._slots = threading.BoundedSemaphore(self.threads)
        self._pool = ThreadPoolExecutor(self.threads, thread_name_prefix="xen-executor",
                                        initializer=_name_os_thread)
        self._queued: dict[Any, threading.Event] = {}  # submitted task -> set once a worker started it
        self._queued_lock = threading.Lock()
        self._errors: list[BaseException] = []
        #: What the spinning thread did: ``waits`` (calls), ``submitted`` callbacks, ``yielded_again`` (a task
        #: rclpy yielded again before its start), ``busy`` (every worker stayed busy for the timeout).
        self.counts = {"waits": 0, "submitted": 0, "yielded_again": 0, "busy": 0}

    def spin_once(self, timeout_sec: float | None = None) -> None:
        """Wait (at most ``timeout_sec``) for a free worker and a ready callback, and hand it to the worker.

        Raises:
            Exception: What a callback raised (in the worker), on the next call, as rclpy's executors do.
        """
        if self._errors:
            raise self._errors.pop(0)
        wait = None if timeout_sec is None or timeout_sec < 0 else float(timeout_sec)
        self.counts["waits"] += 1
        if not self._slots.acquire(timeout=wait):
            self.counts["busy"] += 1
            return  # every worker stayed busy
        submitted = False
        try:
            try:
                handler, _, _ = self.wait_for_ready_callbacks(timeout_sec=timeout_sec)
            except (ShutdownException, TimeoutException, ConditionReachedException):
                return
            with self._queued_lock:
                started = self._queued.get(handler)
                new = started is None
                if new:
                    started = self._queued[handler] = threading.Event()
            if not new:  # yielded again before a worker took it: wait for its start, never submit it twice
                self.counts["yielded_again"] += 1
                started.wait(wait)
                return
            self._pool.submit(self._run, handler, started)
            self.counts["submitted"] += 1
            submitted = True
            started.wait(wait)  # let the worker take it before the next wait (rclpy would yield it again)
        finally:
            if not submitted:
                self._slots.release()

    def _run(self, handler: Any, started: threading.Event) -> None:
        started.set()
        try:
            handler()
            exc = handler.exception()
            if exc is not None:
                self._errors.append(exc)
        except BaseException as e:  # noqa: BLE001 - reported in the spinning thread
            self._errors.append(e)
        finally:
            with self._queued_lock:
                self._queued.pop(handler, None)
            self._slots.release()

    def shutdown(self, timeout_sec: float | None = None) -> bool:
        """Let the running callbacks finish (the workers joined), then shut the executor down."""
        self._pool.shutdown(wait=True)  # (a submitted task still runs: cancelled, its coroutine would leak)
        return super().shutdown(timeout_sec)


def _name_os_thread() -> None:
    """Give a worker's OS thread the name ``xen-executor-K`` (``prctl(PR_SET_NAME)``, Linux; ``top -H``, ``xen
    bench``'s busy threads; Python 3.11 names only its own thread objects)."""
    try:
        import ctypes

        name = threading.current_thread().name.replace("_", "-")[:15].encode()
        ctypes.CDLL(None).prctl(15, ctypes.c_char_p(name), 0, 0, 0)  # PR_SET_NAME = 15
    except (OSError, AttributeError):
        pass


def check_one_group_per_node(node: Any) -> None:
    """Raise :class:`XenError` unless every entity of ``node`` is in its default, mutually exclusive callback
    group: the guarantee :class:`NodeParallelExecutor` gives (one callback of a node at a time) rests on it."""
    from rclpy.callback_groups import MutuallyExclusiveCallbackGroup

    group = node.default_callback_group
    if not isinstance(group, MutuallyExclusiveCallbackGroup):
        raise XenError(f"{node.get_name()}: its default callback group is not mutually exclusive")
    for kind in ("subscriptions", "timers", "services", "clients", "guards", "waitables"):
        for e in getattr(node, kind):
            if getattr(e, "callback_group", group) is not group:
                raise XenError(f"{node.get_name()}: a {kind[:-1]} outside the node's callback group: its callbacks "
                               "could run at once on a multi-threaded executor")


def make_executor(threads: int) -> Executor:
    """The executor of ``threads`` threads: rclpy's ``SingleThreadedExecutor`` for 1, else
    :class:`NodeParallelExecutor`."""
    from rclpy.executors import SingleThreadedExecutor

    if not 1 <= int(threads) <= MAX_EXECUTOR_THREADS:
        raise XenError(f"--executor-threads must be 1..{MAX_EXECUTOR_THREADS}, got {threads}")
    return SingleThreadedExecutor() if int(threads) == 1 else NodeParallelExecutor(int(threads))


def run_single_process(params: str | Path, experts: Sequence[str], ros_args: Sequence[str] = (),
                       fusion_columns: str = "", tracker: bool = False, overlay: bool = False,
                       executor_threads: int = 1) -> int:
    """Build the expert nodes (and the tracker) and the fusion node in this process and spin them.

    Args:
        params: The parameters YAML (``config/xen.yaml``); applied to every node by node name.
        experts: Registry names of the experts to start.
        ros_args: Extra ``--ros-args`` arguments (remappings, ``use_sim_time``).
        fusion_columns: The fusion's ``columns`` parameter (default: the columns of ``experts``).
        tracker: Also start the tracker node (camera in, boxes out).
        overlay: Also start the overlay node (``xen/overlay``).
        executor_threads: Callbacks running at once (:func:`make_executor`; one per node at most).

    Returns:
        The exit status: 0 after Ctrl-C / SIGTERM, 2 on a configuration error (one line on stderr).
    """
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.signals import SignalHandlerOptions

    from xen_core.experts import get
    from xen_ros.nodes.expert_node import GenericExpertNode
    from xen_ros.nodes.fusion_node import FusionNode

    specs = [get(e) for e in experts]
    columns = fusion_columns or ",".join(c for s in specs for c in s.columns)
    args = ["xen", "--ros-args", "--params-file", str(params), *ros_args]
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stopping = []

    def on_signal(*_: object) -> None:
        stopping.append(True)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    nodes = []
    ex = None
    try:
        ex = make_executor(executor_threads)
        for s in specs:
            nodes.append(GenericExpertNode(s.name))
        if tracker:
            from xen_ros.nodes.tracker_node import TrackerNode

            nodes.append(TrackerNode())
        nodes.append(FusionNode(parameter_overrides=[Parameter("columns", value=columns)]))
        if overlay:
            from xen_ros.nodes.overlay_node import OverlayNode

            nodes.append(OverlayNode())
        for n in nodes:
            if executor_threads > 1:
                check_one_group_per_node(n)
            ex.add_node(n)
        kind = "one thread" if executor_threads == 1 else f"{executor_threads} threads, one callback per node"
        print(f"[xen run] single process ({kind}): {', '.join(n.get_name() for n in nodes)}", flush=True)
        while not stopping and rclpy.ok():
            ex.spin_once(timeout_sec=0.1)
    except XenError as e:
        print(f"[xen run] error: {e}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        if ex is not None:
            ex.shutdown()  # the running callbacks finish before their nodes go
            if isinstance(ex, NodeParallelExecutor):
                print(f"[xen run] executor: {', '.join(f'{k} {v}' for k, v in ex.counts.items())}", flush=True)
        for n in nodes:
            n.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    print("[xen run] stopped", flush=True)
    return 0
