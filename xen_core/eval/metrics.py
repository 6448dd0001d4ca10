r"""Frame-level AUC and F1 under the realistic and the legacy protocol (Sec. 6.1).

Scores of all clips are concatenated before computing a metric. The legacy
protocol of older papers first min-max normalises each clip's scores to
[0, 1]; the paper shows why this is over-optimistic (it leaks that every clip
holds an anomaly, and it is impossible online), so the default here is the
**realistic** protocol: no per-clip normalisation.

* AUC is the area under the ROC curve, computed as the Mann-Whitney
  statistic :math:`(R_+ - n_+(n_+ + 1)/2) / (n_+ n_-)` with average ranks for
  ties (equal to the trapezoidal ROC area).
* F1 at a threshold uses the alarm rule ``score > threshold``;
  the best F1 scans every distinct score as a cut.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np
from scipy import stats

from xen_core.errors import XenError
from xen_core.scores.io import ClipLabels, ClipScores

PROTOCOLS = ("realistic", "minmax")
#: DoTA category codes (Table 1); "-N" marks the non-ego counterpart.
DOTA_CODES = ("ST", "AH", "LA", "OC", "TC", "VP", "VO", "OO", "UK")


def roc_auc(labels: np.ndarray, scores: np.ndarray) -> float:
    """Area under the ROC curve; NaN when only one class is present."""
    y = np.asarray(labels).astype(bool)
    s = np.asarray(scores, dtype=float)
    n_pos, n_neg = int(y.sum()), int((~y).sum())
    if n_pos == 0 or n_neg == 0:
        return float("nan")
    ranks = stats.rankdata(s)
    return float((ranks[y].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def f1_at(labels: np.ndarray, scores: np.ndarray, threshold: float) -> dict[str, float]:
    """Precision, recall and F1 of the rule ``score > threshold`` (0 where undefined)."""
    y = np.asarray(labels).astype(bool)
    pred = np.asarray(scores, dtype=float) > threshold
    tp = int((pred & y).sum())
    fp = int((pred & ~y).sum())
    fn = int((~pred & y).sum())
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {"f1": f1, "precision": precision, "recall": recall, "threshold": float(threshold)}


def best_f1(labels: np.ndarray, scores: np.ndarray) -> dict[str, float]:
    """The best F1 over all cuts; the threshold returned works with ``score > threshold``."""
    y = np.asarray(labels).astype(bool)
    s = np.asarray(scores, dtype=float)
    if len(s) == 0:
        return {"f1": 0.0, "precision": 0.0, "recall": 0.0, "threshold": float("nan")}
    order = np.argsort(-s, kind="mergesort")
    s_sorted, y_sorted = s[order], y[order]
    tp = np.cumsum(y_sorted)
    fp = np.cumsum(~y_sorted)
    # A cut is only valid after the last of a run of equal scores.
    last = np.r_[s_sorted[1:] != s_sorted[:-1], True]
    tp, fp, cut_scores = tp[last], fp[last], s_sorted[last]
    n_pos = y.sum()
    precision = tp / np.maximum(tp + fp, 1)
    recall = tp / n_pos if n_pos else np.zeros_like(tp, dtype=float)
    f1 = np.where(precision + recall > 0, 2 * precision * recall / np.maximum(precision + recall, 1e-300), 0.0)
    i = int(np.argmax(f1))
    # Threshold halfway to the next lower distinct score, so "score > threshold" selects this cut.
    lower = cut_scores[i + 1] if i + 1 < len(cut_scores) else cut_scores[i] - 1.0
    return {"f1": float(f1[i]), "precision": float(precision[i]), "recall": float(recall[i]),
            "threshold": float((cut_scores[i] + lower) / 2)}


def minmax(scores: np.ndarray) -> np.ndarray:
    """The legacy per-clip min-max normalisation (a constant clip maps to 0)."""
    s = np.asarray(scores, dtype=float)
    lo, hi = s.min(), s.max()
    return np.zeros_like(s) if hi == lo else (s - lo) / (hi - lo)


def is_ego(category: str | None) -> int | None:
    """Ego flag implied by a DoTA code: ``ST`` is ego involved, ``ST-N`` is not."""
    if not category:
        return None
    return 0 if category.upper().endswith("-N") else 1


@dataclass
class Joined:
    """Scores and labels aligned frame by frame, clip by clip."""

    clips: list[str]
    scores: list[np.ndarray]
    labels: list[np.ndarray]
    categories: list[str | None]
    egos: list[int | None]
    n_filled: int


def join(scores: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], column: str,
         fill: float | None = None) -> Joined:
    """Align a score column with the labels.

    Every scored frame must have a label; labelled frames without a score
    (e.g. dropped by resampling to the model rate) are left out. Empty
    score cells (an expert not ready yet) are filled with ``fill``, or the
    lowest score of the column when ``fill`` is None: "assume the frame is
    normal", as the paper does.

    Raises:
        XenError: On a clip or frame without a label, or a missing column.
    """
    clips = list(scores)
    if not clips:
        raise XenError("no scored clip")
    missing = [c for c in clips if c not in labels]
    if missing:
        raise XenError(f"{len(missing)} scored clip(s) have no labels, e.g. {missing[0]!r}")
    out_s, out_l, cats, egos = [], [], [], []
    for c in clips:
        sc = scores[c]
        if column not in sc.columns:
            raise XenError(f"clip {c!r} has no column {column!r}; it has {','.join(sc.columns)}")
        lab = labels[c]
        pos = {int(f): i for i, f in enumerate(lab.frames)}
        idx = [pos.get(int(f), -1) for f in sc.frames]
        if -1 in idx:
            bad = [int(f) for f, i in zip(sc.frames, idx) if i == -1]
            raise XenError(f"clip {c!r}: {len(bad)} scored frame(s) have no label, e.g. frame {bad[0]}")
        out_s.append(np.asarray(sc.columns[column], dtype=float))
        out_l.append(lab.labels[idx])
        cats.append(lab.category)
        egos.append(lab.ego if lab.ego is not None else is_ego(lab.category))
    allv = np.concatenate(out_s)
    nan = ~np.isfinite(allv)
    if nan.all():
        raise XenError(f"column {column!r} has no score at all")
    value = fill if fill is not None else float(np.nanmin(allv))
    out_s = [np.where(np.isfinite(s), s, value) for s in out_s]
    return Joined(clips, out_s, out_l, cats, egos, int(nan.sum()))


def _figures(scores: list[np.ndarray], labels: list[np.ndarray], protocol: str, threshold: float | None) -> dict:
    if protocol == "minmax":
        scores = [minmax(s) for s in scores]
    s, y = np.concatenate(scores), np.concatenate(labels)
    out = {"auc": roc_auc(y, s), "n_frames": int(len(s)), "n_positive": int(y.sum()), "n_clips": len(scores)}
    best = best_f1(y, s)
    if threshold is None:
        out.update(best)
        out["threshold_source"] = "best"
    else:
        out.update(f1_at(y, s, threshold))
    out["best_f1"], out["best_threshold"] = best["f1"], best["threshold"]
    return out


def evaluate(scores: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], column: str = "score",
             protocol: str = "realistic", threshold: float | None = None, fill: float | None = None) -> dict:
    """AUC, F1, precision, recall over all clips concatenated, plus breakdowns.

    Args:
        scores: ``{clip: ClipScores}`` holding ``column``.
        labels: ``{clip: ClipLabels}``.
        column: The score column (``score`` for fused output, or an expert).
        protocol: ``realistic`` (no per-clip normalisation) or ``minmax``.
        threshold: F1 threshold (rule ``score > threshold``); None: the best-F1 cut.
        fill: Value for empty score cells (see :func:`join`).

    Returns:
        A JSON-able dict with ``auc, f1, precision, recall, threshold, best_f1,
        n_frames, ...`` and ``by_category`` / ``by_ego`` when labels carry them.
    """
    if protocol not in PROTOCOLS:
        raise XenError(f"protocol must be one of {','.join(PROTOCOLS)}, got {protocol!r}")
    j = join(scores, labels, column, fill)
    out = {"column": column, "protocol": protocol, **_figures(j.scores, j.labels, protocol, threshold),
           "n_filled": j.n_filled}
    if any(c for c in j.categories):
        out["by_category"] = {}
        for cat in sorted({c for c in j.categories if c}):
            sel = [i for i, c in enumerate(j.categories) if c == cat]
            out["by_category"][cat] = _figures([j.scores[i] for i in sel], [j.labels[i] for i in sel],
                                               protocol, threshold)
    if any(e is not None for e in j.egos):
        out["by_ego"] = {}
        for flag, name in ((1, "ego"), (0, "non_ego")):
            sel = [i for i, e in enumerate(j.egos) if e == flag]
            if sel:
                out["by_ego"][name] = _figures([j.scores[i] for i in sel], [j.labels[i] for i in sel],
                                               protocol, threshold)
    return out
