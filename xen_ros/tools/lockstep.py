"""Lockstep replay: the player advances only when the graph has fused the previous model-rate frame.

A normal replay publishes at the bag's timing; on a slow machine an expert falls behind, the fusion fuses
without it after ``max_wait`` and the result depends on the machine's speed. In lockstep the player publishes
the next frame (and advances ``/clock``) only when the fusion has published the fused state of the previous
on-grid frame, or after ``timeout`` seconds, which is counted and reported. Every expert then scores every
model-rate frame before the next one arrives, so a replay is deterministic on any machine and equals the
offline ``xen score`` + ``xen fuse`` of the same clip.

Frames are grouped by message stamp (the header stamp, read from the raw CDR without deserialising);
a stamp is waited for when it is on the model-rate grid, as :class:`xen_core.inputs.timing.RateSubsampler`
(``grid=True``) keeps it in every node. Before the first frame the player waits until every expected
expert has published its calibration (latched, after its subscriptions exist), so that no expert misses the
first frames while it is still loading its model.
"""
from __future__ import annotations

import struct
import time
from dataclasses import dataclass
from typing import Any, Callable

from xen_core import MODEL_RATE_HZ
from xen_core.inputs.timing import RateSubsampler


#: Message types whose CDR starts with a ``std_msgs/Header`` (stamp at bytes 4-11).
HEADER_TYPES = frozenset({
    "sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage", "sensor_msgs/msg/CameraInfo",
    "sensor_msgs/msg/PointCloud2", "vision_msgs/msg/Detection2DArray", "diagnostic_msgs/msg/DiagnosticArray",
})


def header_stamp_ns(raw: bytes, msgtype: str) -> int | None:
    """The header stamp (ns) of a serialised message whose type starts with a header, else None."""
    if msgtype not in HEADER_TYPES or len(raw) < 12:
        return None
    endian = "<" if raw[1] == 1 else ">"  # CDR encapsulation: 0x0001 little endian, 0x0000 big endian
    sec, nsec = struct.unpack_from(endian + "iI", raw, 4)
    return sec * 1_000_000_000 + nsec


@dataclass
class LockstepStats:
    """What a lockstep replay waited for: on-grid frames, fused in time, timed out."""

    frames: int = 0
    fused: int = 0
    timeouts: int = 0

    def summary(self) -> str:
        return (f"lockstep: {self.frames} model-rate frame(s), {self.fused} fused before the next was published, "
                f"{self.timeouts} timed out")


class LockstepGate:
    """Hold the player until the fusion has fused each published on-grid stamp.

    Args:
        node: The player's rclpy node (its executor is spun here while waiting).
        state_topic: The fusion-state topic (``xen/fusion/state``).
        is_fused: ``msg -> stamp_ns | None``: the frame stamp a state message reports as fused, or None for a
            message that is not a fused frame (a heartbeat).
        timeout: Seconds to wait for one frame before publishing the next anyway (counted).
        first_timeout: Seconds to wait for the first frame (the nodes may still be loading their models).
        model_rate_hz: The model-rate grid.
    """

    def __init__(self, node: Any, state_topic: str, is_fused: Callable[[Any], int | None], timeout: float = 10.0,
                 first_timeout: float = 120.0, model_rate_hz: float = MODEL_RATE_HZ) -> None:
        from diagnostic_msgs.msg import DiagnosticArray
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        self.node, self.is_fused = node, is_fused
        self.timeout, self.first_timeout = float(timeout), float(first_timeout)
        self.grid = RateSubsampler(model_rate_hz, grid=True)
        self.tol_ns = int(0.25e9 / model_rate_hz)
        self.last_fused: int | None = None
        self.pending: int | None = None
        self.stats = LockstepStats()
        self.sub = node.create_subscription(DiagnosticArray, state_topic, self._on_state,
                                            QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))

    def _on_state(self, msg: Any) -> None:
        stamp = self.is_fused(msg)
        if stamp is not None and (self.last_fused is None or stamp > self.last_fused):
            self.last_fused = stamp

    def _done(self) -> bool:
        return self.pending is None or (self.last_fused is not None and self.last_fused >= self.pending - self.tol_ns)

    def wait(self, spin_once: Callable[[float], None]) -> bool:
        """Wait for the pending on-grid frame; True when it was fused, False on a timeout (counted)."""
        if self.pending is None:
            return True
        limit = self.first_timeout if self.stats.fused + self.stats.timeouts == 0 else self.timeout
        t_end = time.monotonic() + limit
        while not self._done() and time.monotonic() < t_end:
            spin_once(0.005)
        ok = self._done()
        self.stats.fused += ok
        self.stats.timeouts += not ok
        self.pending = None
        return ok

    def published(self, stamp_ns: int) -> None:
        """A frame stamped ``stamp_ns`` was published; wait for it at the next :meth:`wait` if on the grid."""
        if self.grid.update(stamp_ns * 1e-9):
            self.pending = stamp_ns
            self.stats.frames += 1

    def wait_ready(self, experts: list[Any], spin_once: Callable[[float], None], timeout: float = 120.0) -> list[str]:
        """Wait until each expert of ``experts`` (registry entries) published its calibration.

        Returns:
            The names of the experts that did not within ``timeout`` (the replay goes on without waiting).
        """
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import String

        seen: set[str] = set()
        qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        subs = [self.node.create_subscription(String, "/" + s.calibration_topic,
                                              lambda _m, n=s.name: seen.add(n), qos) for s in experts]
        t_end = time.monotonic() + timeout
        while len(seen) < len(experts) and time.monotonic() < t_end:
            spin_once(0.05)
        for s in subs:
            self.node.destroy_subscription(s)
        return [s.name for s in experts if s.name not in seen]

    def reset(self) -> None:
        """A new pass of a looped bag: a new grid, and the fused stamps of earlier passes stop counting."""
        self.grid.reset()
        self.last_fused = None
        self.pending = None
