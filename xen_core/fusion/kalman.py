r"""Kalman-filter fusion of the expert scores (Sec. 5.2).

Each normalised expert score :math:`\bar s^{exp}_t` is a noisy observation
of a latent state :math:`x^{exp}_t`, the true likelihood of that anomaly type.
The final anomaly score :math:`s_t` is one more state, the equal-weight sum
of the others, eq. (system-dynamics):

.. math::
    \mathbf x_{t+1} = A \mathbf x_t + \mathbf w_t, \qquad
    \mathbf y_t = H \mathbf x_t + \mathbf v_t,

with :math:`\mathbf x = [x^{ffp}, x^{str}, x^{int}, x^{beh}, s]^\top`,

.. math::
    A = \begin{bmatrix} I_n & 0 \\ \tfrac1n \mathbf 1^\top & 0 \end{bmatrix}, \quad
    H = \begin{bmatrix} I_n & 0 \end{bmatrix},

:math:`Q = P_{1|1} = 0.1 I`, :math:`R = I` (the scores are normalised). For a
subset of :math:`n` experts (Xen-S: ffp+str, Xen-SI: +int, Xen-SIB: all) the
same design holds with weights :math:`1/n`. The filter itself is
``filterpy.kalman.KalmanFilter`` (predict: :math:`x \leftarrow Fx`,
:math:`P \leftarrow FPF^\top + Q`; update with gain
:math:`K = PH^\top(HPH^\top + R)^{-1}`).

Initialisation, eq. (kf-initialization):
:math:`\hat{\mathbf x}_1 = [\bar s_1^{ffp}, \dots, s_1]`, :math:`s_1 = \frac1n\sum \bar s_1^{exp}`.

Start modes (Sec. 6.1):

* ``all`` (Table 2 default): the initialisation is applied at every frame up
  to and including the first frame at which every expert has a score;
  predict + update start at the next frame.
* ``immediate`` (the starred variants): initialise at frame 1, then predict
  + update from frame 2.

An expert that is not ready yet (no score since the clip start) is **not observed**: its row of :math:`H`
is dropped, and its state keeps the prior of a normalised score on normal data, 0. (Deviation from the
paper, which "assigns a score assuming that the frame is normal": an observed 0, or for a raw score at
its point mass, a strongly negative one, which biases the start of every clip low; docs/fusion.md.) A score
missing later in the stream (a dropped message, no object to score) is skipped the same way. During the
``all`` initialisation phase a missing component keeps its previous state value (0 before its first score).

The pipeline :class:`XenFusion` also owns the causal 0.2 Hz Butterworth
low-pass of ``int`` and ``beh`` and the normalisation (one
:class:`~xen_core.scores.normalizer.ScoreNormalizer` per expert), so that the
fusion node and ``xen fuse`` run the same code on raw expert scores.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np
from filterpy.kalman import KalmanFilter

from xen_core.experts import ALARM_COLUMNS, FUSED_COLUMNS, LOWPASS_COLUMNS, fused_experts
from xen_core.scores.calibration import Calibration
from xen_core.errors import XenError
from xen_core.scores.normalizer import ScoreNormalizer

if TYPE_CHECKING:
    from xen_core.scores.io import ClipScores

START_MODES = ("all", "immediate")
#: The paper's ensembles (Sec. 6.1): Xen-S, Xen-SI, Xen-SIB, each adding the next expert of the registry
#: (named by its initial) to the one before: ``{"S": ("ffp", "str"), "SI": (.., "int"), "SIB": (.., "beh")}``.
VARIANTS: dict[str, tuple[str, ...]] = {
    "".join(s.name[0].upper() for s in fused_experts()[:k]): tuple(c for s in fused_experts()[:k] for c in s.columns)
    for k in range(1, len(fused_experts()) + 1)}


def parse_columns(text: str | Sequence[str]) -> tuple[str, ...]:
    """Parse ``"ffp,str"`` or a variant name (``S``, ``SI``, ``SIB``) into fused score columns in state order."""
    if isinstance(text, str):
        if text.upper() in VARIANTS:
            return VARIANTS[text.upper()]
        names = [t.strip() for t in text.split(",") if t.strip()]
    else:
        names = list(text)
    bad = [n for n in names if n not in FUSED_COLUMNS]
    if bad or not names:
        raise XenError(f"unknown score column(s) {','.join(bad) or '(none)'}; choose from {','.join(FUSED_COLUMNS)} "
                       f"or a variant {','.join(VARIANTS)}")
    if len(set(names)) != len(names):
        raise XenError(f"score column listed twice in {','.join(names)}")
    return tuple(e for e in FUSED_COLUMNS if e in names)


class KalmanFusion:
    """The 5-state (n+1 for n score columns) Kalman filter of Sec. 5.2 on normalised scores.

    Args:
        columns: Score columns in state order.
        start: ``"all"`` or ``"immediate"`` (see the module docstring).
        q: Process noise variance (Q = q I), 0.1 in the paper.
        r: Observation noise variance (R = r I), 1 in the paper.
        p0: Initial covariance (P(1|1) = p0 I), 0.1 in the paper.
    """

    def __init__(self, columns: Sequence[str] = FUSED_COLUMNS, start: str = "immediate",
                 q: float = 0.1, r: float = 1.0, p0: float = 0.1) -> None:
        if start not in START_MODES:
            raise XenError(f"start mode must be one of {','.join(START_MODES)}, got {start!r}")
        self.columns = tuple(columns)
        self.start = start
        n = self.n = len(self.columns)
        self.q, self.r, self.p0 = q, r, p0
        A = np.eye(n + 1)
        A[n, n] = 0.0
        A[n, :n] = 1.0 / n  # eq. (system-dynamics): s_{t+1} = (1/n) sum x^exp_t
        self.A = A
        self.H = np.hstack([np.eye(n), np.zeros((n, 1))])
        self.kf = KalmanFilter(dim_x=n + 1, dim_z=n)
        self.reset()

    def reset(self) -> None:
        """Start a new clip: no state, no expert seen yet."""
        n = self.n
        self.kf.F = self.A.copy()
        self.kf.H = self.H.copy()
        self.kf.Q = self.q * np.eye(n + 1)
        self.kf.R = self.r * np.eye(n)
        self.kf.P = self.p0 * np.eye(n + 1)
        self.kf.x = np.zeros((n + 1, 1))
        self.seen = np.zeros(n, dtype=bool)
        self.initialised = False
        self.filtering = False

    def _initialise(self, z: np.ndarray, present: np.ndarray) -> None:
        """eq. (kf-initialization), keeping the previous value of a missing component."""
        x = self.kf.x[:self.n, 0].copy()
        x[present] = z[present]
        self.kf.x = np.append(x, x.mean()).reshape(-1, 1)
        self.kf.P = self.p0 * np.eye(self.n + 1)
        self.initialised = True

    def update(self, z: Sequence[float | None] | np.ndarray) -> np.ndarray:
        """Fuse one frame of normalised scores (None / NaN = no score) and return the state.

        Returns:
            The state estimate ``[x^exp..., s]`` after this frame (a copy).
        """
        z = np.array([np.nan if v is None else float(v) for v in z], dtype=float)
        if z.shape != (self.n,):
            raise XenError(f"expected {self.n} scores ({','.join(self.columns)}), got {len(z)}")
        present = np.isfinite(z)
        self.seen |= present
        # Not ready yet, or missing: not observed (its state keeps the prior 0 / its last estimate).
        if not self.filtering:
            if not present.any() and not self.initialised:
                return self.state  # nothing to start from yet: the prior, all zeros
            self._initialise(z, present)
            # immediate: filter from the next frame; all: from the frame after every expert has scored.
            self.filtering = self.start == "immediate" or bool(self.seen.all())
            return self.state
        self.kf.predict()
        if present.any():
            idx = np.flatnonzero(present)
            self.kf.update(z[idx].reshape(-1, 1), R=self.r * np.eye(len(idx)), H=self.H[idx])
        return self.state

    @property
    def state(self) -> np.ndarray:
        return self.kf.x[:, 0].copy()


@dataclass
class FusionStep:
    """One frame of fused output.

    Attributes:
        score: The final anomaly score :math:`s_t` (last Kalman state).
        threshold: The ensemble threshold :math:`\\tau`.
        alarm: ``score > threshold`` (the paper's rule).
        states: ``{column: x^exp_t}``.
        normalized: ``{column: normalised observation or None}`` as fed to the filter
            (after the low-pass for int/beh; None when the score was missing or not ready).
        contributed: Columns whose score arrived this frame.
    """

    score: float
    threshold: float
    alarm: bool
    states: dict[str, float]
    normalized: dict[str, float | None]
    contributed: tuple[str, ...]


class XenFusion:
    r"""Raw expert scores in, fused score out: low-pass -> normalise -> Kalman (Sec. 5).

    This is the one fusion pipeline: the ROS fusion node and ``xen fuse`` both
    step it frame by frame on raw expert scores.

    Args:
        calibration: Per-expert mean, std and threshold (and the low-pass settings).
        columns: Score columns to fuse (default: the shipped alarm's, ``ALARM_COLUMNS``, as the fusion node).
            Each needs a calibration.
        start: ``"immediate"`` (default, the fusion node's: the paper's starred variants) or ``"all"``.
        threshold: The alarm threshold τ of the fused score; None: Sec. 5.2's
            :math:`\tau = \frac1n\sum\bar\tau^{exp}` (:meth:`Calibration.ensemble_threshold`).
    """

    def __init__(self, calibration: Calibration, columns: Sequence[str] = ALARM_COLUMNS, start: str = "immediate",
                 threshold: float | None = None) -> None:
        self.columns = parse_columns(list(columns))
        self.calibration = calibration
        for e in self.columns:
            calibration[e]  # every column in use needs a calibration (XenError otherwise)
        self.normalizers = [ScoreNormalizer(e, calibration, LOWPASS_COLUMNS) for e in self.columns]
        # Sec. 5.2's rule, unless a threshold fitted on the fused score is given (fit_fused_threshold)
        self.threshold = calibration.ensemble_threshold(self.columns) if threshold is None else float(threshold)
        self.kalman = KalmanFusion(self.columns, start)
        self.reset()

    def reset(self) -> None:
        """Start a new clip (zero filter states, Kalman not initialised)."""
        self.kalman.reset()
        for n in self.normalizers:
            n.reset()

    def update(self, raw: Mapping[str, float | None]) -> FusionStep:
        """Fuse one frame of raw scores ``{column: score or None}`` (absent key = None)."""
        z = [n.update(raw.get(e))[1] for e, n in zip(self.columns, self.normalizers)]
        x = self.kalman.update(z)
        score = float(x[-1])
        return FusionStep(score, self.threshold, score > self.threshold,
                          {e: float(x[i]) for i, e in enumerate(self.columns)},
                          dict(zip(self.columns, z)),
                          tuple(e for e, v in zip(self.columns, z) if v is not None))


def fuse_clip(fusion: XenFusion, clip: "ClipScores", normalized: bool = False) -> "ClipScores":
    """Run :class:`XenFusion` over one clip's raw scores, frame by frame, from a reset.

    Args:
        fusion: The pipeline (it is reset first).
        clip: Raw expert scores (NaN = no score).
        normalized: Also return the normalised observations as ``z_<expert>`` columns (for plots).

    Returns:
        A ``ClipScores`` with columns ``score``, ``threshold``, ``alarm`` (0/1)
        and one ``x_<expert>`` state column per expert.
    """
    from xen_core.scores.io import ClipScores

    fusion.reset()
    rows = []
    for i in range(len(clip)):
        raw = {e: float(clip.columns[e][i]) if e in clip.columns else None for e in fusion.columns}
        rows.append(fusion.update(raw))
    cols = {
        "score": np.array([r.score for r in rows]),
        "threshold": np.array([r.threshold for r in rows]),
        "alarm": np.array([int(r.alarm) for r in rows]),
    }
    for e in fusion.columns:
        cols[f"x_{e}"] = np.array([r.states[e] for r in rows])
    if normalized:
        for e in fusion.columns:
            cols[f"z_{e}"] = np.array([np.nan if r.normalized[e] is None else r.normalized[e] for r in rows])
    return ClipScores(clip.frames.copy(), cols)


def fit_fused_threshold(fusion: XenFusion, clips: Mapping[str, "ClipScores"], alpha: float) -> float:
    r"""τ of the fused score itself: the upper ``alpha``-quantile of its KDE on normal clips (deviation).

    Sec. 5.2 sets :math:`\tau = \frac1n\sum_{exp}\bar\tau^{exp}`: every expert at its own α-quantile at once.
    The fused score averages n roughly independent, Kalman-smoothed states, so on normal driving its spread
    is far below 1σ and that τ sits several of its own standard deviations out: it almost never fires, on
    crashes too (measured: docs/evaluation.md). Fitting τ on the fused score of the normal calibration clips
    (raw expert scores of every expert on the same clips) puts the same fraction ``1 - alpha`` of normal
    frames above it.

    Args:
        fusion: The pipeline whose output is thresholded (calibration, columns, start mode).
        clips: Raw expert scores of normal clips (every expert of ``fusion``).
        alpha: Confidence level.
    """
    from xen_core.scores.calibration import fit_expert

    values = np.concatenate([fuse_clip(fusion, c).columns["score"] for c in clips.values()])
    values = values[np.isfinite(values)]
    if not len(values):
        raise XenError("no fused score to fit a threshold on")
    return float(fit_expert(values, "real", alpha).threshold)
