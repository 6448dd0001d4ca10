"""Stamp order of one message stream: new, duplicate, out of order, or a time jump held until confirmed.

ROS-free, stepped by explicit stamps (integer ns). One :class:`StampGate` per stream is the only place that
decides what a stamp is: the expert and tracker nodes gate their input messages with one, the fusion's
:class:`xen_core.fusion.align.StampAligner` keeps one per score source.

A stamp ``s`` is classified against the stream's last taken stamp ``last`` (``J`` = ``jump_ns``):

* ``new``: no last stamp yet, or ``s > last`` (with ``forward_gaps``: ``last < s <= last + J``);
* ``duplicate_stamp``: ``s == last``;
* ``out_of_order``: ``last - J <= s < last``;
* ``jump_back``: ``s < last - J`` (a bag loop, a clock reset);
* ``jump_forward`` (only with ``forward_gaps``): ``s > last + J`` (a gap).

:meth:`StampGate.update` takes a new stamp as the last one and *holds* a jump instead of acting on it; the
stream's next stamp decides. If it continues the old stream (``new``), the held stamp was **stray**: it is
dropped (:attr:`Verdict.stray`) and the stream goes on untouched. If it is close to the held stamp, the jump is
**confirmed**: the held stamp starts the stream again (:attr:`Verdict.jump`). Otherwise the held stamp led
nowhere (stray too) and the new stamp is judged on its own. The caller confirms a held jump itself with
:meth:`StampGate.confirm`: after a hold time (the expert nodes' ``jump_hold``), at once (the tracker, an expert
with ``jump_hold`` 0), or when another stream corroborates it (the aligner).

The nodes and the aligner differ in three details, each a flag (the nodes use none of them, the aligner all):

* ``forward_gaps``: a stamp more than ``J`` after the last one is a jump too (else it is just new);
* ``confirm_around``: a held stamp is confirmed by the next stamp within ``J`` of it, before or after it, and
  both are taken in stamp order (the same stamp again: the newer one is taken, :attr:`Verdict.of_held`); a
  confirmed held stamp is taken as the last one as it is. Without it the next stamp confirms the held one when
  it continues from it (``h < s <= h + J``), the same stamp again is a duplicate (the hold goes on), and a
  confirmed held stamp is judged again against the last one (taken as the last only while still a jump or new);
* ``keep_held_on_old``: a stamp that is a duplicate or out of order for the old stream is dropped and leaves the
  held stamp alone (else it is judged against the held stamp first).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

#: Classes of a stamp (:meth:`StampGate.peek`); ``duplicate_stamp`` and ``out_of_order`` are the nodes' bad-input
#: reasons.
NEW, DUPLICATE, OUT_OF_ORDER, JUMP_BACK, JUMP_FORWARD = "new", "duplicate_stamp", "out_of_order", "jump_back", \
    "jump_forward"
#: :attr:`Verdict.kind` of a stamp that is a jump, held until confirmed.
HELD = "held"
JUMPS = (JUMP_BACK, JUMP_FORWARD)


@dataclass(frozen=True)
class Held:
    """A stamp with what the caller attached to it (the frame to score, the scores to align)."""

    stamp: int
    payload: Any = None


@dataclass(frozen=True)
class Verdict:
    """What one stamp did to the stream (:meth:`StampGate.update`, :meth:`StampGate.confirm`).

    Attributes:
        kind: This stamp's fate: ``new`` (it is in :attr:`take`), ``held`` (a jump waiting for confirmation),
            ``duplicate_stamp`` or ``out_of_order`` (dropped, unless :attr:`of_held` under ``confirm_around``).
        take: The stamps to take now, in this order: a held stamp it confirmed and/or this stamp.
        jump: :data:`JUMP_BACK` or :data:`JUMP_FORWARD` when ``take[0]`` starts the stream again after a confirmed
            jump (the caller resets what follows the stream); None when the stream just goes on.
        stray: The held stamp this one showed to be stray (dropped).
        continued: The stray one was dropped because this stamp continued the old stream (else it led nowhere).
        of_held: This stamp equals the held one.
    """

    kind: str
    take: tuple[Held, ...] = ()
    jump: str | None = None
    stray: Held | None = None
    continued: bool = False
    of_held: bool = False


class StampGate:
    """Order check of the stamps (integer ns) of one stream, with a held time jump (module docstring: the rule).

    Args:
        jump_ns: A stamp further than this from the last one is a jump (``jump_threshold`` in ns); callers may
            change :attr:`jump_ns` at run time.
        forward_gaps: A stamp more than ``jump_ns`` after the last one is a jump too.
        confirm_around: A held stamp is confirmed by a stamp within ``jump_ns`` on either side of it.
        keep_held_on_old: A duplicate or out-of-order stamp of the old stream leaves the held stamp alone.
    """

    def __init__(self, jump_ns: int, *, forward_gaps: bool = False, confirm_around: bool = False,
                 keep_held_on_old: bool = False) -> None:
        self.jump_ns = int(jump_ns)
        self.forward_gaps = forward_gaps
        self.confirm_around = confirm_around
        self.keep_held_on_old = keep_held_on_old
        self.reset()

    def peek(self, stamp: int) -> str:
        """The class of ``stamp`` against the last stamp, without taking it."""
        last = self.last
        if last is None:
            return NEW
        if stamp == last:
            return DUPLICATE
        if stamp < last:
            return JUMP_BACK if self.jumps_back(stamp, last) else OUT_OF_ORDER
        return JUMP_FORWARD if self.forward_gaps and stamp > last + self.jump_ns else NEW

    def jumps_back(self, stamp: int, ref: int) -> bool:
        """``stamp`` is more than ``jump_ns`` before ``ref``."""
        return stamp < ref - self.jump_ns

    def near(self, a: int, b: int) -> bool:
        """The stamps ``a`` and ``b`` are within ``jump_ns`` of each other."""
        return abs(a - b) <= self.jump_ns

    def reset(self) -> None:
        """Forget the stream: no last stamp, nothing held."""
        self.last: int | None = None
        self.held: Held | None = None

    def update(self, stamp: int, payload: Any = None) -> Verdict:
        """Judge the next stamp of the stream (carrying ``payload``), first against a held one.

        Returns:
            The :class:`Verdict`; the gate has taken what :attr:`Verdict.take` lists (the last of it is the last
            stamp now) and holds ``stamp`` when the verdict is ``held``.
        """
        this = Held(int(stamp), payload)
        h = self.held
        stray, continued, jump = None, False, None
        confirmed: tuple[Held, ...] = ()  # a held stamp this one confirmed, then this one when it is new
        if h is not None:
            kind = self.peek(this.stamp)
            if kind == NEW:  # the old stream goes on: the held one was stray
                stray, continued = h, True
            elif self.keep_held_on_old and kind in (DUPLICATE, OUT_OF_ORDER):
                return Verdict(kind)
            elif self.confirm_around:
                if self.near(h.stamp, this.stamp):
                    return self._confirm_around(h, this)
                stray = h
            elif this.stamp == h.stamp:
                return Verdict(DUPLICATE, of_held=True)
            elif h.stamp < this.stamp <= h.stamp + self.jump_ns:  # continues from the held stamp: a jump
                held = self.confirm()
                confirmed, jump = held.take, held.jump
            else:  # led nowhere: stray, and this one is judged on its own
                stray = h
            if stray is not None:
                self.held = None
        kind = self.peek(this.stamp)
        if kind in JUMPS:
            self.held = this
            kind = HELD
        elif kind == NEW:
            self.last = this.stamp
            confirmed += (this,)
        return Verdict(kind, confirmed, jump, stray, continued)

    def _confirm_around(self, h: Held, this: Held) -> Verdict:
        self.held = None
        dup = this.stamp == h.stamp
        take = (this,) if dup else (h, this) if h.stamp < this.stamp else (this, h)
        jump = JUMP_BACK if take[0].stamp < self.last else JUMP_FORWARD
        self.last = take[-1].stamp
        return Verdict(DUPLICATE if dup else NEW, take, jump, of_held=dup)

    def confirm(self) -> Verdict:
        """Confirm the held jump now: the stream starts again at the held stamp (:attr:`Verdict.take`)."""
        h, self.held = self.held, None
        if h is None:
            raise ValueError("no held stamp to confirm")
        jump = JUMP_BACK if self.last is not None and h.stamp < self.last else JUMP_FORWARD
        if self.confirm_around or self.peek(h.stamp) not in (DUPLICATE, OUT_OF_ORDER):
            self.last = h.stamp
        return Verdict(NEW, (h,), jump)
