"""Stamp alignment of the expert score streams before the fusion (ROS-free, stepped by explicit times).

The experts publish one score message per model-rate frame, stamped with the *source image stamp*. They run
as separate processes, at different speeds, over lossy links, and may restart; the Kalman fusion (Sec. 5.2)
needs one observation vector per frame, in frame order. :class:`StampAligner` turns the interleaved streams
into that sequence of frames ("cells"). The fusion node is glue around it; its tests step it with hand-made
times, and with no loss its output is exactly the frame sequence that ``xen fuse`` steps offline.

Alignment rule:

1. **Grid cells.** A stamp ``t`` belongs to the cell ``round(t * model_rate_hz)`` of the model-rate grid
   (:data:`xen_core.MODEL_RATE_HZ`): every expert subsamples its input on the same grid, so without loss all
   of them report the same stamps. An expert that lost the on-grid image scores the next one instead; its
   score still lands in the same cell. The cell is stamped with the first stamp seen in it.
   ``model_rate_hz = 0`` matches exact stamps only.
2. **Order.** Cells are emitted in increasing order. The oldest pending cell is emitted as soon as every
   source has reported for it or cannot report for it any more (it is *stale*, or it already reported a later
   cell: each source's stream is in stamp order), or when ``max_wait`` seconds have passed since its first
   score arrived.
3. **Drops** (each counted in :attr:`StampAligner.dropped`): a score for a cell already emitted (``late``),
   a second score of one source for one cell (``duplicate``), a stamp of a source that is not after its
   previous one (``duplicate`` for the same stamp, ``out_of_order`` up to ``jump_threshold`` back), a score
   of a source that has not yet followed a time jump (``old_epoch``), an isolated stamp far from its
   source's stream (``stray``).
4. **Discontinuities and epochs.** A stamp more than ``jump_threshold`` away from its source's previous one
   (back: a bag loop or clock reset; forward: a gap) is *held*, not acted upon, until it is confirmed,
   either by another source (its last or held stamp is within ``jump_threshold`` of it), or by the same
   source's next stamp continuing from it. If the source's next stamp continues its old stream instead,
   the held stamp was stray and is dropped: **one stray stamp on one source never affects the others.**
   A confirmed jump back is a new *epoch*: the cells of the old epoch are all emitted first (sources that
   did not jump yet may still complete them, as in rule 2), the first cell of the new epoch has
   ``reset = True`` (the fusion restarts its filters there), and each other source joins the new epoch with
   its own first jump back (its old-epoch scores arriving after the old epoch was emitted are
   ``old_epoch``). A confirmed forward gap just continues the stream: the other sources holding the same
   gap join at once, and their stamp lag (rule 5) counts from the gap, so that the first frame after a
   clock step forward is not emitted without them.
5. **Staleness.** A source is stale when nothing arrived from it for ``stale_after`` seconds (``now``),
   or when its last stamp is more than ``stale_after`` seconds behind the newest stamp of the epoch. Before
   its first message a source counts as stale once ``stale_after`` passed since the first message of any
   source (not since the start: a simulated clock may jump from 0 to the bag's time). A
   stale source recovers with its next message. When *every* source was silent for ``stale_after`` (the
   camera stopped), the first message after the silence restarts these clocks: the sources that come back
   a little later are waited for, not taken as stale.

6. **Multi-rate sources**. Each source has a ``period`` (model-rate frames per score; 1 by default,
   :meth:`StampAligner.set_period`). With ``period_wait > 0`` a cell waits for source ``s`` at most
   ``period_wait * period_s / model_rate_hz`` seconds after its first score (and never more than ``max_wait``):
   a slow expert never holds the others back beyond its declared period. A score of a source of period
   ``k > 1`` that arrives for a cell already emitted is still **fresh** while the next emitted cell is within
   ``k`` cells of its own: it is *carried* into that cell (counted in :attr:`StampAligner.carried`, listed
   in :attr:`FusedCell.carried`) instead of being dropped as ``late``; a period-1 source's late score stays
   ``late``. In lockstep or with no delay nothing is carried, so the fused frames equal the offline ones.

Times: ``stamp`` is integer nanoseconds (the message stamp); ``now`` is seconds on any clock that the caller
uses consistently (the fusion node passes its ROS clock, so ``use_sim_time`` is honoured). A clock that
jumps back clamps the arrival times to the new ``now``.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Mapping, Sequence

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.fusion.stamps import DUPLICATE, HELD, JUMP_BACK, Held, StampGate, Verdict

#: Drop reasons counted in :attr:`StampAligner.dropped`.
DROP_REASONS = ("late", "duplicate", "out_of_order", "old_epoch", "stray", "unknown_source")


@dataclass
class FusedCell:
    """One aligned frame, ready for :meth:`xen_core.fusion.kalman.XenFusion.update`.

    Attributes:
        stamp: The stamp (ns) that stands for the cell: the first one seen in it.
        cell: Grid index ``round(stamp * model_rate_hz)`` (the stamp itself for ``model_rate_hz = 0``).
        epoch: Time epoch (incremented by each confirmed jump back).
        scores: ``{column: raw score or None}`` of every source that reported (absent = not reported).
        contributed: Sources that reported for this cell.
        missing: Sources that did not (stale ones included).
        reset: True on the first cell after :meth:`StampAligner.reset` or a time jump.
        t_first: ``now`` when its first score arrived.
        carried: ``{source: its own cell}`` of the sources whose score in ``scores`` is a late, still fresh
            score of an earlier cell (rule 6).
        nothing_to_score: Columns (without a score) whose expert reported that it looked at the frame and
            found nothing to score (:meth:`StampAligner.add`), in the order of the sources.
    """

    stamp: int
    cell: int
    epoch: int
    scores: dict[str, float | None]
    contributed: tuple[str, ...]
    missing: tuple[str, ...]
    reset: bool
    t_first: float
    carried: dict[str, int] = field(default_factory=dict)
    nothing_to_score: tuple[str, ...] = ()


@dataclass
class _Pending:
    stamp: int
    t_first: float
    got: dict[str, dict[str, float | None]] = field(default_factory=dict)
    nothing: dict[str, tuple[str, ...]] = field(default_factory=dict)


@dataclass(frozen=True)
class _Message:
    """What a held or accepted stamp of a source carries."""

    scores: dict[str, float | None]
    t: float
    nothing: tuple[str, ...] = ()


@dataclass
class SourceStatus:
    """Liveness of one source (read-only view for diagnostics).

    Attributes:
        gate: The order check of its stamps: ``gate.last`` is its last accepted stamp in its epoch (ns), None
            before its first one; ``gate.held`` a discontinuity waiting for confirmation.
        last_rx: ``now`` of its last message, None before its first one.
        epoch: The epoch its stamps belong to.
        messages: Messages received (all, dropped ones included).
        stale: Stale at the last :meth:`StampAligner.poll`.
        stale_events: Times it became stale.
    """

    gate: StampGate
    last_rx: float | None = None
    epoch: int = 0
    messages: int = 0
    stale: bool = False
    stale_events: int = 0


class StampAligner:
    """Aligns per-source score messages on the model-rate grid (module docstring: the rule; the stamp order of
    each source, rules 3 and 4, is its :class:`xen_core.fusion.stamps.StampGate`).

    Args:
        sources: ``{source: score columns}``, e.g. ``{"scene": ("ffp", "str"), "interaction": ("int",)}``.
        model_rate_hz: Grid rate (Hz); 0 = exact stamps.
        max_wait: Seconds a cell waits for every expected source after its first score arrived.
        stale_after: Seconds without a message (or stamp lag) after which a source is stale.
        jump_threshold: Seconds; a stamp this far from its source's previous one is a discontinuity.
        periods: ``{source: period}`` in model-rate frames (rule 6; default 1 each).
        period_wait: Rule 6: a cell waits for a source at most this many of its periods; 0: ``max_wait`` only.
    """

    def __init__(self, sources: Mapping[str, Sequence[str]], model_rate_hz: float = MODEL_RATE_HZ,
                 max_wait: float = 0.5, stale_after: float = 1.0, jump_threshold: float = 1.0,
                 periods: Mapping[str, int] | None = None, period_wait: float = 0.0) -> None:
        if not sources:
            raise XenError("the stamp aligner needs at least one source")
        if model_rate_hz < 0 or max_wait < 0 or stale_after <= 0 or jump_threshold <= 0 or period_wait < 0:
            raise XenError(f"bad aligner settings: model_rate_hz={model_rate_hz} (>= 0), max_wait={max_wait} "
                           f"(>= 0), stale_after={stale_after} (> 0), jump_threshold={jump_threshold} (> 0), "
                           f"period_wait={period_wait} (>= 0)")
        self.columns = {s: tuple(c) for s, c in sources.items()}
        self.sources = tuple(self.columns)
        self.model_rate_hz = float(model_rate_hz)
        self.max_wait = float(max_wait)
        self.stale_after = float(stale_after)
        self._jump_threshold = float(jump_threshold)
        self.period_wait = float(period_wait)
        self.periods = {s: 1 for s in self.sources}
        for s, k in (periods or {}).items():
            self.set_period(s, k)
        self.reset()

    def set_period(self, source: str, period: int) -> None:
        """``source`` scores one model-rate frame in ``period`` (rule 6)."""
        if source not in self.columns:
            raise XenError(f"unknown source {source!r}")
        if int(period) < 1:
            raise XenError(f"period of {source} must be >= 1, got {period}")
        self.periods[source] = int(period)

    def wait_of(self, source: str) -> float:
        """Seconds a cell waits for ``source`` after its first score (rule 6, capped by ``max_wait``)."""
        if self.period_wait > 0 and self.model_rate_hz > 0:
            return min(self.max_wait, self.period_wait * self.periods[source] / self.model_rate_hz)
        return self.max_wait

    # -- state
    def reset(self) -> None:
        """Forget everything: no source seen, epoch 0, the next emitted cell has ``reset = True``."""
        self.status = {s: SourceStatus(StampGate(self._jump_ns, forward_gaps=True, confirm_around=True,
                                                 keep_held_on_old=True)) for s in self.sources}
        self.dropped: Counter = Counter()
        self.epoch = 0
        self.time_jumps = 0
        self.emitted = 0
        self.carried = 0
        # source -> (key, scores, nothing-to-score columns)
        self._carry: dict[str, tuple[tuple[int, int], dict[str, float | None], tuple[str, ...]]] = {}
        self._pending: dict[tuple[int, int], _Pending] = {}  # (epoch, cell) ->
        self._cells: dict[tuple[int, int], int] = {}  # (epoch, cell) -> the stamp standing for it
        self._last_key: tuple[int, int] | None = None  # last emitted (epoch, cell)
        self._newest: int | None = None  # newest stamp of the current epoch
        self._epoch_first: int | None = None
        self._t0: float | None = None
        self._now: float | None = None
        self._last_rx_any: float | None = None
        self._lag_floor: int | None = None  # first stamp after a global silence (stamp lag counts from it)

    @property
    def pending(self) -> int:
        """Cells waiting for scores."""
        return len(self._pending)

    def _clock(self, now: float) -> None:
        if self._t0 is None:
            self._t0 = now
        if self._now is not None and now < self._now:  # the clock went back (sim time loop)
            self._t0 = min(self._t0, now)
            for st in self.status.values():
                if st.last_rx is not None:
                    st.last_rx = min(st.last_rx, now)
            for p in self._pending.values():
                p.t_first = min(p.t_first, now)
        self._now = now

    @property
    def jump_threshold(self) -> float:
        """Seconds; a stamp this far from its source's previous one is a discontinuity (settable live)."""
        return self._jump_threshold

    @jump_threshold.setter
    def jump_threshold(self, value: float) -> None:
        self._jump_threshold = float(value)
        for st in self.status.values():
            st.gate.jump_ns = self._jump_ns

    @property
    def _jump_ns(self) -> int:
        return int(round(self.jump_threshold * 1e9))

    def cell_of(self, stamp: int) -> int:
        """Grid cell of ``stamp`` (ns)."""
        return int(round(stamp * 1e-9 * self.model_rate_hz)) if self.model_rate_hz > 0 else int(stamp)

    # -- input
    def add(self, source: str, stamp: int, scores: Mapping[str, float | None], now: float,
            nothing_to_score: Sequence[str] = ()) -> str:
        """One score message of ``source`` stamped ``stamp`` (ns), arrived at ``now`` (s).

        Args:
            source: A source name given to the constructor.
            stamp: Source image stamp in integer nanoseconds.
            scores: ``{column: raw or None}``; columns not of this source are ignored.
            now: Arrival time (s).
            nothing_to_score: Columns of this message without a score because the expert found nothing to
                score in the frame (no pair, no track long enough); they travel to
                :attr:`FusedCell.nothing_to_score` with the scores. Alignment does not depend on them.

        Returns:
            ``"ok"``, ``"held"`` (a discontinuity waiting for confirmation) or a drop reason of
            :data:`DROP_REASONS`.
        """
        self._clock(now)
        if source not in self.status:
            return self._drop("unknown_source")
        stamp = int(stamp)
        if self._last_rx_any is None:  # the first message of any source starts the never-seen clocks
            self._t0 = now
        elif now - self._last_rx_any > self.stale_after:
            # every source was silent (the camera stopped, a pause): a fresh start for the staleness clocks,
            # so that the first source back does not find the others stale
            self._t0 = now
            for o in self.status.values():
                if o.last_rx is not None:
                    o.last_rx = now
            self._lag_floor = stamp
        self._last_rx_any = now
        st = self.status[source]
        st.messages += 1
        st.last_rx = now
        vals = {c: scores.get(c) for c in self.columns[source] if c in scores}
        nothing = tuple(c for c in self.columns[source] if c in nothing_to_score and vals.get(c) is None)
        gate = st.gate
        if st.epoch < self.epoch:  # this source has not followed the last time jump yet
            near = self._newest is not None and gate.near(stamp, self._newest)
            if gate.last is None or gate.peek(stamp) == JUMP_BACK or near:
                st.epoch = self.epoch
                gate.reset()
        v = gate.update(stamp, _Message(vals, now, nothing))
        if v.stray is not None:  # the stream continued, or the held discontinuity led nowhere
            self._drop("stray")
        if v.kind == HELD:  # a discontinuity: act on it only once confirmed
            if not self._corroborated(source, stamp, back=stamp < gate.last):
                return "held"
            v = gate.confirm()
        if v.of_held:  # the held stamp again: it is confirmed, this message stands for it
            self._drop("duplicate")
        if v.jump is not None:
            return self._discontinuity(source, v)
        if not v.take:
            return self._drop("duplicate" if v.kind == DUPLICATE else "out_of_order")
        return self._take(source, v.take[0])

    def _corroborated(self, source: str, stamp: int, back: bool) -> bool:
        """Another source confirms a discontinuity of ``source`` to ``stamp``.

        A jump back needs another source that jumped back to the same time (its held stamp); a forward gap
        is also confirmed by another source whose stream is already there (e.g. a restarted expert catching up).
        A source lagging behind never confirms a jump back: its stamps are not a jump.
        """
        for o, st in self.status.items():
            if o == source:
                continue
            h = st.gate.held
            if h is not None and st.gate.near(h.stamp, stamp):
                return True
            if (not back and st.epoch == self.epoch and st.gate.last is not None
                    and st.gate.near(st.gate.last, stamp)):
                return True
        return False

    def _discontinuity(self, source: str, v: Verdict) -> str:
        """A confirmed discontinuity of ``source``: ``v.take`` (its first stamps after it, in order)."""
        st = self.status[source]
        first = v.take[0].stamp
        if v.jump == JUMP_BACK:  # a confirmed jump back: a new epoch for everybody
            self._time_jump()
            st.epoch = self.epoch
            for o, ost in self.status.items():  # sources that jumped with it join now
                h = ost.gate.held
                if o != source and h is not None and ost.gate.near(h.stamp, first):
                    ost.epoch = self.epoch
                    ost.gate.confirm()
                    self._take(o, h)
        else:  # a confirmed forward gap: the stamp lag of the others counts from it (they are not stale
            # because the stream jumped), and the sources holding the same gap are confirmed by it too
            # (else their first score after the gap would be lost as late)
            if self._lag_floor is None or first > self._lag_floor:
                self._lag_floor = first
            for o, ost in self.status.items():
                h = ost.gate.held
                if (o != source and h is not None and ost.epoch == self.epoch and ost.gate.near(h.stamp, first)
                        and (ost.gate.last is None or h.stamp > ost.gate.last)):
                    ost.gate.confirm()
                    self._take(o, h)
        r = "ok"
        for m in v.take:
            r = self._take(source, m)
        return r

    def _time_jump(self) -> None:
        # The pending cells of the old epoch stay: sources that did not jump yet may still complete them.
        self.epoch += 1
        self.time_jumps += 1
        self._newest = self._epoch_first = self._lag_floor = None

    def _take(self, source: str, m: Held) -> str:
        """Accept the message ``m`` of ``source`` that its stamp gate took (its stamp is the source's last)."""
        st, stamp, vals, nothing = self.status[source], m.stamp, m.payload.scores, m.payload.nothing
        key = (st.epoch, self.cell_of(stamp))
        if st.epoch == self.epoch:
            self._newest = stamp if self._newest is None else max(self._newest, stamp)
            if self._epoch_first is None:
                self._epoch_first = stamp
        if self._last_key is not None and key <= self._last_key:
            if (st.epoch == self.epoch and key[0] == self._last_key[0] and self.model_rate_hz > 0
                    and self._last_key[1] + 1 < key[1] + self.periods[source]):
                # rule 6: late but still fresh for the next cell: carried into it (a newer one replaces it)
                if source in self._carry:
                    self._drop("late")
                self._carry[source] = (key, vals, nothing)
                return "carried"
            return self._drop("late" if st.epoch == self.epoch else "old_epoch")
        p = self._pending.get(key)
        if p is None:
            p = self._pending[key] = _Pending(self._cells.setdefault(key, stamp), m.payload.t)
            if len(self._cells) > 4096:  # forget cells long emitted
                for c in sorted(self._cells)[:2048]:
                    if c not in self._pending:
                        del self._cells[c]
        if source in p.got:
            return self._drop("duplicate")
        p.got[source] = vals
        if nothing:
            p.nothing[source] = nothing
        return "ok"

    def _drop(self, reason: str) -> str:
        self.dropped[reason] += 1
        return reason

    # -- output
    def is_stale(self, source: str, now: float) -> bool:
        """True when ``source`` is stale at ``now`` (rule 5 of the module docstring)."""
        st = self.status[source]
        s = self.stale_after
        if st.last_rx is None:
            stale = self._t0 is not None and now - self._t0 > s
        else:
            stale = now - st.last_rx > s
        if not stale and self._newest is not None:
            ref = st.gate.last if (st.gate.last is not None and st.epoch == self.epoch) else self._epoch_first
            if ref is not None and self._lag_floor is not None:
                ref = max(ref, self._lag_floor)
            stale = ref is not None and (self._newest - ref) * 1e-9 > s
        return stale

    def poll(self, now: float) -> list[FusedCell]:
        """The cells that are complete or waited ``max_wait``, in order (also updates staleness)."""
        self._clock(now)
        for src, st in self.status.items():
            stale = self.is_stale(src, now)
            if stale and not st.stale:
                st.stale_events += 1
            st.stale = stale
        out = []
        while self._pending:
            key = min(self._pending)
            p = self._pending[key]
            waiting = [s for s in self.sources if s not in p.got and self._may_report(s, key)
                       and now - p.t_first < self.wait_of(s)]
            if waiting:
                break
            out.append(self._emit(key))
        return out

    def next_deadline(self, now: float) -> float | None:
        """The earliest time, not before ``now``, at which :meth:`poll` may emit the oldest pending cell
        without a new message; None when no cell is pending.

        Right after :meth:`poll` the oldest pending cell waits for at least one source. A waited-for source
        stops holding it back when its wait runs out (``t_first + wait_of(source)``, rules 2 and 6) or when it
        goes stale for silence (``stale_after`` after its last message, rule 5); the first of these times
        is when polling again can change the outcome. Staleness is strict (silent for *more* than
        ``stale_after``), so a deadline equal to ``now`` means "just after now". A caller that polls at these
        times (a one-shot timer) and on each arrival emits the same cells as a periodic poll that also polls
        before taking each arrival, each up to the poll's period earlier.
        """
        if not self._pending:
            return None
        key = min(self._pending)
        p = self._pending[key]
        times = []
        for s in self.sources:
            if s in p.got or not self._may_report(s, key) or now - p.t_first >= self.wait_of(s):
                continue
            times.append(p.t_first + self.wait_of(s))
            st = self.status[s]
            silent_since = st.last_rx if st.last_rx is not None else self._t0
            if silent_since is not None and silent_since + self.stale_after >= now:
                times.append(silent_since + self.stale_after)
        return min(times) if times else now

    def _may_report(self, source: str, key: tuple[int, int]) -> bool:
        """``source`` is live and has not passed the cell ``key = (epoch, cell)`` yet (its stream is in
        order, so a source that reported a later cell, or followed a later time jump, never reports it)."""
        st = self.status[source]
        if st.stale or st.epoch > key[0]:
            return False
        return st.epoch < key[0] or st.gate.last is None or self.cell_of(st.gate.last) < key[1]

    def _emit(self, key: tuple[int, int]) -> FusedCell:
        p = self._pending.pop(key)
        carried: dict[str, int] = {}
        for src, (ckey, vals, nothing) in list(self._carry.items()):
            del self._carry[src]
            if ckey[0] == key[0] and src not in p.got and key[1] < ckey[1] + self.periods[src]:
                p.got[src] = vals  # rule 6: still fresh
                if nothing:
                    p.nothing[src] = nothing
                carried[src] = ckey[1]
                self.carried += 1
            else:
                self._drop("late")
        scores: dict[str, float | None] = {}
        for src in self.sources:
            scores.update(p.got.get(src, {}))
        reset = self._last_key is None or self._last_key[0] != key[0]
        cell = FusedCell(p.stamp, key[1], key[0], scores, tuple(s for s in self.sources if s in p.got),
                         tuple(s for s in self.sources if s not in p.got), reset, p.t_first,
                         {s: carried[s] for s in self.sources if s in carried},
                         tuple(c for s in self.sources for c in p.nothing.get(s, ())))
        self._last_key = key
        self.emitted += 1
        return cell

    def flush(self, now: float) -> list[FusedCell]:
        """Every pending cell now, in order (end of a stream)."""
        self._clock(now)
        out = []
        while self._pending:
            out.append(self._emit(min(self._pending)))
        return out
