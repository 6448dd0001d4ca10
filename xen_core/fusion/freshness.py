"""Freshness of the expert scores on the model-rate grid (multi-rate ensemble, issue 18).

An expert of registry ``period`` k (:class:`xen_core.experts.ExpertSpec`) scores one model-rate frame in k; its
score of cell ``c`` stays **fresh** for the cells ``c, c+1, ..., c+k-1`` (k frames, ``k / model_rate_hz``
seconds: the declared ``fresh_for``). The fusion itself needs no freshness (a frame without a score of an
expert skips that expert's Kalman update, Sec. 5.2); it is what the fusion state tells the planner: which
experts are fresh now, and for how long a score of each stays fresh. A period-1 expert is fresh exactly on
the cells it scored, so for a single-rate ensemble "fresh" = "contributed".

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

    def set_period(self, column: str, period: int) -> None:
        """The expert of ``column`` runs with ``period`` (it says so in its score messages)."""
        self.periods[column] = max(1, int(period))

    def fresh_for(self, column: str) -> float:
        """Seconds a score of ``column`` stays fresh (declared: its period on the grid)."""
        return self.periods.get(column, 1) / self.model_rate_hz if self.model_rate_hz > 0 else 0.0

    def update(self, cell: int, scored: Sequence[str], scored_at: Mapping[str, int] | None = None) -> tuple[str, ...]:
        """Cell ``cell`` was fused with scores of the columns ``scored``; returns the fresh columns (in the
        order of ``periods``).

        Args:
            cell: The fused cell.
            scored: Columns with a score in it.
            scored_at: ``{column: cell}`` for a score of an earlier cell fused here (a late score carried by
                the aligner, :attr:`xen_core.fusion.align.FusedCell.carried`): it is fresh from its own cell.
        """
        for c in scored:
            at = (scored_at or {}).get(c, cell)
            if c not in self.last or at > self.last[c]:
                self.last[c] = at
        return self.fresh(cell)

    def fresh(self, cell: int) -> tuple[str, ...]:
        """The columns whose last score is fresh at ``cell``."""
        out = []
        for c, k in self.periods.items():
            last = self.last.get(c)
            if last is None or cell < last:
                continue
            if cell == last or (self.model_rate_hz > 0 and cell - last < k):
                out.append(c)
        return tuple(out)
