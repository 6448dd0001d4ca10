"""A picture of what xen sees (ROS-free): the camera image, the boxes coloured by their anomaly contribution,
the score trace with τ, and the alarm state. ``xen_ros.nodes.overlay_node`` publishes it on ``xen/overlay``;
``xen demo --video`` writes the same frames as an MP4.

A box's **contribution** is its own score over its expert's threshold (the calibration's raw α-threshold),
so 1.0 is "as anomalous as the threshold": for the behavior expert the box's prediction-consistency score
(``last_object_scores``, Sec. 4.3), for the interaction expert the mean GRU reconstruction loss of the pairs
it is in (``last_pairs``, Sec. 4.2). With both, a box gets the larger. Colours go from green (0) through
yellow (0.5) to red (1 and above); a box without a contribution (an expert not ready) is grey.
"""
from __future__ import annotations

import math
from collections import defaultdict
from typing import Any, Mapping, Sequence

import numpy as np


def box_contributions(scorer: Any, threshold: float | None) -> dict[int, float]:
    """``{track_id: score / threshold}`` of the scorer's last frame (empty when it exposes none).

    Reads the per-object scores the box experts keep (``last_object_scores``: behavior; ``last_pairs``:
    interaction, ``(i, j, d, loss)`` per pair); scorers without them give ``{}``.
    """
    raw: dict[int, float] = {}
    per = getattr(scorer, "last_object_scores", None)
    if isinstance(per, Mapping) and per:
        raw = {int(k): float(v) for k, v in per.items()}
    else:
        pairs = getattr(scorer, "last_pairs", None)
        if pairs:
            acc: dict[int, list[float]] = defaultdict(list)
            for i, j, _d, loss in pairs:
                acc[int(i)].append(float(loss))
                acc[int(j)].append(float(loss))
            raw = {k: float(np.mean(v)) for k, v in acc.items()}
    if not raw:
        return {}
    scale = float(threshold) if threshold is not None and math.isfinite(threshold) and threshold > 0 else 1.0
    return {k: v / scale for k, v in raw.items() if math.isfinite(v)}


def contribution_color(c: float | None) -> tuple[int, int, int]:
    """RGB of a contribution: grey for None, green 0 -> yellow 0.5 -> red >= 1."""
    if c is None or not math.isfinite(c):
        return (160, 160, 160)
    t = min(max(float(c), 0.0), 1.0)
    if t < 0.5:
        return (int(510 * t), 200, 0)
    return (255, int(200 * (1.0 - (t - 0.5) * 2)), 0)


def render_overlay(rgb: np.ndarray, boxes_px: Mapping[int, Sequence[float]], contributions: Mapping[int, float],
                   trace: Sequence[float], tau: float | None, alarm: bool, health: str = "ok",
                   stamp_s: float | None = None, trace_len: int = 100,
                   nothing_to_score: Sequence[str] = ()) -> np.ndarray:
    """The overlay image (RGB uint8, the camera's size).

    Args:
        rgb: Camera image (H, W, 3) uint8, RGB.
        boxes_px: ``{track_id: (x, y, w, h)}`` in pixels (top-left corner).
        contributions: ``{track_id: score / threshold}`` (:func:`box_contributions`).
        trace: Fused scores so far (the last ``trace_len`` are drawn, newest on the right).
        tau: The fused threshold τ (None before the calibration).
        alarm: The alarm of the frame.
        health: ``ok`` | ``degraded`` | ``blind``.
        stamp_s: Stamp shown in the corner.
        trace_len: Fused scores drawn in the trace.
        nothing_to_score: Columns whose expert found nothing to score in the frame (named in the banner,
            which stays green: not a fault).
    """
    import cv2

    if tau is not None and not math.isfinite(tau):
        tau = None
    img = np.ascontiguousarray(rgb[..., :3], dtype=np.uint8).copy()
    h, w = img.shape[:2]
    thick = max(1, round(min(h, w) / 240))
    font = max(0.35, min(h, w) / 720)
    for tid, (x, y, bw, bh) in boxes_px.items():
        c = contributions.get(int(tid))
        col = contribution_color(c)
        p0, p1 = (int(round(x)), int(round(y))), (int(round(x + bw)), int(round(y + bh)))
        cv2.rectangle(img, p0, p1, col, thick + (1 if c is not None and c >= 1 else 0))
        label = f"{tid}" + (f" {c:.2f}" if c is not None else "")
        cv2.putText(img, label, (p0[0], max(p0[1] - 3, 10)), cv2.FONT_HERSHEY_SIMPLEX, font * 0.8, col, 1,
                    cv2.LINE_AA)
    # the score trace in a strip at the bottom
    sh = max(40, h // 5)
    strip = img[h - sh:, :].astype(np.float32)
    img[h - sh:, :] = (strip * 0.35).astype(np.uint8)
    vals = [v for v in list(trace)[-trace_len:]]
    finite = [v for v in vals if v is not None and math.isfinite(v)]
    if finite or tau is not None:
        lo = min(finite + ([tau] if tau is not None else [])) - 0.2
        hi = max(finite + ([tau] if tau is not None else [])) + 0.2

        def ypix(v: float) -> int:
            return int(round(h - 4 - (v - lo) / max(hi - lo, 1e-6) * (sh - 8)))

        if tau is not None and math.isfinite(tau):
            cv2.line(img, (0, ypix(tau)), (w - 1, ypix(tau)), (255, 60, 60), 1, cv2.LINE_AA)
            cv2.putText(img, f"tau {tau:+.2f}", (4, max(ypix(tau) - 3, h - sh + 10)), cv2.FONT_HERSHEY_SIMPLEX,
                        font * 0.7, (255, 90, 90), 1, cv2.LINE_AA)
        step = w / max(trace_len - 1, 1)
        pts = [(int(round(w - 1 - (len(vals) - 1 - i) * step)), ypix(v)) for i, v in enumerate(vals)
               if v is not None and math.isfinite(v)]
        if len(pts) >= 2:
            cv2.polylines(img, [np.array(pts, np.int32)], False, (255, 255, 255), thick, cv2.LINE_AA)
    # the alarm and health banner
    score = finite[-1] if finite else None
    text = ("ALARM" if alarm else "ok") + (f"  s={score:+.2f}" if score is not None else "") + \
        (f"  health {health}" if health != "ok" else "") + \
        (f"  nothing to score: {','.join(nothing_to_score)}" if nothing_to_score else "") + \
        (f"  t={stamp_s:.2f}s" if stamp_s is not None else "")
    col = (255, 40, 40) if alarm else ((255, 170, 0) if health != "ok" else (60, 220, 60))
    (tw, th), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, font, thick)
    cv2.rectangle(img, (0, 0), (tw + 8, th + 10), (0, 0, 0), -1)
    cv2.putText(img, text, (4, th + 5), cv2.FONT_HERSHEY_SIMPLEX, font, col, thick, cv2.LINE_AA)
    if alarm:
        cv2.rectangle(img, (0, 0), (w - 1, h - 1), (255, 40, 40), 2 * thick + 1)
    return img
