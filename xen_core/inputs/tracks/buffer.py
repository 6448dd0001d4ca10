"""The streaming per-track buffer both box experts step at the model rate (lost-track notices)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from xen_core.errors import XenError
from xen_core.inputs.tracks.types import BadBoxCounter, sanitize_boxes

# --------------------------------------------------------------------------------------------- buffer
@dataclass
class TrackUpdate:
    """What one :meth:`TrackBuffer.update` saw.

    Attributes:
        step: Index of this update since ``reset()`` (0-based).
        boxes: The clean boxes of this step.
        new: Track IDs seen for the first time (or again after being dropped).
        lost: Track IDs present at the previous step and absent now (tracking lost).
        dropped: Track IDs forgotten at this step (absent for more than ``max_lost`` steps).
        bad: ``{reason: count}`` of boxes dropped at this step.
    """

    step: int
    boxes: dict[int, np.ndarray]
    new: list[int]
    lost: list[int]
    dropped: list[int]
    bad: dict[str, int]


class TrackBuffer:
    """Streaming per-track history at the model rate, with lost-track notices.

    Each track keeps its last ``history`` boxes with the step at which each
    was seen. A track absent from a step is *lost* from that step on; it keeps
    its history while absent for at most ``max_lost`` steps, and is then
    *dropped* (forgotten). If it comes back before, it continues as the same
    track (short tracker gaps); after, it starts as a new track.

    Args:
        history: Boxes kept per track.
        max_lost: Steps a lost track is remembered.
    """

    def __init__(self, history: int = 16, max_lost: int = 0) -> None:
        if history < 1:
            raise XenError(f"track history must be >= 1, got {history}")
        self.history = int(history)
        self.max_lost = int(max_lost)
        self.bad = BadBoxCounter("track buffer")
        self.reset()

    def reset(self) -> None:
        """Forget every track (start of a clip); the bad-box counts are kept."""
        self.step = -1
        self._steps: dict[int, list[int]] = {}
        self._boxes: dict[int, list[np.ndarray]] = {}
        self.first_seen: dict[int, int] = {}
        self.last_seen: dict[int, int] = {}

    @property
    def bad_boxes(self) -> int:
        return self.bad.total

    def update(self, frame_boxes: Mapping[int, Sequence[float]]) -> TrackUpdate:
        """Add one frame's boxes (``{track_id: [cx, cy, w, h]}``); bad boxes are dropped and counted."""
        self.step += 1
        clean, bad = sanitize_boxes(frame_boxes)
        self.bad.add(bad)
        new, lost, dropped = [], [], []
        for tid, box in clean.items():
            if tid not in self._steps:
                new.append(tid)
                self._steps[tid], self._boxes[tid] = [], []
                self.first_seen[tid] = self.step
            self._steps[tid].append(self.step)
            self._boxes[tid].append(box)
            if len(self._steps[tid]) > self.history:
                del self._steps[tid][0], self._boxes[tid][0]
            self.last_seen[tid] = self.step
        for tid in list(self._steps):
            if tid in clean:
                continue
            gap = self.step - self.last_seen[tid]
            if gap == 1:
                lost.append(tid)
            if gap > self.max_lost:
                dropped.append(tid)
                for d in (self._steps, self._boxes, self.first_seen, self.last_seen):
                    del d[tid]
        return TrackUpdate(self.step, clean, sorted(new), sorted(lost), sorted(dropped), bad)

    def tracks(self) -> list[int]:
        """Track IDs remembered (present or lost for at most ``max_lost`` steps)."""
        return sorted(self._steps)

    def present(self) -> list[int]:
        """Track IDs seen at the current step."""
        return sorted(t for t, s in self.last_seen.items() if s == self.step)

    def steps_lost(self, tid: int) -> int:
        """:math:`\\Delta t_{lost}`: steps since the track was last seen (0 when present)."""
        return self.step - self.last_seen[tid]

    def window(self, tid: int, length: int) -> np.ndarray | None:
        """The track's boxes over the last ``length`` steps, (length, 4), or None unless present at all of them."""
        steps = self._steps.get(tid)
        if steps is None or len(steps) < length or steps[-1] != self.step or steps[-length] != self.step - length + 1:
            return None
        return np.stack(self._boxes[tid][-length:])
