"""The calibration intake of the fusion node: the experts' latched calibrations, an override, the scores that wait.

Each fused expert publishes the calibration of its checkpoint once, latched. :class:`CalibrationIntake` keeps
the last one of each source (the same one again, from a restarted expert, changes nothing), merges them in
registry order with the ``calibration_file`` override on top, and names the fused columns that have none yet.
Until the fusion can be built, score messages wait in a bounded buffer (:data:`CALIBRATION_WAIT_BUFFER` per
source), to be replayed in order once it is.
"""
from __future__ import annotations

from collections import deque
from typing import Any, Mapping, Sequence

from xen_core.errors import XenError
from xen_core.scores.calibration import Calibration
from xen_ros.messages.common import ConversionError

#: Score messages kept while a calibration is missing (per source).
CALIBRATION_WAIT_BUFFER = 200


class CalibrationIntake:
    """The calibrations the fusion node receives and the score messages that wait for them.

    Args:
        columns: ``{source: its fused columns}`` in registry order.
        experts: The fused columns.
        override: The ``calibration_file`` (or a test's) calibration, merged over the received ones; None: none.
    """

    def __init__(self, columns: Mapping[str, Sequence[str]], experts: Sequence[str],
                 override: Calibration | None) -> None:
        self.columns = {s: tuple(c) for s, c in columns.items()}
        self.experts = tuple(experts)
        self.override = override
        self.received: dict[str, Calibration] = {}
        self.waiting: deque[tuple[Any, ...]] = deque(maxlen=CALIBRATION_WAIT_BUFFER * len(self.columns))
        self.waited = 0  # score messages that waited for a calibration

    def receive(self, source: str, cal: Calibration) -> bool:
        """Take the calibration ``source`` published; False when it is the one already taken.

        Raises:
            ConversionError: It lacks one of the source's fused columns (reason ``calibration``).
        """
        missing = [c for c in self.columns[source] if c not in cal.experts]
        if missing:
            raise ConversionError("calibration", f"{source} calibration lacks {','.join(missing)}")
        old = self.received.get(source)
        if old is not None and old.to_dict() == cal.to_dict():
            return False
        self.received[source] = cal
        return True

    def overridden(self, source: str) -> bool:
        """The override covers every fused column of ``source`` (its own calibration changes nothing)."""
        return self.override is not None and all(c in self.override.experts for c in self.columns[source])

    def merged(self) -> Calibration:
        """The merged calibration: the experts' (registry order), then the override on top."""
        cal = Calibration()
        for name in self.columns:
            if name in self.received:
                cal = cal.merged(self.received[name])
        if self.override is not None:
            cal = cal.merged(self.override)
        return cal

    def missing(self) -> list[str]:
        """Fused columns without a calibration yet."""
        try:
            cal = self.merged()
        except XenError:
            cal = Calibration()
        return [e for e in self.experts if e not in cal.experts]

    def wait(self, item: tuple[Any, ...]) -> bool:
        """Keep one score message until the fusion is built; True when the buffer was full (the oldest is lost)."""
        self.waited += 1
        full = len(self.waiting) == self.waiting.maxlen
        self.waiting.append(item)
        return full

    def backlog(self) -> list[tuple[Any, ...]]:
        """The waiting score messages, oldest first (the buffer is empty after)."""
        items, self.waiting = list(self.waiting), deque(maxlen=self.waiting.maxlen)
        return items
