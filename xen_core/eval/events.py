r"""Event metrics of an alarm, and the trivial references every report carries (Sec. 6, realistic protocol).

Frame AUC pooled over clips that all end in their anomaly (DAD: frames 90-100 of 100) rewards any score
that rises with the time since the clip start. A planner gates on the *alarm*, per clip, so these are the
numbers that count:

* **detected**: a crash clip (one with a labelled anomaly) with the alarm on at some labelled frame;
* **time to alarm**: from the anomaly start to the first alarm at or after it, in seconds (detected clips);
* **normal clips with any alarm**: clips without a labelled anomaly where the alarm was ever on;
* **false alarms per hour**: alarm onsets (off-to-on switches, an alarm on at the first frame counts as one)
  in normal clips, per hour of those clips;
* **clip AUC**: crash clips against normal clips, each scored by its maximum over the last second
  (``clip_window_s``). A clock scores every clip alike there (0.5), so it cannot be faked by a ramp.

The alarm of a row is ``score > τ`` (the fusion's default ``alarm_mode: threshold``), τ being the row's
calibrated threshold. :func:`detection_curve` sweeps τ: detection rate against false alarms per hour,
what a planner team tunes.

References (:data:`REFERENCES`), as columns beside the methods:

* ``time``: the time since the clip start in seconds (:func:`time_since_start`), the ramp that wins frame
  AUC on clips that end in their anomaly;
* ``cv_box``: the constant-velocity box reference, :class:`ConstantVelocityScorer`: each track's box
  predicted from its last two boxes, the error in units of the box height, the maximum over tracks.

A reference has no calibration; its τ is the upper α-quantile of its own values on the evaluated set's
normal clips (``reference_threshold``), an operating point that favours the reference.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from xen_core.errors import XenError
from xen_core.eval.metrics import roc_auc
from xen_core.inputs.frame import Frame
from xen_core.scores.io import ClipLabels, ClipScores

#: Reference columns (see the module docstring).
REFERENCES = ("time", "cv_box")


class ConstantVelocityScorer:
    r"""The constant-velocity box reference, streaming (``reset()`` / ``update(frame)``).

    At step :math:`t`, a track seen at :math:`t-1` and :math:`t-2` is predicted as
    :math:`\hat X_t = 2X_{t-1} - X_{t-2}` (``[cx, cy, w, h]``, normalised); its error is
    :math:`\lVert \hat X_t - X_t \rVert_1 / (4 h_t)`. The score is the maximum error over the tracks
    (None before the third frame, 0 with no such track).
    """

    expert = "cv_box"

    def __init__(self) -> None:
        from xen_core.scores.calibration import Calibration

        self.calibration = Calibration()  # a reference has none (see reference_threshold)
        self.reset()

    @classmethod
    def from_checkpoint(cls, path: str | None = None) -> "ConstantVelocityScorer":
        """The reference has no weights: ``path`` must be None."""
        if path:
            raise XenError(f"the constant-velocity reference takes no checkpoint, got {path!r}")
        return cls()

    def reset(self) -> None:
        self.step = 0
        self.hist: dict[int, list[tuple[int, np.ndarray]]] = {}

    def update(self, frame: Frame) -> dict[str, float | None]:
        t = self.step
        self.step += 1
        errs = []
        boxes = frame.boxes or {}
        for tid, b in boxes.items():
            x = np.asarray(b, dtype=float)
            if x.shape != (4,) or not np.all(np.isfinite(x)) or x[3] <= 0:
                continue
            h = self.hist.setdefault(int(tid), [])
            if len(h) == 2 and h[0][0] == t - 2 and h[1][0] == t - 1:
                pred = 2 * h[1][1] - h[0][1]
                errs.append(float(np.abs(pred - x).sum() / (4 * x[3])))
            h.append((t, x))
            del h[:-2]
        for tid in [k for k, h in self.hist.items() if h[-1][0] < t - 1]:
            del self.hist[tid]
        if t < 2:
            return {"cv_box": None}
        return {"cv_box": max(errs) if errs else 0.0}


def time_since_start(clip: ClipScores, fps: float) -> np.ndarray:
    """The ``time`` reference: seconds since the clip's first scored frame."""
    f = np.asarray(clip.frames, dtype=float)
    return (f - f[0]) / float(fps) if len(f) else f


def reference_threshold(scores: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], column: str,
                        alpha: float = 0.95) -> float:
    """τ of a reference: the upper ``alpha``-quantile of its values on the normal clips (NaN: none)."""
    vals = [np.asarray(s.columns[column], float) for c, s in scores.items()
            if c in labels and not labels[c].labels.any()]
    v = np.concatenate(vals) if vals else np.array([])
    v = v[np.isfinite(v)]
    return float(np.quantile(v, alpha)) if len(v) else float("nan")


@dataclass
class ClipEvent:
    """One clip's alarm events."""

    clip: str
    crash: bool
    detected: bool
    time_to_alarm: float | None
    onsets: int
    duration_s: float
    clip_score: float


def _frame_labels(frames: np.ndarray, labels: ClipLabels) -> np.ndarray:
    """The label (bool) of each of ``frames``; a frame without a label is normal."""
    pos = {int(fr): i for i, fr in enumerate(labels.frames)}
    return np.array([labels.labels[pos[int(fr)]] if int(fr) in pos else 0 for fr in frames], dtype=bool)


def alarm_onsets(alarm: np.ndarray) -> int:
    """Alarm onsets of one clip: off-to-on switches, an alarm on at the first frame counting as one."""
    a = np.asarray(alarm, bool)
    return int(a[0]) + int((a[1:] & ~a[:-1]).sum()) if len(a) else 0


def clip_events(clip: str, scores: np.ndarray, frames: np.ndarray, labels: ClipLabels, threshold: float,
                fps: float, clip_window_s: float = 1.0) -> ClipEvent:
    """The events of one clip at ``threshold`` (alarm = score > threshold; NaN = no alarm)."""
    s = np.asarray(scores, dtype=float)
    f = np.asarray(frames, dtype=np.int64)
    lab = _frame_labels(f, labels)
    alarm = np.where(np.isfinite(s), s, -np.inf) > threshold
    crash = bool(labels.labels.any())
    detected, tta = False, None
    if crash:
        start = int(labels.frames[labels.labels == 1].min())
        detected = bool((alarm & lab).any())
        after = np.flatnonzero(alarm & (f >= start))
        if detected and len(after):
            tta = float((f[after[0]] - start) / fps)
    duration = float((f[-1] - f[0] + 1) / fps) if len(f) else 0.0
    last = f >= (f[-1] - clip_window_s * fps + 1e-9) if len(f) else np.zeros(0, bool)
    window = s[last & np.isfinite(s)]
    return ClipEvent(clip, crash, detected, tta, alarm_onsets(alarm), duration,
                     float(window.max()) if len(window) else float("nan"))


def event_metrics(scores: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], column: str,
                  threshold: float, fps: Mapping[str, float] | float, clip_window_s: float = 1.0) -> dict:
    """Detection, time to alarm, false alarms and clip AUC of one row (see the module docstring).

    Args:
        scores: ``{clip: ClipScores}`` holding ``column`` (frames = source frame numbers).
        labels: ``{clip: ClipLabels}``.
        column: Score column.
        threshold: τ (alarm = score > τ).
        fps: Source frame rate per clip (or one for all), to turn frame numbers into seconds.
        clip_window_s: The clip score is the maximum over this last part of the clip.
    """
    evs = []
    for c, sc in scores.items():
        if c not in labels:
            raise XenError(f"clip {c!r} has no labels")
        r = fps[c] if isinstance(fps, Mapping) else fps
        evs.append(clip_events(c, sc.columns[column], sc.frames, labels[c], threshold, float(r), clip_window_s))
    crashes = [e for e in evs if e.crash]
    normals = [e for e in evs if not e.crash]
    hours = sum(e.duration_s for e in normals) / 3600.0
    onsets = sum(e.onsets for e in normals)
    ttas = [e.time_to_alarm for e in crashes if e.time_to_alarm is not None]
    cs = np.array([e.clip_score for e in crashes + normals])
    y = np.array([1] * len(crashes) + [0] * len(normals))
    ok = np.isfinite(cs)
    return {
        "threshold": float(threshold),
        "n_crash": len(crashes), "n_normal": len(normals),
        "crashes_detected": sum(e.detected for e in crashes),
        "detected_clips": [e.clip for e in crashes if e.detected],
        "time_to_alarm_s": {"median": float(np.median(ttas)) if ttas else None,
                            "values": dict((e.clip, e.time_to_alarm) for e in crashes if e.detected)},
        "normal_clips_alarmed": sum(e.onsets > 0 for e in normals),
        "alarmed_normal_clips": [e.clip for e in normals if e.onsets > 0],
        "normal_hours": hours,
        "false_alarms": onsets,
        "false_alarms_per_hour": onsets / hours if hours > 0 else None,
        "clip_auc": roc_auc(y[ok], cs[ok]) if crashes and normals else float("nan"),
        "clip_window_s": clip_window_s,
    }


def detection_curve(scores: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], column: str,
                    fps: Mapping[str, float] | float, n: int = 200) -> dict[str, list[float]]:
    """Detection rate of the crash clips against false alarms per hour of the normal clips as τ moves.

    τ runs over ``n`` quantiles of the row's scores, below its minimum (alarm everywhere) and above its
    maximum (no alarm at all). At every τ the numbers are those of :func:`event_metrics` (a test checks it),
    computed for all τ at once: a crash clip is detected while the peak of its labelled frames is above τ,
    and a normal clip's alarm onsets are counted on the ``frames x τ`` alarm matrix.
    """
    out: dict[str, list[float]] = {"threshold": [], "detection_rate": [], "false_alarms_per_hour": []}
    allv = np.concatenate([np.asarray(s.columns[column], float) for s in scores.values()])
    allv = allv[np.isfinite(allv)]
    if not len(allv):
        return out
    taus = np.unique(np.r_[allv.min() - 1e-9, np.quantile(allv, np.linspace(0, 1, n)), allv.max() + 1e-9])
    detected = np.zeros(len(taus))
    onsets = np.zeros(len(taus))
    n_crash, seconds = 0, 0.0
    for c, sc in scores.items():
        if c not in labels:
            raise XenError(f"clip {c!r} has no labels")
        s = np.asarray(sc.columns[column], dtype=float)
        s = np.where(np.isfinite(s), s, -np.inf)
        f = np.asarray(sc.frames, dtype=np.int64)
        if labels[c].labels.any():
            n_crash += 1
            lab = _frame_labels(f, labels[c])
            if lab.any():
                detected += s[lab].max() > taus
        else:
            r = fps[c] if isinstance(fps, Mapping) else fps
            seconds += float((f[-1] - f[0] + 1) / float(r)) if len(f) else 0.0
            if len(s):
                a = s[:, None] > taus[None, :]
                onsets += a[0] + (a[1:] & ~a[:-1]).sum(axis=0)
    if not n_crash or not seconds:
        return out
    out["threshold"] = [float(x) for x in taus]
    out["detection_rate"] = [float(x) for x in detected / n_crash]
    out["false_alarms_per_hour"] = [float(x) for x in onsets / (seconds / 3600.0)]
    return out


def plot_detection_curves(path: Path, curves: Mapping[str, dict], points: Mapping[str, tuple[float, float]],
                          title: str = "detection vs false alarms") -> None:
    """One PNG: a curve per row (false alarms per hour on x, detection rate on y), the operating points marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.5), dpi=100)
    for name, c in curves.items():
        if not c["threshold"]:
            continue
        ls = ":" if name in REFERENCES else "-"
        # thresholds ascend, so false alarms descend: plot from the strictest τ to the loosest
        line, = ax.step(c["false_alarms_per_hour"][::-1], c["detection_rate"][::-1], where="post", ls=ls, lw=1.6,
                        label=name)
        if name in points:
            ax.plot(*points[name], "o", color=line.get_color(), ms=7)
    ax.set_xscale("symlog", linthresh=10)
    ax.set_xlabel("false alarms per hour of normal driving (normal clips)")
    ax.set_ylabel("crash clips detected during the anomaly")
    ax.set_ylim(-0.03, 1.03)
    ax.set_title(title + " (dots: shipped operating point)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)


def beats(method: dict, refs: Sequence[dict], key: str) -> bool | None:
    """Whether ``method[key]`` is above every reference's (None if a value is missing)."""
    v = method.get(key)
    rv = [r.get(key) for r in refs]
    if v is None or any(x is None for x in rv) or not np.isfinite(v) or any(not np.isfinite(x) for x in rv):
        return None
    return bool(all(v > x for x in rv))
