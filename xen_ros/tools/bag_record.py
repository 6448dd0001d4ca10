"""``xen bag record``: record raw messages of topics until SIGINT / SIGTERM (or ``--duration``).

rclpy installs its own SIGINT/SIGTERM handlers in ``rclpy.init`` and, when one fires, the next
``spin_once`` raises ``ExternalShutdownException``: the bag would be left unclosed and the tool
would exit 1 with a traceback. The recorder therefore starts rclpy without signal handlers
(``SignalHandlerOptions.NO``) and installs its own, which only set a flag: the loop ends, the
bag is closed, and the tool says how many messages it wrote and exits 0.
"""
from __future__ import annotations

import signal
import sys
import time
from pathlib import Path
from typing import Any, Sequence, TextIO

from xen_core.errors import XenError
from xen_ros.tools.bag_common import abs_topic, msg_class, open_writer, typestore
from xen_ros.tools.install import ensure_fastdds_profile

#: Signals that stop the recorder cleanly.
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def record(output: str | Path, topics: Sequence[str], storage: str = "mcap", duration: float | None = None,
           use_sim_time: bool = False, qos_depth: int = 1000, quiet: bool = False,
           out: TextIO | None = None) -> dict[str, int]:
    """Record raw messages of ``topics`` until SIGINT / SIGTERM (or ``duration`` s); the bag is closed cleanly.

    Topics may appear later: they are subscribed as soon as a publisher shows up. The QoS follows
    the publishers (best effort if any publisher is, transient local if all are).

    Args:
        output: Bag folder to create.
        topics: Topics to record.
        storage: ``mcap`` or ``sqlite3``.
        duration: Stop after this many seconds (default: until a signal).
        use_sim_time: Log times from ``/clock`` instead of the system clock.
        qos_depth: History depth of the subscriptions.
        quiet: Print nothing.
        out: Where the progress lines go (default: stderr).

    Returns:
        ``{topic: message count}``.
    """
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.signals import SignalHandlerOptions

    out = sys.stderr if out is None else out

    def say(text: str) -> None:
        if not quiet:
            print(f"xen bag record: {text}", file=out, flush=True)

    if not topics:
        raise XenError("give at least one topic to record")
    ensure_fastdds_profile()
    ts = typestore()
    wanted = [abs_topic(t) for t in topics]
    counts = {t: 0 for t in wanted}
    stop = {"signal": None}

    def on_signal(signum: int, _frame: Any) -> None:
        stop["signal"] = signum

    writer = open_writer(output, storage)
    old: dict[int, Any] = {}
    node = None
    try:
        # Our handlers, not rclpy's: installed after init so that they are the ones in force.
        rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
        old = {s: signal.signal(s, on_signal) for s in STOP_SIGNALS}
        node = rclpy.create_node("xen_bag_recorder", parameter_overrides=[
            Parameter("use_sim_time", Parameter.Type.BOOL, bool(use_sim_time))])
        subs: dict[str, Any] = {}
        say(f"recording {output} ({storage}): {', '.join(wanted)}; Ctrl-C or SIGTERM stops")
        t_end = None if not duration else time.monotonic() + duration
        last_scan = -1.0
        while stop["signal"] is None and (t_end is None or time.monotonic() < t_end):
            if len(subs) < len(wanted) and time.monotonic() - last_scan > 0.2:
                last_scan = time.monotonic()
                types = dict(node.get_topic_names_and_types())
                for t in wanted:
                    if t in subs or t not in types:
                        continue
                    msgtype = types[t][0]
                    cls = msg_class(msgtype)
                    if cls is None or msgtype not in ts.fielddefs:
                        print(f"xen bag record: cannot record {t}: type {msgtype} unknown", file=out, flush=True)
                        subs[t] = None
                        continue
                    infos = node.get_publishers_info_by_topic(t)
                    qos = QoSProfile(depth=qos_depth)
                    qos.reliability = (ReliabilityPolicy.BEST_EFFORT if any(
                        i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
                        else ReliabilityPolicy.RELIABLE)
                    qos.durability = (DurabilityPolicy.TRANSIENT_LOCAL if infos and all(
                        i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
                        else DurabilityPolicy.VOLATILE)
                    conn = writer.add_connection(t, msgtype, typestore=ts)

                    def cb(data: bytes, conn=conn, t=t) -> None:
                        stamp = node.get_clock().now().nanoseconds if use_sim_time else time.time_ns()
                        writer.write(conn, stamp, bytes(data))
                        counts[t] += 1

                    subs[t] = node.create_subscription(cls, t, cb, qos, raw=True)
                    say(f"subscribed {t} ({msgtype})")
            rclpy.spin_once(node, timeout_sec=0.05)
        # Write what has already arrived.
        for _ in range(20):
            rclpy.spin_once(node, timeout_sec=0.0)
    finally:
        writer.close()
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
        for s, h in old.items():
            signal.signal(s, h)
    why = signal.Signals(stop["signal"]).name if stop["signal"] is not None else "duration reached"
    say(f"stopped ({why}); wrote {output}: {sum(counts.values())} messages ("
        + ", ".join(f"{t} {n}" for t, n in counts.items()) + ")")
    return counts
