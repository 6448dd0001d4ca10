"""The shipped operating point of the fused alarm: τ of each ensemble, fitted on the fused score of normal driving.

Sec. 5.2's ensemble threshold, :math:`\\tau = \\frac1n\\sum\\bar\\tau^{exp}`, asks every expert to be at its own
α-quantile at once; the fused score averages n roughly independent states, so that τ is several of its own
standard deviations out and the alarm almost never fires (docs/evaluation.md). The operating point instead holds, per
ensemble (``"ffp,str,int,beh"``), the upper ``alpha``-quantile of the fused score on normal calibration clips
(:func:`xen_core.fusion.kalman.fit_fused_threshold`), with the start mode it was fitted for and the
normalisation (each expert's calibrated mean and std) it was fitted under. A deviation from the paper, named in
``docs/fusion.md``.

``xen_core/weights/operating_point.json`` is written by ``scripts/fit_operating_point.py``. The fusion node
and ``xen evaluate`` / ``xen fuse`` read it; when the calibration in use is not the one it was fitted under
(another checkpoint, a recalibration for another camera), it does not apply
(:meth:`OperatingPoint.threshold_for` says why) and the paper's rule is used.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

from xen_core.errors import XenError

#: The shipped file.
DEFAULT_PATH = Path(__file__).resolve().parents[1] / "weights" / "operating_point.json"


#: What ``--operating-point`` (``xen evaluate``, ``xen fuse``) and the fusion node's ``operating_point`` take.
OPTION_HELP = ("fused alarm threshold: 'shipped' (xen_core/weights/operating_point.json), a file of "
               "scripts/fit_operating_point.py, or 'paper' (Sec. 5.2: the mean of the normalised expert thresholds); "
               "a file applies only to the experts, start mode and calibration it was fitted for, else the paper's "
               "rule is used")


def from_option(value: str) -> "OperatingPoint | None":
    """The operating point an option value names (``shipped``, ``paper`` or a path); None for ``paper``."""
    if value == "paper":
        return None
    return OperatingPoint.load(None if value in ("", "shipped") else value)


def key(experts: Sequence[str]) -> str:
    return ",".join(experts)


@dataclass
class OperatingPoint:
    """Fused thresholds per ensemble and what they were fitted on.

    Attributes:
        alpha: Confidence level of the fused thresholds.
        start: Kalman start mode they were fitted for (``immediate`` / ``all``).
        thresholds: ``{"ffp,str,int,beh": τ, ...}``.
        normalization: ``{column: [mean, std]}`` of the calibration it was fitted under.
        meta: Provenance (clips, frames, command).
    """

    alpha: float
    start: str
    thresholds: dict[str, float]
    normalization: dict[str, list[float]] = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"alpha": self.alpha, "start": self.start, "thresholds": self.thresholds,
                "normalization": self.normalization, "meta": self.meta}

    @classmethod
    def from_dict(cls, d: Mapping, where: str = "operating point") -> "OperatingPoint":
        try:
            return cls(float(d["alpha"]), str(d["start"]), {str(k): float(v) for k, v in d["thresholds"].items()},
                       {str(k): [float(v[0]), float(v[1])] for k, v in d.get("normalization", {}).items()},
                       dict(d.get("meta", {})))
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise XenError(f"{where}: not a xen operating point ({type(e).__name__}: {e})") from None

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    @classmethod
    def load(cls, path: str | Path | None = None) -> "OperatingPoint | None":
        """The operating point at ``path`` (default: the shipped one; None when the shipped one is absent)."""
        p = Path(path) if path else DEFAULT_PATH
        if not p.is_file():
            if path:
                raise XenError(f"{p}: no such operating-point file")
            return None
        try:
            d = json.loads(p.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise XenError(f"{p}: cannot read the operating point ({type(e).__name__}: {e})") from None
        return cls.from_dict(d, str(p))

    def threshold_for(self, experts: Sequence[str], start: str, calibration=None) -> tuple[float | None, str]:
        """``(τ, "")`` when this operating point applies to the ensemble, else ``(None, why not)``.

        Args:
            experts: The fused experts (score columns, state order).
            start: The fusion's start mode.
            calibration: The :class:`~xen_core.scores.calibration.Calibration` in use (None: not checked);
                each expert's mean and std must be those the thresholds were fitted under.
        """
        k = key(experts)
        if k not in self.thresholds:
            return None, f"no fused threshold for {k}"
        if start != self.start:
            return None, f"fitted for start mode {self.start!r}, not {start!r}"
        if calibration is not None:
            for e in experts:
                ref = self.normalization.get(e)
                c = calibration.experts.get(e)
                if ref is None or c is None or not (math.isclose(c.mean, ref[0], rel_tol=1e-9, abs_tol=1e-12)
                                                    and math.isclose(c.std, ref[1], rel_tol=1e-9, abs_tol=1e-12)):
                    return None, f"fitted under another calibration of {e}"
        return self.thresholds[k], ""


def normalization_of(calibration, experts: Sequence[str]) -> dict[str, list[float]]:
    """``{column: [mean, std]}`` of ``calibration`` for :attr:`OperatingPoint.normalization`."""
    return {e: [float(calibration[e].mean), float(calibration[e].std)] for e in experts}
