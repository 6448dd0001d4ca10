"""``xen run --single-process``: every node of the graph in one process, on one executor.

The nodes, their names, topics and parameters are exactly those of the multi-process graph (``xen run``), so
outside tools (a planner, ``xen bag record``, ``ros2 topic``) see the same graph; only the process layout
differs. One process loads torch and the inference runtime once, and a single-threaded executor runs one
callback at a time, so the nodes never compete for the cores.
"""
from __future__ import annotations

import signal
import sys
from pathlib import Path
from typing import Sequence

from xen_core.errors import XenError


def run_single_process(params: str | Path, experts: Sequence[str], ros_args: Sequence[str] = (),
                       fusion_experts: str = "", tracker: bool = False, overlay: bool = False) -> int:
    """Build the expert nodes (and the tracker) and the fusion node in this process and spin them.

    Args:
        params: The parameters YAML (``config/xen.yaml``); applied to every node by node name.
        experts: Registry names of the experts to start.
        ros_args: Extra ``--ros-args`` arguments (remappings, ``use_sim_time``).
        fusion_experts: The fusion's ``experts`` parameter (default: the columns of ``experts``).
        tracker: Also start the tracker node (camera in, boxes out).
        overlay: Also start the overlay node (``xen/overlay``).

    Returns:
        The exit status: 0 after Ctrl-C / SIGTERM, 2 on a configuration error (one line on stderr).
    """
    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rclpy.signals import SignalHandlerOptions

    from xen_core.experts import get
    from xen_ros.nodes.expert_node import GenericExpertNode
    from xen_ros.nodes.fusion_node import FusionNode

    specs = [get(e) for e in experts]
    columns = fusion_experts or ",".join(c for s in specs for c in s.columns)
    args = ["xen", "--ros-args", "--params-file", str(params), *ros_args]
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stopping = []

    def on_signal(*_: object) -> None:
        stopping.append(True)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    nodes = []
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
        ex = SingleThreadedExecutor()
        for n in nodes:
            ex.add_node(n)
        print(f"[xen run] single process: {', '.join(n.get_name() for n in nodes)}", flush=True)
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
        for n in nodes:
            n.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    print("[xen run] stopped", flush=True)
    return 0
