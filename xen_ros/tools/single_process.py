"""``xen run --single-process``: every node of the graph in one process.

The nodes, their names, topics and parameters are exactly those of the multi-process graph (``xen run``), so
outside tools (a planner, ``xen bag record``, ``ros2 topic``) see the same graph; only the process layout
differs. One process loads torch and the inference runtime once.

``executor_threads`` 1 (the default): one single-threaded executor runs one callback at a time, so the nodes
never compete for the cores, but every node's work of a frame runs one after the other on one core. At ~90 % of
that core (scene + box experts + fusion at 10 Hz) any hiccup leaves a backlog that drains slowly (measured:
e2e p50 90 ms, p99 671 ms; ``docs/ros.md``, Profiles). ``executor_threads`` 2 (``xen run --profile edge2``, one
per core): two single-threaded executors, each spun by its own thread, the scene expert on one and every other
node (box experts, tracker, fusion, overlay) on the other, so the scene's networks run beside the box experts
(their heavy parts, OpenVINO, torch and OpenCV, release the GIL). Each node's callbacks still run one at a time,
in order. (rclpy's ``MultiThreadedExecutor`` was measured first and is far slower here: its Python task
machinery contends for the GIL with every callback.)
"""
from __future__ import annotations

import signal
import sys
from pathlib import Path
from typing import Any, Sequence

from xen_core.errors import XenError


def executor_groups(nodes: Sequence[Any], threads: int) -> list[list[Any]]:
    """The nodes of each executor thread: all on one for ``threads`` 1; else the scene expert alone on the first
    and every other node on the second (a third thread has nothing more to run side by side here)."""
    if threads <= 1 or len(nodes) < 2:
        return [list(nodes)]
    first = [n for n in nodes if n.get_name() == "scene_expert"] or [nodes[0]]
    rest = [n for n in nodes if n not in first]
    return [first, rest]


def run_single_process(params: str | Path, experts: Sequence[str], ros_args: Sequence[str] = (),
                       fusion_experts: str = "", tracker: bool = False, overlay: bool = False,
                       executor_threads: int = 1) -> int:
    """Build the expert nodes (and the tracker) and the fusion node in this process and spin them.

    Args:
        params: The parameters YAML (``config/xen.yaml``); applied to every node by node name.
        experts: Registry names of the experts to start.
        ros_args: Extra ``--ros-args`` arguments (remappings, ``use_sim_time``).
        fusion_experts: The fusion's ``experts`` parameter (default: the columns of ``experts``).
        tracker: Also start the tracker node (camera in, boxes out).
        overlay: Also start the overlay node (``xen/overlay``).
        executor_threads: 1: one single-threaded executor; 2: the scene expert on its own executor thread
            (module docstring).

    Returns:
        The exit status: 0 after Ctrl-C / SIGTERM, 2 on a configuration error (one line on stderr).
    """
    import threading

    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rclpy.signals import SignalHandlerOptions

    from xen_core.experts import get
    from xen_ros.nodes.expert_node import GenericExpertNode
    from xen_ros.nodes.fusion_node import FusionNode

    if int(executor_threads) < 1:
        print(f"[xen run] error: executor threads must be >= 1, got {executor_threads}", file=sys.stderr)
        return 2
    specs = [get(e) for e in experts]
    columns = fusion_experts or ",".join(c for s in specs for c in s.columns)
    args = ["xen", "--ros-args", "--params-file", str(params), *ros_args]
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stopping: list[bool] = []
    failed: list[BaseException] = []

    def on_signal(*_: object) -> None:
        stopping.append(True)

    def spin(ex: SingleThreadedExecutor) -> None:
        try:
            while not stopping and rclpy.ok():
                ex.spin_once(timeout_sec=0.1)
        except ExternalShutdownException:
            pass
        except BaseException as e:  # noqa: BLE001 - re-raised by the main thread, which stops the others
            failed.append(e)
        finally:
            stopping.append(True)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    nodes = []
    workers: list[threading.Thread] = []
    try:
        for s in specs:
            nodes.append(GenericExpertNode(s.name))
        if tracker:
            from xen_ros.nodes.tracker_node import TrackerNode

            nodes.append(TrackerNode())
        nodes.append(FusionNode(parameter_overrides=[Parameter("experts", value=columns)]))
        if overlay:
            from xen_ros.nodes.overlay_node import OverlayNode

            nodes.append(OverlayNode())
        groups = executor_groups(nodes, int(executor_threads))
        executors = []
        for group in groups:
            ex = SingleThreadedExecutor()
            for n in group:
                ex.add_node(n)
            executors.append(ex)
        print(f"[xen run] single process, {len(executors)} executor thread(s): "
              + " | ".join(", ".join(n.get_name() for n in g) for g in groups), flush=True)
        workers = [threading.Thread(target=spin, args=(ex,), name=f"xen-executor-{i}", daemon=True)
                   for i, ex in enumerate(executors[1:], 1)]
        for w in workers:
            w.start()
        spin(executors[0])
        for w in workers:
            w.join(timeout=5.0)
        if failed:
            raise failed[0]
    except XenError as e:
        print(f"[xen run] error: {e}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        stopping.append(True)
        for w in workers:
            w.join(timeout=5.0)
        for s, h in old.items():
            signal.signal(s, h)
        for n in nodes:
            n.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    print("[xen run] stopped", flush=True)
    return 0
