"""Freshness of the expert scores on the model-rate grid (multi-rate ensemble).

An expert of registry ``period`` k (:class:`xen_core.experts.ExpertSpec`) scores one model-rate frame in k; its
score of cell ``c`` stays **fresh** for the cells ``c, c+1, ..., c+k-1`` (k frames, ``k / model_rate_hz``
seconds: the declared ``fresh_for``). The fusion itself needs no freshness (a frame without a score of an
expert skips that expert's Kalman update, Sec. 5.2); it is what the fusion state tells the planner: which
experts are fresh now, and for how long a score of each stays fresh. A period-1 expert is fresh exactly on
the cells it scored, so for a single-rate ensemble "fresh" = "contributed".

An expert that looked at a frame and found **nothing to score** in it (no pair of tracks, no track long enough)
is not fresh, and is not a fault either: that report stands for the same ``k`` cells, so a slow box expert
that found nothing on its scored frame is "nothing to score", not "missing", on the frames in between.

ROS-free, stepped with the cells the aligner emits (:class:`xen_core.fusion.align.FusedCell`).
"""
from __future__ import annotations

from typing import Mapping, Sequence

from xen_core import MODEL_RATE_HZ


class Freshness:
    """Which score columns are fresh at each fused cell.

    Args:
        periods: ``{column: period in model-rate frames}`` (the period of the expert producing it).
        model_rate_hz: The grid rate; 0 (exact stamps) makes a score fresh on its own cell only.
    """

    def __init__(self, periods: Mapping[str, int], model_rate_hz: float = MODEL_RATE_HZ) -> None:
        self.periods = {c: max(1, int(k)) for c, k in periods.items()}
        self.model_rate_hz = float(model_rate_hz)
        self.reset()

    def reset(self) -> None:
        """A new stream (time jump): no score seen."""
        self.last: dict[str, int] = {}  # column -> cell of its last score
        self.last_nothing: dict[str, int] = {}  # column -> cell of its last "nothing to score"

    def set_period(self, column: str, period: int) -> None:
        """The expert of ``column`` runs with ``period`` (it says so in its score messages)."""
        self.periods[column] = max(1, int(period))

    def fresh_for(self, column: str) -> float:
        """Seconds a score of ``column`` stays fresh (declared: its period on the grid)."""
        return self.periods.get(column, 1) / self.model_rate_hz if self.model_rate_hz > 0 else 0.0

    def update(self, cell: int, scored: Sequence[str], scored_at: Mapping[str, int] | None = None,
               nothing: Sequence[str] = ()) -> tuple[str, ...]:
        """Cell ``cell`` was fused with scores of the columns ``scored``; returns the fresh columns (in the
        order of ``periods``).

        Args:
            cell: The fused cell.
            scored: Columns with a score in it.
            scored_at: ``{column: cell}`` for a score of an earlier cell fused here (a late score carried by
                the aligner, :attr:`xen_core.fusion.align.FusedCell.carried`): it is fresh from its own cell.
            nothing: Columns whose expert found nothing to score in it
                (:attr:`xen_core.fusion.align.FusedCell.nothing_to_score`; ``scored_at`` applies too).
        """
        for cols, last in ((scored, self.last), (nothing, self.last_nothing)):
            for c in cols:
                at = (scored_at or {}).get(c, cell)
                if c not in last or at > last[c]:
                    last[c] = at
        return self.fresh(cell)

    def _within(self, column: str, last: int | None, cell: int) -> bool:
        """A report of ``column`` made at cell ``last`` still stands at ``cell`` (its expert's period)."""
        if last is None or cell < last:
            return False
        return cell == last or (self.model_rate_hz > 0 and cell - last < self.periods[column])

    def fresh(self, cell: int) -> tuple[str, ...]:
        """The columns whose last score is fresh at ``cell``."""
        return tuple(c for c in self.periods if self._within(c, self.last.get(c), cell))

    def nothing_to_score(self, cell: int) -> tuple[str, ...]:
        """The columns without a fresh score at ``cell`` whose expert's last report standing there is
        "nothing to score" (newer than its last score)."""
        return tuple(c for c in self.periods if c in self.last_nothing and not self._within(c, self.last.get(c), cell)
                     and self._within(c, self.last_nothing[c], cell) and self.last_nothing[c] >= self.last.get(c, -1))
