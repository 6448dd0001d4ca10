r"""Expert score normalisation and thresholds from a kernel density estimate (Sec. 5.1).

Each expert's scores on normal training data are summarised by a Gaussian
kernel density estimate :math:`\hat p` (bandwidth by Scott's rule, as
``scipy.stats.gaussian_kde``). From :math:`\hat p` we take, by numerical
integration on a fine grid,

* the mean :math:`\mu = \int s\,\hat p(s)\,ds` and the standard deviation
  :math:`\sigma`, which normalise a score, eq. (score-normalization):
  :math:`\bar s = (s - \mu) / \sigma`;
* the threshold :math:`\tau = U(\alpha)`, the upper :math:`\alpha`-quantile,
  i.e. the score with :math:`\int_{-\infty}^{\tau} \hat p = \alpha`
  (:math:`\alpha = 0.95` confidence by default): an expert alone alarms when
  :math:`s > \tau`.

Support. A plain KDE puts mass below zero even when scores cannot be
negative, and scores that are exactly 0 (``int`` with no pair of tracks,
``beh`` / FOL with no object) are a point mass, not a density. For scores on
:math:`[0, \infty)` the fitted distribution is therefore the mixture

.. math::
    F(s) = p_0\,\mathbb 1[s \ge 0] + (1 - p_0)\,F_+(s),

with :math:`p_0` the fraction of scores :math:`\le 0` (exact zeros, and the
tiny undershoot of the low-pass below 0, which is the filtered image of zeros)
and :math:`F_+` a KDE of the positive scores only. Mean and second moment are
:math:`\mu = (1-p_0)\,\mu_+`, :math:`E[s^2] = (1-p_0)\,E_+[s^2]`, and the
threshold is :math:`\tau = 0` when :math:`\alpha \le p_0`, else
:math:`\tau = F_+^{-1}\big((\alpha - p_0)/(1 - p_0)\big)`, so that the
fraction of normal frames above :math:`\tau` is :math:`1-\alpha` under the
whole mixture. Two KDEs of the positive part:

* ``positive``: the paper's transformation trick: the KDE of :math:`u = \log s`,
  so that :math:`\hat p_+(s) = \hat p_u(\log s)/s`; then
  :math:`\mu_+ = \int e^u \hat p_u(u)\,du`,
  :math:`E_+[s^2] = \int e^{2u} \hat p_u(u)\,du`, :math:`\tau = \exp(U_u(\cdot))`.
* ``nonnegative``: a KDE of :math:`s` reflected at 0,
  :math:`\hat p_+(s) = \hat k(s) + \hat k(-s)` for :math:`s \ge 0`. Used for the
  low-passed ``int`` and ``beh``: a low-passed score decays smoothly towards 0
  after the last pair/object, so its positive part has a tail of values far
  below the typical score (``1e-4`` .. ``1e-2``) which the log maps to a long
  left tail; Scott's bandwidth in log units then widens the right tail and
  :math:`\tau` (measured on KITTI: log KDE gives 1.0 % of the frames above
  :math:`\tau_{int}`, the reflected KDE 4.3 %).

The per-expert choice (``ExpertSpec.support`` in the registry, ``xen_core.experts.DEFAULT_SUPPORT``; the
caller passes it):

* ``ffp`` is ``real``: :math:`s^{ffp} = -\mathrm{PSNR} = 10\log_{10}\mathrm{MSE}` is
  negative for any reasonable prediction (MSE < 1 on [0, 1] images), so the
  log trick does not apply; the paper's "all scores are positive" does not
  hold for it. Likewise AnoPred.
* ``str`` (an L1 + TV loss), Conv-AE, FOL and FOL-Ensemble are ``positive``.
* ``int`` (a scaled RMSE) and ``beh`` (a scaled STD), low-passed, are ``nonnegative``.

Threshold (``threshold_method``). ``kde`` is the paper's :math:`\tau = U(\alpha)` of the fitted
distribution above. ``empirical`` (default) is the same mixture formula with :math:`F_+` the
empirical distribution of the positive calibration scores (``numpy.quantile``, linear
interpolation): the KDE's tail reaches past the largest calibration score by a few bandwidths, so
for short-tailed or small samples the KDE quantile lies above (almost) every normal frame
(measured: FOL on solidWhiteRight, 87 frames: KDE :math:`\tau` 0.00662 above the maximum 0.00647,
0 % of the frames above it; ``int`` on KITTI: 4.3 %). The empirical one puts
:math:`1-\alpha` of the calibration frames above :math:`\tau`, which is what the threshold is for.
Mean and standard deviation always come from the KDE mixture (eq. score-normalization).

A calibration fitted without the mixture carries a ``floor`` (the value its scores were clipped
at); it loads, and its ``floor`` is kept for information only.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Iterable, Mapping

import numpy as np
from scipy import integrate, stats

from xen_core.config import LOWPASS_CUTOFF_HZ, MODEL_RATE_HZ, SUPPORTS, current_keys
from xen_core.errors import XenError
from xen_core.scores.lowpass import LOWPASS_STARTS, smooth_clip
from xen_core.scores.novelty import GAP_S, MIN_HISTORY_S, WINDOW_S, RunningMedianNovelty, novelty_clip

if TYPE_CHECKING:
    from xen_core.scores.io import ClipScores

DEFAULT_ALPHA = 0.95
THRESHOLD_METHODS = ("empirical", "kde")
DEFAULT_THRESHOLD_METHOD = "empirical"
GRID_POINTS = 8192


@dataclass
class ExpertCalibration:
    """Normalisation and threshold of one expert's score.

    Attributes:
        mean: :math:`\\mu` of the KDE.
        std: :math:`\\sigma` of the KDE.
        threshold: :math:`\\tau^{exp}`, the upper alpha-quantile, in raw score units.
        support: ``"real"``, ``"positive"`` (point mass at 0 + log-transformed KDE) or
            ``"nonnegative"`` (point mass at 0 + KDE reflected at 0).
        alpha: Confidence level of the threshold.
        n: Number of scores fitted (zeros included).
        bandwidth: Kernel standard deviation (in log units for ``positive``).
        p_zero: :math:`p_0`, the fraction of scores <= 0 (point mass at 0; not for ``real``).
        threshold_method: ``empirical`` or ``kde`` (see the module docstring).
        floor: The clipping value of a calibration fitted without the mixture; kept for information, unused.
    """

    mean: float
    std: float
    threshold: float
    support: str
    alpha: float = DEFAULT_ALPHA
    n: int = 0
    bandwidth: float = 0.0
    p_zero: float | None = None
    threshold_method: str | None = None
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
                      **{k: d[k] for k in ("alpha", "n", "bandwidth", "p_zero", "threshold_method", "floor") if k in d})
        except TypeError as e:
            raise XenError(f"{where}: needs mean, std, threshold and support ({e})") from None
        if cal.support not in SUPPORTS:
            raise XenError(f"{where}: support must be one of {', '.join(SUPPORTS)}, got {cal.support!r}")
        for k in ("mean", "std", "threshold"):
            v = getattr(cal, k)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise XenError(f"{where}: {k} must be a finite number, got {v!r}")
        if not cal.std > 0:
            raise XenError(f"{where}: std must be > 0, got {cal.std}")
        return cal


def _kde_on_grid(x: np.ndarray, reflect: bool) -> tuple[np.ndarray, np.ndarray, float]:
    """Scott's-rule Gaussian KDE of ``x`` on a fine grid, normalised to integrate to 1.

    With ``reflect`` the density is folded at 0 (``k(s) + k(-s)`` on ``s >= 0``).

    Returns:
        ``(grid, pdf, bandwidth)``.
    """
    kde = stats.gaussian_kde(x, bw_method="scott")
    h = float(np.sqrt(kde.covariance[0, 0]))
    if reflect:
        grid = np.linspace(0.0, x.max() + 8 * h, GRID_POINTS)
        p = kde(grid) + kde(-grid)
    else:
        grid = np.linspace(x.min() - 8 * h, x.max() + 8 * h, GRID_POINTS)
        p = kde(grid)
    p /= integrate.trapezoid(p, grid)
    return grid, p, h


def fit_expert(scores: np.ndarray, support: str = "real", alpha: float = DEFAULT_ALPHA,
               threshold_method: str = DEFAULT_THRESHOLD_METHOD) -> ExpertCalibration:
    """Fit the KDE (mixture, for non-negative scores) to normal-data scores: mean, std and threshold.

    Args:
        scores: Scores on normal data (NaN entries are ignored).
        support: ``"real"``, ``"positive"`` or ``"nonnegative"`` (see the module docstring).
        alpha: Confidence level; the threshold is the alpha-quantile of the fitted distribution.
        threshold_method: ``"empirical"`` (default) or ``"kde"`` (the paper's; see the module docstring).

    Raises:
        XenError: With fewer than two distinct finite (positive) scores, or a bad argument.
    """
    if support not in SUPPORTS:
        raise XenError(f"support must be one of {', '.join(SUPPORTS)}, got {support!r}")
    if not 0 < alpha < 1:
        raise XenError(f"alpha must be in (0, 1), got {alpha}")
    if threshold_method not in THRESHOLD_METHODS:
        raise XenError(f"threshold method must be one of {', '.join(THRESHOLD_METHODS)}, got {threshold_method!r}")
    empirical = threshold_method == "empirical"
    s = np.asarray(scores, dtype=float)
    s = s[np.isfinite(s)]
    if support == "real":
        if len(np.unique(s)) < 2:
            raise XenError(f"cannot fit a KDE to {len(s)} score(s) with fewer than 2 distinct values")
        grid, p, h = _kde_on_grid(s, reflect=False)
        cdf = integrate.cumulative_trapezoid(p, grid, initial=0.0)
        m1 = float(integrate.trapezoid(grid * p, grid))
        m2 = float(integrate.trapezoid(grid**2 * p, grid))
        threshold = float(np.quantile(s, alpha) if empirical else np.interp(alpha, cdf, grid))
        p0 = None
    else:
        pos = s[s > 0]
        if len(np.unique(pos)) < 2:
            raise XenError(f"cannot calibrate a non-negative score with {len(np.unique(pos))} distinct value(s) "
                           f"above 0 among {len(s)} (no objects ever seen?)")
        p0 = float(1.0 - len(pos) / len(s))  # point mass at 0: scores <= 0
        if support == "positive":  # transformation trick: KDE of log s
            grid, p, h = _kde_on_grid(np.log(pos), reflect=False)
            values = np.exp(grid)
        else:  # KDE reflected at 0
            grid, p, h = _kde_on_grid(pos, reflect=True)
            values = grid
        cdf = integrate.cumulative_trapezoid(p, grid, initial=0.0)
        m1 = (1 - p0) * float(integrate.trapezoid(values * p, grid))
        m2 = (1 - p0) * float(integrate.trapezoid(values**2 * p, grid))
        if alpha <= p0:
            threshold = 0.0
        elif empirical:  # the mixture with F_+ the empirical distribution of the positive scores
            threshold = float(np.quantile(pos, (alpha - p0) / (1 - p0)))
        else:
            q = float(np.interp((alpha - p0) / (1 - p0), cdf, grid))
            threshold = math.exp(q) if support == "positive" else q
    std = math.sqrt(max(m2 - m1**2, 0.0))
    if not std > 0:
        raise XenError("calibration gave a zero standard deviation")
    return ExpertCalibration(float(m1), std, float(threshold), support, float(alpha), int(len(s)), h, p0,
                             threshold_method)


@dataclass
class Calibration:
    """The calibration of every expert in use, as stored in ``calibration.json``.

    JSON form::

        {"alpha": 0.95, "model_rate_hz": 10.0,
         "lowpass": {"columns": ["int", "beh"], "order": 2, "cutoff_hz": 0.2, "start": "zero"},
         "columns": {"ffp": {"mean": .., "std": .., "threshold": .., "support": "real"}, ...}}

    ``columns`` holds the calibration of each score column. ``lowpass_columns`` (``lowpass.columns`` in JSON)
    are the columns that were low-passed per clip before the fit (the registry's ``ExpertSpec.lowpass`` of the
    columns calibrated), so that the fitted smoothed score can be rebuilt from raw scores
    (:func:`fitted_smoothed`) without the registry. Files written with the older key names load through
    :func:`xen_core.config.current_keys`.
    """

    columns: dict[str, ExpertCalibration] = field(default_factory=dict)
    alpha: float = DEFAULT_ALPHA
    model_rate_hz: float = MODEL_RATE_HZ
    lowpass_order: int = 2
    cutoff_hz: float = LOWPASS_CUTOFF_HZ
    lowpass_start: str = "zero"
    lowpass_columns: tuple[str, ...] = ()
    novelty_columns: tuple[str, ...] = ()
    novelty_window_s: float = WINDOW_S
    novelty_gap_s: float = GAP_S
    novelty_min_history_s: float = MIN_HISTORY_S

    def __post_init__(self) -> None:
        if self.lowpass_start not in LOWPASS_STARTS:
            raise XenError(f"lowpass start must be one of {','.join(LOWPASS_STARTS)}, got {self.lowpass_start!r}")
        self.lowpass_columns = tuple(self.lowpass_columns)
        self.novelty_columns = tuple(self.novelty_columns)
        if self.novelty_columns:
            self.novelty()  # a bad window fails here, not at the first score

    @property
    def novelty_settings(self) -> tuple[float, float, float]:
        """``(window_s, gap_s, min_history_s)`` of the temporal novelty (:mod:`xen_core.scores.novelty`)."""
        return (self.novelty_window_s, self.novelty_gap_s, self.novelty_min_history_s)

    def novelty(self):
        """A fresh :class:`~xen_core.scores.novelty.RunningMedianNovelty` with these settings at ``model_rate_hz``."""
        return RunningMedianNovelty.from_seconds(self.model_rate_hz, *self.novelty_settings)

    def __getitem__(self, name: str) -> ExpertCalibration:
        try:
            return self.columns[name]
        except KeyError:
            raise XenError(f"calibration has no expert {name!r}; it has {','.join(self.columns) or 'none'}") from None

    def ensemble_threshold(self, names: list[str] | tuple[str, ...]) -> float:
        """Sec. 5.2: :math:`\\tau = \\frac1n\\sum \\bar\\tau^{exp}` over the columns in use."""
        return float(np.mean([self[n].normalized_threshold for n in names]))

    def merged(self, other: "Calibration") -> "Calibration":
        """A calibration holding both sets of columns (``other`` wins on a clash).

        The rates must agree. The low-pass settings must agree only where both sides hold low-passed columns
        (``lowpass_columns`` they have an entry for): a calibration without any (the scene expert's, a
        baseline's) says nothing about the filter, so it merges with any, and the merged settings are those of
        the side(s) that have them.

        Raises:
            XenError: On different rates, or different low-pass settings of two low-passed sides.
        """
        lp_self, lp_other = self._lowpassed(), other._lowpassed()
        attrs = ("model_rate_hz",) + (
            ("lowpass_order", "cutoff_hz", "lowpass_start") if lp_self and lp_other else ()) + (
            ("novelty_settings",) if self.novelty_columns and other.novelty_columns else ())
        for attr in attrs:
            if self.columns and other.columns and getattr(self, attr) != getattr(other, attr):
                raise XenError(f"cannot merge calibrations with different {attr}: "
                               f"{getattr(self, attr)} vs {getattr(other, attr)}")
        side = other if other.columns else self
        lp = other if lp_other or (not lp_self and other.columns) else self
        nov = other if other.novelty_columns else self
        return Calibration({**self.columns, **other.columns}, side.alpha, side.model_rate_hz,
                           lp.lowpass_order, lp.cutoff_hz, lp.lowpass_start,
                           tuple(dict.fromkeys((*self.lowpass_columns, *other.lowpass_columns))),
                           tuple(dict.fromkeys((*self.novelty_columns, *other.novelty_columns))),
                           *nov.novelty_settings)

    def _lowpassed(self) -> tuple[str, ...]:
        """The low-passed columns this calibration holds (a list naming columns it has no entry for says
        nothing about the filter)."""
        return tuple(c for c in self.lowpass_columns if c in self.columns)

    def to_dict(self) -> dict:
        d = {
            "alpha": self.alpha,
            "model_rate_hz": self.model_rate_hz,
            "lowpass": {"columns": list(self.lowpass_columns), "order": self.lowpass_order,
                        "cutoff_hz": self.cutoff_hz,
                        "start": self.lowpass_start},
        }
        if self.novelty_columns:
            d["novelty"] = {"columns": list(self.novelty_columns), "window_s": self.novelty_window_s,
                            "gap_s": self.novelty_gap_s, "min_history_s": self.novelty_min_history_s}
        d["columns"] = {k: v.to_dict() for k, v in self.columns.items()}
        return d

    @classmethod
    def from_dict(cls, d: Mapping, where: str = "calibration", known: Iterable[str] | None = None) -> "Calibration":
        """The calibration of :meth:`to_dict` output (or of an older file: its keys read by
        :func:`~xen_core.config.current_keys`).

        Args:
            d: The JSON object.
            where: Its origin, for the error messages.
            known: Score columns a calibration may hold (the registry's, from the caller); None: any.

        Raises:
            XenError: On a malformed object or a column not in ``known``.
        """
        d = current_keys(d, "calibration") if isinstance(d, Mapping) else d
        if not isinstance(d, Mapping) or not isinstance(d.get("columns"), Mapping):
            raise XenError(f"{where}: not a xen calibration (no 'columns' object)")
        if known is not None:
            known = list(known)
            unknown = [k for k in d["columns"] if k not in known]
            if unknown:
                raise XenError(f"{where}: unknown score(s) {','.join(unknown)}; expected any of {','.join(known)}")
        lp = current_keys(d.get("lowpass", {}), "calibration.lowpass")
        nv = current_keys(d.get("novelty", {}), "calibration.novelty")
        return cls({k: ExpertCalibration.from_dict(v, f"{where}: expert {k}") for k, v in d["columns"].items()},
                   float(d.get("alpha", DEFAULT_ALPHA)), float(d.get("model_rate_hz", MODEL_RATE_HZ)),
                   int(lp.get("order", 2)), float(lp.get("cutoff_hz", LOWPASS_CUTOFF_HZ)), str(lp.get("start", "zero")),
                   tuple(str(c) for c in lp.get("columns", ())), tuple(str(c) for c in nv.get("columns", ())),
                   float(nv.get("window_s", WINDOW_S)), float(nv.get("gap_s", GAP_S)),
                   float(nv.get("min_history_s", MIN_HISTORY_S)))

    def save(self, path: str | Path) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    @classmethod
    def load(cls, path: str | Path, known: Iterable[str] | None = None) -> "Calibration":
        """The calibration JSON at ``path`` (``known`` as :meth:`from_dict`)."""
        path = Path(path)
        if not path.is_file():
            raise XenError(f"{path}: no such calibration file")
        try:
            d = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise XenError(f"{path}: not valid JSON ({e})") from None
        return cls.from_dict(d, str(path), known)


def merged_calibration(calibrations: Iterable[Calibration]) -> Calibration:
    """The calibrations merged in their order (:meth:`Calibration.merged`: a later one wins on a clash)."""
    cal = Calibration()
    for c in calibrations:
        cal = cal.merged(c)
    return cal


def calibrate_clips(
    clips: Mapping[str, "ClipScores"],
    alpha: float = DEFAULT_ALPHA,
    model_rate_hz: float = MODEL_RATE_HZ,
    support: Mapping[str, str] | None = None,
    columns: list[str] | None = None,
    cutoff_hz: float = LOWPASS_CUTOFF_HZ,
    order: int = 2,
    start: str = "zero",
    threshold_method: str = DEFAULT_THRESHOLD_METHOD,
    lowpass: Iterable[str] = (),
    novelty: Iterable[str] = (),
    novelty_settings: tuple[float, float, float] = (WINDOW_S, GAP_S, MIN_HISTORY_S),
) -> Calibration:
    """Calibrate every score column of normal-data clips.

    The ``lowpass`` columns (``int`` and ``beh``: the registry's ``ExpertSpec.lowpass``, passed by the caller)
    are low-passed per clip first (:func:`xen_core.scores.lowpass.smooth_clip`), so the fit sees exactly what
    the fusion normalises.

    Args:
        clips: ``{clip: ClipScores}`` of normal data (e.g. from ``read_scores_csv``).
        alpha: Confidence level of the thresholds.
        model_rate_hz: Score rate in Hz (the model rate), for the low-pass.
        support: ``{column: KDE support}`` of every column to calibrate (the registry's
            ``xen_core.experts.DEFAULT_SUPPORT``, with any override).
        columns: Columns to calibrate (default: every column present, in first-seen order).
        cutoff_hz, order: The low-pass of int/beh (0.2 Hz, order 2 in the paper).
        start: Low-pass initial state, ``zero`` (paper) or ``steady``; stored in the calibration so that the
            fusion runs the same filter.
        threshold_method: ``empirical`` (default) or ``kde`` (see the module docstring).
        lowpass: Columns low-passed before the fit (recorded as the calibration's ``lowpass_columns``).
        novelty: Columns fitted (and then normalised) as their temporal novelty, after any low-pass
            (:mod:`xen_core.scores.novelty`; recorded as ``novelty_columns``).
        novelty_settings: Its ``(window_s, gap_s, min_history_s)``.

    Raises:
        XenError: A column without a score or without a known support.
    """
    support = dict(support or {})
    names = list(columns) if columns else list(dict.fromkeys(k for c in clips.values() for k in c.columns))
    lowpass = tuple(c for c in dict.fromkeys(lowpass) if c in names)
    novelty = tuple(c for c in dict.fromkeys(novelty) if c in names)
    cal = Calibration(alpha=alpha, model_rate_hz=model_rate_hz, lowpass_order=order, cutoff_hz=cutoff_hz,
                      lowpass_start=start, lowpass_columns=lowpass, novelty_columns=novelty,
                      novelty_window_s=novelty_settings[0], novelty_gap_s=novelty_settings[1],
                      novelty_min_history_s=novelty_settings[2])
    for name in names:
        if name not in support:
            raise XenError(f"score column {name!r} has no KDE support (one of {', '.join(SUPPORTS)}); give one, "
                           f"e.g. xen calibrate --support {name}=real")
        values = fitted_smoothed(clips, name, cal)
        if len(values) == 0:
            raise XenError(f"expert {name!r} has no score to calibrate on")
        try:
            cal.columns[name] = fit_expert(values, support[name], alpha, threshold_method)
        except XenError as e:
            raise XenError(f"expert {name!r}: {e}") from None
    return cal


def fitted_smoothed(clips: Mapping[str, "ClipScores"], column: str, cal: Calibration) -> np.ndarray:
    """The pooled smoothed score a calibration of ``column`` is fitted on (:func:`clip_smoothed` per clip), NaN
    dropped."""
    pooled = [clip_smoothed(c.columns[column], column, cal) for c in clips.values() if column in c.columns]
    v = np.concatenate(pooled) if pooled else np.array([])
    return v[np.isfinite(v)]


def clip_smoothed(raw: Iterable[float], column: str, cal: Calibration) -> np.ndarray:
    """One clip's raw ``column`` as the calibration describes it: low-passed when ``column`` is one of
    ``cal.lowpass_columns`` (with its filter), then its temporal novelty when one of ``cal.novelty_columns``
    (not frozen: what it is fitted on)."""
    v = np.asarray(list(raw) if not isinstance(raw, np.ndarray) else raw, dtype=float)
    if column in cal.lowpass_columns:
        v = smooth_clip(v, cal.model_rate_hz, cal.cutoff_hz, cal.lowpass_order, cal.lowpass_start)
    if column in cal.novelty_columns:
        v = novelty_clip(v, cal.model_rate_hz, *cal.novelty_settings)
    return v


def fraction_above(clips: Mapping[str, "ClipScores"], cal: Calibration) -> dict[str, float]:
    """``{column: fraction of the fitted smoothed score above its threshold}`` for every column of ``cal``."""
    out = {}
    for col, ec in cal.columns.items():
        v = fitted_smoothed(clips, col, cal)
        out[col] = float(np.mean(v > ec.threshold)) if len(v) else float("nan")
    return out
