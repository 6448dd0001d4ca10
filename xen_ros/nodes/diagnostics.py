"""What a xen node reports on ``/diagnostics``: bad-input counters, rate and latency meters, and its status.

A node counts bad messages per reason (:meth:`NodeDiagnostics.bad`, never raising out of a callback), measures
input/output rates (:class:`RateMeter`) and per-frame latency and CPU time (:class:`Latency`), and publishes one
``DiagnosticStatus`` to ``diagnostics`` every ``diagnostics_period`` seconds, on a steady-clock timer
(:func:`steady_clock`), so it runs even while a simulated clock is paused. Its level comes from a recent window
(``diagnostics_window`` s): one bad message makes the node WARN for that long, not forever; the lifetime counters
stay in the values.
"""
from __future__ import annotations

import math
import time
from collections import Counter, deque
from typing import Any

from rclpy.clock import Clock, ClockType

from xen_ros.messages.diagnostics import diagnostic_status


class RateMeter:
    """Counts events and reports their rate over the last report period (steady time)."""

    def __init__(self) -> None:
        self.n = 0
        self.total = 0
        self.t0 = time.monotonic()

    def tick(self, k: int = 1) -> None:
        self.n += k
        self.total += k

    def rate(self) -> float:
        now = time.monotonic()
        r = self.n / max(now - self.t0, 1e-9)
        self.n, self.t0 = 0, now
        return r


class Latency:
    """Per-frame latency samples (ms) over a sliding window of the last ``window`` frames.

    ``report`` gives the last value and the window's p50, p99 and max, so a
    benchmark can read percentiles straight from ``/diagnostics``.
    """

    def __init__(self, window: int = 1000) -> None:
        self.samples: deque[float] = deque(maxlen=window)
        self.last = math.nan

    def add(self, ms: float) -> None:
        self.samples.append(ms)
        self.last = ms

    def report(self, prefix: str) -> dict[str, float]:
        s = sorted(self.samples)

        def pct(q: float) -> float:
            return s[min(len(s) - 1, int(round(q * (len(s) - 1))))] if s else math.nan

        return {f"{prefix}_last_ms": self.last, f"{prefix}_p50_ms": pct(0.50), f"{prefix}_p99_ms": pct(0.99),
                f"{prefix}_max_ms": s[-1] if s else math.nan, f"{prefix}_frames": float(len(s))}


def steady_clock() -> Clock:
    """The clock of the timers that must run while a simulated clock is paused (diagnostics, waits, holds)."""
    return Clock(clock_type=ClockType.STEADY_TIME)


def diagnostic_array_type() -> type:
    """``diagnostic_msgs/DiagnosticArray`` (imported when a node creates its publisher)."""
    from diagnostic_msgs.msg import DiagnosticArray

    return DiagnosticArray


class NodeDiagnostics:
    """The counters and the ``/diagnostics`` status of :class:`xen_ros.nodes.base.XenNode` (a mixin of it:
    the status reads the node's lifecycle state, ``active``, ``config_error`` and ``inactive_drops``)."""

    def _start_diagnostics(self, interval_s: float) -> None:
        """The counters, meters and the status publisher on ``diag_topic``, every ``interval_s`` seconds."""
        self.bad_counts: Counter = Counter()
        self.recent_bad: deque[tuple[float, str]] = deque(maxlen=10000)  # (steady time, reason)
        self.meters: dict[str, RateMeter] = {}
        self.latency = Latency()
        #: Thread CPU time (``time.thread_time``) of each frame's work, beside its wall time (``latency``, the
        #: fusion's ``compute``): wall minus CPU is the time the work waited for a core or the GIL.
        self.cpu = Latency()
        self.resets = 0
        self._diag_pub = self.create_publisher(diagnostic_array_type(), self.diag_topic, 10)
        self._diag_timer = self.create_timer(interval_s, self._publish_diagnostics, clock=steady_clock())

    def _set_diag_period(self, value: float) -> None:
        self.destroy_timer(self._diag_timer)
        self._diag_timer = self.create_timer(float(value), self._publish_diagnostics, clock=steady_clock())

    # -- counters
    def meter(self, name: str) -> RateMeter:
        return self.meters.setdefault(name, RateMeter())

    def note_recent(self, reason: str, n: int = 1) -> None:
        """Record ``n`` bad events of ``reason`` in the recent window only (those counted elsewhere)."""
        t = time.monotonic()
        for _ in range(max(0, int(n))):
            self.recent_bad.append((t, reason))

    def bad(self, reason: str, detail: str = "") -> None:
        """Count a bad message under ``reason`` and log it (throttled)."""
        self.bad_counts[reason] += 1
        self.recent_bad.append((time.monotonic(), reason))
        self.get_logger().warning(f"bad input ({reason}): {detail}" if detail else f"bad input ({reason})",
                                  throttle_duration_sec=5.0)

    # -- status
    def diagnostics_values(self) -> tuple[str, str, dict[str, Any]]:
        """(level, message, values) of this node's status; subclasses extend it."""
        values: dict[str, Any] = {f"rate_{k}_hz": m.rate() for k, m in self.meters.items()}
        values.update({f"count_{k}": m.total for k, m in self.meters.items()})
        values.update(self.latency.report("latency"))
        values.update(self.cpu.report("cpu"))
        values["bad_total"] = sum(self.bad_counts.values())
        values.update({f"bad_{k}": v for k, v in sorted(self.bad_counts.items())})
        values["resets"] = self.resets
        values["inactive_drops"] = self.inactive_drops
        recent = self.recent_bad_counts()
        values["bad_recent"] = sum(recent.values())
        level = "warn" if recent else "ok"
        msg = (f"bad input in the last {self.diag_window:g} s: " + ", ".join(f"{k}={v}" for k, v in sorted(recent.items()))
               if recent else "ok")
        return level, msg, values

    def recent_bad_counts(self) -> Counter:
        """Bad messages per reason within the last ``diagnostics_window`` seconds (steady time)."""
        t = time.monotonic() - self.diag_window
        while self.recent_bad and self.recent_bad[0][0] < t:
            self.recent_bad.popleft()
        return Counter(r for _, r in self.recent_bad)

    def _publish_diagnostics(self) -> None:
        try:
            if self.active:
                level, msg, values = self.diagnostics_values()
            else:  # not configured yet, or deactivated: its counters may not exist
                state = self.lifecycle_state()
                level, msg = "warn", f"lifecycle state {state}" + (f": {self.config_error}" if self.config_error
                                                                  else "")
                values = {"inactive_drops": self.inactive_drops}
            values["lifecycle_state"] = self.lifecycle_state()
            arr = diagnostic_array_type()()
            arr.header.stamp = self.get_clock().now().to_msg()
            arr.status.append(diagnostic_status(f"xen: {self.get_name()}", level, msg, values,
                                                   hardware_id=self.get_fully_qualified_name()))
            self._diag_pub.publish(arr)
        except Exception as e:
            self.get_logger().error(f"diagnostics failed: {type(e).__name__}: {e}", throttle_duration_sec=10.0)
