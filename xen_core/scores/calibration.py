r"""Expert score normalisation and thresholds from a kernel density estimate (Sec. 5.1).

Each expert's scores on normal training data are summarised by a Gaussian
kernel density estimate :math:`\hat p` (bandwidth by Scott's rule, as
``scipy.stats.gaussian_kde``). From :math:`\hat p` we take, by numerical
integration on a fine grid,

* the mean :math:`\mu = \int s\,\hat p(s)\,ds` and the standard deviation
  :math:`\sigma`, used to normalise a score, eq. (score-normalization):
  :math:`\bar s = (s - \mu) / \sigma`;
* the threshold :math:`\tau = U(\alpha)`, the upper :math:`\alpha`-quantile,
  i.e. the score with :math:`\int_{-\infty}^{\tau} \hat p = \alpha`
  (:math:`\alpha = 0.95` confidence by default): an expert alone alarms when
  :math:`s > \tau`.

Support. A plain KDE puts mass below zero even when scores cannot be
negative. For scores on :math:`[0, \infty)` we use the transformation trick:
fit the KDE to :math:`u = \log s`, so that :math:`\hat p_s(s) = \hat p_u(\log s)/s`
has support on :math:`(0, \infty)`. Then :math:`\mu = \int e^u \hat p_u(u)\,du`,
:math:`E[s^2] = \int e^{2u} \hat p_u(u)\,du` and :math:`\tau = \exp(U_u(\alpha))`
since :math:`\log` is monotone.

The per-expert choice (``DEFAULT_SUPPORT``):

* ``ffp`` is ``real``: :math:`s^{ffp} = -\mathrm{PSNR} = 10\log_{10}\mathrm{MSE}` is
  negative for any reasonable prediction (MSE < 1 on [0, 1] images), so the
  log trick does not apply; the paper's "all scores are positive" does not
  hold for it.
* ``str`` (an L1 + TV loss), ``int`` (a scaled RMSE) and ``beh`` (a scaled
  STD) are ``positive``. ``int`` and ``beh`` are exactly 0 on frames without
  objects, and their low-passed version can undershoot slightly below 0, so
  before the log they are clipped at a ``floor`` of 1e-3 times the median
  positive score (stored in the JSON). The clipped values stay in the fit:
  they are part of the signal that the fusion normalises.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Mapping

import numpy as np
from scipy import integrate, stats

from xen_core import BASELINES, EXPERTS, LOWPASS_EXPERTS, MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.scores.lowpass import smooth_clip

if TYPE_CHECKING:
    from xen_core.scores.io import ClipScores

DEFAULT_SUPPORT = {"ffp": "real", "str": "positive", "int": "positive", "beh": "positive",
                   # Baselines: Conv-AE's MSE and FOL's STD are positive; AnoPred is -PSNR like ffp; the
                   # FOL-Ensemble map mean is positive.
                   "conv_ae": "positive", "anopred": "real", "fol": "positive", "fol_ensemble": "positive"}
DEFAULT_ALPHA = 0.95
FLOOR_FRACTION = 1e-3
GRID_POINTS = 8192


@dataclass
class ExpertCalibration:
    """Normalisation and threshold of one expert's score.

    Attributes:
        mean: :math:`\\mu` of the KDE.
        std: :math:`\\sigma` of the KDE.
        threshold: :math:`\\tau^{exp}`, the upper alpha-quantile, in raw score units.
        support: ``"real"`` or ``"positive"`` (log-transformed KDE).
        alpha: Confidence level of the threshold.
        n: Number of scores fitted.
        bandwidth: Kernel standard deviation (in log units for ``positive``).
        floor: Scores are clipped at this value before the log (``positive`` only).
    """

    mean: float
    std: float
    threshold: float
    support: str
    alpha: float = DEFAULT_ALPHA
    n: int = 0
    bandwidth: float = 0.0
    floor: float | None = None

    def normalize(self, s: float | np.ndarray) -> float | np.ndarray:
        """eq. (score-normalization): :math:`\\bar s = (s - \\mu)/\\sigma`."""
        return (s - self.mean) / self.std

    @property
    def normalized_threshold(self) -> float:
        """:math:`\\bar\\tau^{exp} = (\\tau^{exp} - \\mu)/\\sigma`."""
        return float(self.normalize(self.threshold))

    def to_dict(self) -> dict:
        return {k: v for k, v in asdict(self).items() if v is not None}

    @classmethod
    def from_dict(cls, d: Mapping, where: str = "calibration") -> "ExpertCalibration":
        try:
            cal = cls(**{k: d[k] for k in ("mean", "std", "threshold", "support") if k in d},
                      **{k: d[k] for k in ("alpha", "n", "bandwidth", "floor") if k in d})
        except TypeError as e:
            raise XenError(f"{where}: needs mean, std, threshold and support ({e})") from None
        if cal.support not in ("real", "positive"):
            raise XenError(f"{where}: support must be 'real' or 'positive', got {cal.support!r}")
        for k in ("mean", "std", "threshold"):
            v = getattr(cal, k)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise XenError(f"{where}: {k} must be a finite number, got {v!r}")
        if not cal.std > 0:
            raise XenError(f"{where}: std must be > 0, got {cal.std}")
        return cal


def fit_expert(scores: np.ndarray, support: str = "real", alpha: float = DEFAULT_ALPHA) -> ExpertCalibration:
    """Fit the KDE to normal-data scores and integrate mean, std and threshold.

    Args:
        scores: Scores on normal data (NaN entries are ignored).
        support: ``"real"`` or ``"positive"`` (see the module docstring).
        alpha: Confidence level; the threshold is the alpha-quantile of the KDE.

    Raises:
        XenError: With fewer than two distinct finite scores, or a bad argument.
    """
    if support not in ("real", "positive"):
        raise XenError(f"support must be 'real' or 'positive', got {support!r}")
    if not 0 < alpha < 1:
        raise XenError(f"alpha must be in (0, 1), got {alpha}")
    s = np.asarray(scores, dtype=float)
    s = s[np.isfinite(s)]
    floor = None
    if support == "positive":
        pos = s[s > 0]
        if len(pos) == 0:
            raise XenError("cannot calibrate a positive score with no score above 0 (no objects ever seen?)")
        floor = float(FLOOR_FRACTION * np.median(pos))
        u = np.log(np.maximum(s, floor))
    else:
        u = s
    if len(np.unique(u)) < 2:
        raise XenError(f"cannot fit a KDE to {len(s)} score(s) with fewer than 2 distinct values")
    kde = stats.gaussian_kde(u, bw_method="scott")
    h = float(np.sqrt(kde.covariance[0, 0]))
    grid = np.linspace(u.min() - 8 * h, u.max() + 8 * h, GRID_POINTS)
    p = kde(grid)
    p /= integrate.trapezoid(p, grid)
    cdf = integrate.cumulative_trapezoid(p, grid, initial=0.0)
    q = float(np.interp(alpha, cdf, grid))
    if support == "positive":
        m1 = integrate.trapezoid(np.exp(grid) * p, grid)
        m2 = integrate.trapezoid(np.exp(2 * grid) * p, grid)
        threshold = math.exp(q)
    else:
        m1 = integrate.trapezoid(grid * p, grid)
        m2 = integrate.trapezoid(grid**2 * p, grid)
        threshold = q
    var = max(m2 - m1**2, 0.0)
    std = math.sqrt(var)
    if not std > 0:
        raise XenError("calibration gave a zero standard deviation")
    return ExpertCalibration(float(m1), std, float(threshold), support, float(alpha), int(len(s)), h, floor)


@dataclass
class Calibration:
    """The calibration of every expert in use, as stored in ``calibration.json``.

    JSON form::

        {"alpha": 0.95, "fs": 10.0,
         "lowpass": {"experts": ["int", "beh"], "order": 2, "cutoff_hz": 0.2},
         "experts": {"ffp": {"mean": .., "std": .., "threshold": .., "support": "real"}, ...}}
    """

    experts: dict[str, ExpertCalibration] = field(default_factory=dict)
    alpha: float = DEFAULT_ALPHA
    fs: float = MODEL_RATE_HZ
    lowpass_order: int = 2
    lowpass_cutoff: float = 0.2

    def __getitem__(self, name: str) -> ExpertCalibration:
        try:
            return self.experts[name]
        except KeyError:
            raise XenError(f"calibration has no expert {name!r}; it has {','.join(self.experts) or 'none'}") from None

    def ensemble_threshold(self, names: list[str] | tuple[str, ...]) -> float:
        """Sec. 5.2: :math:`\\tau = \\frac1n\\sum \\bar\\tau^{exp}` over the experts in use."""
        return float(np.mean([self[n].normalized_threshold for n in names]))

    def merged(self, other: "Calibration") -> "Calibration":
        """A calibration holding both sets of experts (``other`` wins on a clash)."""
        for attr in ("fs", "lowpass_order", "lowpass_cutoff"):
            if self.experts and other.experts and getattr(self, attr) != getattr(other, attr):
                raise XenError(f"cannot merge calibrations with different {attr}: "
                               f"{getattr(self, attr)} vs {getattr(other, attr)}")
        return Calibration({**self.experts, **other.experts}, other.alpha if other.experts else self.alpha,
                           other.fs if other.experts else self.fs,
                           other.lowpass_order if other.experts else self.lowpass_order,
                           other.lowpass_cutoff if other.experts else self.lowpass_cutoff)

    def to_dict(self) -> dict:
        return {
            "alpha": self.alpha,
            "fs": self.fs,
            "lowpass": {"experts": list(LOWPASS_EXPERTS), "order": self.lowpass_order, "cutoff_hz": self.lowpass_cutoff},
            "experts": {k: v.to_dict() for k, v in self.experts.items()},
        }

    @classmethod
    def from_dict(cls, d: Mapping, where: str = "calibration") -> "Calibration":
        if not isinstance(d, Mapping) or not isinstance(d.get("experts"), Mapping):
            raise XenError(f"{where}: not a xen calibration (no 'experts' object)")
        unknown = [k for k in d["experts"] if k not in EXPERTS + BASELINES]
        if unknown:
            raise XenError(f"{where}: unknown score(s) {','.join(unknown)}; expected any of "
                           f"{','.join(EXPERTS + BASELINES)}")
        lp = d.get("lowpass", {})
        return cls({k: ExpertCalibration.from_dict(v, f"{where}: expert {k}") for k, v in d["experts"].items()},
                   float(d.get("alpha", DEFAULT_ALPHA)), float(d.get("fs", MODEL_RATE_HZ)),
                   int(lp.get("order", 2)), float(lp.get("cutoff_hz", 0.2)))

    def save(self, path: str | Path) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    @classmethod
    def load(cls, path: str | Path) -> "Calibration":
        path = Path(path)
        if not path.is_file():
            raise XenError(f"{path}: no such calibration file")
        try:
            d = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise XenError(f"{path}: not valid JSON ({e})") from None
        return cls.from_dict(d, str(path))


def calibrate_clips(
    clips: Mapping[str, "ClipScores"],
    alpha: float = DEFAULT_ALPHA,
    fs: float = MODEL_RATE_HZ,
    support: Mapping[str, str] | None = None,
    experts: list[str] | None = None,
    cutoff: float = 0.2,
    order: int = 2,
) -> Calibration:
    """Calibrate every expert column of normal-data clips.

    ``int`` and ``beh`` are low-passed per clip first (:func:`xen_core.scores.lowpass.smooth_clip`),
    so the fit sees exactly what the fusion normalises.

    Args:
        clips: ``{clip: ClipScores}`` of normal data (e.g. from ``read_scores_csv``).
        alpha: Confidence level of the thresholds.
        fs: Score rate in Hz, for the low-pass.
        support: Per-expert override of ``DEFAULT_SUPPORT``.
        experts: Columns to calibrate (default: all expert columns present).
    """
    support = {**DEFAULT_SUPPORT, **(support or {})}
    names = experts or [e for e in EXPERTS + BASELINES if any(e in c.columns for c in clips.values())]
    cal = Calibration(alpha=alpha, fs=fs, lowpass_order=order, lowpass_cutoff=cutoff)
    for name in names:
        pooled = []
        for c in clips.values():
            if name not in c.columns:
                continue
            v = c.columns[name]
            pooled.append(smooth_clip(v, fs, cutoff, order) if name in LOWPASS_EXPERTS else v)
        values = np.concatenate(pooled) if pooled else np.array([])
        values = values[np.isfinite(values)]
        if len(values) == 0:
            raise XenError(f"expert {name!r} has no score to calibrate on")
        try:
            cal.experts[name] = fit_expert(values, support[name], alpha)
        except XenError as e:
            raise XenError(f"expert {name!r}: {e}") from None
    return cal
