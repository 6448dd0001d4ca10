"""``xen bag to-csv``: a recorded bag -> the scores CSV (``clip,frame,ffp,str,int,beh``) and the fused
CSV of ``xen fuse`` (``clip,frame,score,threshold,alarm,x_<expert>...``).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Iterable

from xen_core.errors import XenError
from xen_core.experts import fused_experts
from xen_ros.tools.bag_common import (DEFAULT_TOPICS, SCORE_TOPICS, STATE_TOPIC, VISION_DETECTIONS, abs_topic,
                                      open_reader, read_custom_data)


def read_outputs(bag: str | Path) -> tuple[dict[str, list], list[tuple[int, dict[str, Any]]], list[float]]:
    """Scores and fusion states of a recorded bag, by stamp (ns); also the ``/anomaly_score`` values.

    Returns:
        ``(scores, states, anomaly_scores)``: ``{topic: [(stamp, {expert: raw or None})]}`` of
        the score messages (each topic in arrival order), ``[(stamp, fusion state)]`` from
        ``xen/fusion/state``, and the ``/anomaly_score`` values, in bag order.
    """
    from xen_ros.messages.common import ConversionError
    from xen_ros.messages.diagnostics import diagnostic_to_scores, FUSION_STATUS, msg_to_fusion_state, SCORE_PREFIX

    reader = open_reader(bag)
    scores: dict[str, list[tuple[int, dict]]] = {}
    states: list[tuple[int, dict]] = []
    anomaly: list[float] = []
    try:
        for c, _, raw in reader.messages():
            if c.msgtype == "diagnostic_msgs/msg/DiagnosticArray" and c.topic not in ("/diagnostics",):
                msg = reader.deserialize(raw, c.msgtype)
                names = {s.name for s in msg.status}
                if FUSION_STATUS in names:
                    state = msg_to_fusion_state(msg)
                    if state[1].get("fused", True):  # not the watchdog's heartbeats (no frame fused)
                        states.append(state)
                elif any(n.startswith(SCORE_PREFIX) for n in names):
                    try:
                        scores.setdefault(c.topic, []).append(diagnostic_to_scores(msg))
                    except ConversionError:
                        continue
            elif c.msgtype == "std_msgs/msg/Float32" and c.topic.endswith("anomaly_score"):
                anomaly.append(float(reader.deserialize(raw, c.msgtype).data))
    finally:
        reader.close()
    return scores, states, anomaly


def _merge(items: list[tuple[int, dict]]) -> list[dict[int, dict]]:
    """Group ``(stamp, values)`` by stamp, in segments split where stamps jump back by more than 1 s (a loop)."""
    segments: list[dict[int, dict]] = []
    seg: dict[int, dict] | None = None
    top = 0
    for stamp, vals in items:
        if seg is None or stamp < top - 1_000_000_000:
            seg, top = {}, stamp
            segments.append(seg)
        top = max(top, stamp)
        d = seg.setdefault(stamp, {})
        for k, v in vals.items():
            if v is not None or k not in d:
                d[k] = v
    return segments


def to_csv(bag: str | Path, output: str | Path | None, fused: str | Path | None = None,
           fps: float | None = None, first_frame: int | None = None, start: float | None = None,
           clip: str | None = None, like: str | Path | None = None) -> dict[str, Any]:
    """Write the expert scores (and the fused output) recorded in ``bag`` as CSV.

    Frame numbers: ``first_frame + round((stamp - start) * fps)``; each of the
    three comes from the argument, else the ``custom_data`` of ``like`` (the
    bag made by ``xen bag from-video``), else of ``bag``, else 10 Hz / 1 / 0 s.
    A bag loop (stamps jumping back) gives clips ``<clip>``, ``<clip>_2``, ...

    Each CSV is written when the bag holds its messages: a bag of the fusion topics only still
    gives the fused CSV. What could not be written is named in ``result["missing"]``.

    Returns:
        ``{"score_frames": n, "fused_frames": n, "missing": [one line per CSV not written]}``.

    Raises:
        XenError: Neither asked-for CSV could be written (the line says what the bag lacks).
    """
    import numpy as np

    from xen_core.scores.io import ClipScores, write_scores_csv

    meta = {**read_custom_data(bag), **(read_custom_data(like) if like else {})}
    fps = float(fps if fps is not None else meta.get("xen.fps", 10.0))
    first_frame = int(first_frame if first_frame is not None else meta.get("xen.first_frame", 1))
    start = float(start if start is not None else meta.get("xen.start", 0.0))
    clip = clip or meta.get("xen.clip") or Path(bag).name
    if not fps > 0:
        raise XenError(f"fps must be > 0, got {fps}")

    def frame_of(stamp: int) -> int:
        return first_frame + int(round((stamp * 1e-9 - start) * fps))

    def clips_of(segments: list[dict[int, dict]], columns: Iterable[str], bool_cols=()) -> dict[str, ClipScores]:
        out = {}
        for i, seg in enumerate(segments):
            stamps = sorted(seg)
            frames = np.array([frame_of(s) for s in stamps], np.int64)
            if len(set(frames.tolist())) != len(frames):
                raise XenError(f"{bag}: two stamps map to the same frame at {fps:g} fps; pass the right --fps")
            cols = {}
            for c in columns:
                vals = [seg[s].get(c) for s in stamps]
                if c in bool_cols:
                    cols[c] = np.array([int(bool(v)) for v in vals])
                else:
                    cols[c] = np.array([np.nan if v is None or (isinstance(v, float) and math.isnan(v)) else float(v)
                                        for v in vals])
            out[clip if i == 0 else f"{clip}_{i + 1}"] = ClipScores(frames, cols)
        return out

    scores, states, _ = read_outputs(bag)
    result: dict[str, Any] = {"score_frames": 0, "fused_frames": 0, "missing": []}
    if output is not None and not scores:
        result["missing"].append(f"no scores CSV: the bag has no expert score messages "
                                 f"({', '.join(SCORE_TOPICS)})")
    if fused is not None and not states:
        result["missing"].append(f"no fused CSV: the bag has no fusion state messages ({STATE_TOPIC})")
    wrote_any = (output is not None and scores) or (fused is not None and states)
    if not wrote_any:
        raise XenError(f"{bag}: nothing to write; " + "; ".join(result["missing"]))
    if output is not None and scores:
        # Segment each topic on its own (experts lag differently), then join segment k of every topic.
        per_topic = [_merge(items) for items in scores.values()]
        segs = []
        for k in range(max(len(p) for p in per_topic)):
            seg: dict[int, dict] = {}
            for p in per_topic:
                for stamp, vals in (p[k] if k < len(p) else {}).items():
                    seg.setdefault(stamp, {}).update(vals)
            segs.append(seg)
        fused_columns = [c for s in fused_experts() for c in s.columns]
        columns = [e for e in fused_columns if any(e in v for seg in segs for v in seg.values())]
        clips = clips_of(segs, columns)
        write_scores_csv(output, clips, columns)
        result["score_frames"] = sum(len(c) for c in clips.values())
    if fused is not None and states:
        segs = _merge(states)
        experts = [e for s in fused_experts() for e in s.columns
                   if any(f"x_{e}" in v for seg in segs for v in seg.values())]
        columns = ["score", "threshold", "alarm"] + [f"x_{e}" for e in experts]
        # the alarm column of `xen fuse` is the paper's rule: alarm_raw
        for seg in segs:
            for v in seg.values():
                v["alarm"] = v.get("alarm_raw", v.get("alarm"))
        clips = clips_of(segs, columns, bool_cols=("alarm",))
        write_scores_csv(fused, clips, columns)
        result["fused_frames"] = sum(len(c) for c in clips.values())
    return result


# ----------------------------------------------------------------------------------------------- camera out
def read_camera(bag: str | Path, frames_dir: str | Path, tracks_csv: str | Path | None = None,
                image_topic: str | None = None, boxes_topic: str | None = None,
                progress: bool = True) -> dict[str, Any]:
    """Write a camera bag's images as numbered PNG files (and its box clouds as a ``tracks.csv``).

    The inverse of :func:`~xen_ros.tools.bag_write.from_video` for ``xen calibrate --bag``: frame numbers come
    from the stamps and the bag's ``custom_data`` (``frame = first_frame + round((stamp - start) * fps)``,
    10 Hz / 1 / 0 s when absent); the tracks file is ``frame,track_id,label,x1,y1,x2,y2,score`` in pixels.

    Returns:
        ``{"clip", "fps", "frames", "boxes", "image_topic", "boxes_topic"}`` (``boxes_topic`` None: no boxes).

    Raises:
        XenError: When the bag has no image topic.
    """
    import cv2
    from tqdm import tqdm

    from xen_ros.messages.boxes import Boxes, cloud_to_boxes, detections_to_boxes
    from xen_ros.messages.common import stamp_to_ns
    from xen_ros.messages.images import compressed_to_rgb, image_to_rgb

    meta = read_custom_data(bag)
    fps = float(meta.get("xen.fps", 10.0))
    first = int(meta.get("xen.first_frame", 1))
    start = float(meta.get("xen.start", 0.0))
    frames_dir = Path(frames_dir)
    frames_dir.mkdir(parents=True, exist_ok=True)
    reader = open_reader(bag)
    try:
        images = [c for c in reader.connections
                  if c.msgtype in ("sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage")
                  and (image_topic is None or c.topic in (abs_topic(image_topic), abs_topic(image_topic) + "/compressed"))]
        if not images:
            raise XenError(f"{bag}: no camera image topic (sensor_msgs Image / CompressedImage)")
        images = images[:1]
        boxes = [c for c in reader.connections
                 if c.msgtype in ("sensor_msgs/msg/PointCloud2", VISION_DETECTIONS)
                 and (c.topic == abs_topic(boxes_topic or DEFAULT_TOPICS["boxes"]))]
        clouds: dict[int, Any] = {}
        for c, stamp, raw in reader.messages(connections=boxes):
            msg = reader.deserialize(raw, c.msgtype)
            b = cloud_to_boxes(msg) if c.msgtype.endswith("PointCloud2") else detections_to_boxes(msg)
            clouds[stamp_to_ns(msg.header.stamp)] = b
        rows, n, seen = [], 0, set()
        for c, stamp, raw in tqdm(reader.messages(connections=images), desc=f"reading {Path(bag).name}",
                                  unit="frame", disable=not progress):
            msg = reader.deserialize(raw, c.msgtype)
            ns = stamp_to_ns(msg.header.stamp)
            rgb = compressed_to_rgb(msg) if c.msgtype.endswith("CompressedImage") else image_to_rgb(msg)
            number = first + int(round((ns * 1e-9 - start) * fps))
            if number in seen:
                raise XenError(f"{bag}: two images map to frame {number} at {fps:g} fps")
            seen.add(number)
            cv2.imwrite(str(frames_dir / f"{number:06d}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
            for tid, (x, y, w, h), sc in zip(*(getattr(clouds.get(ns, Boxes()), k)
                                               for k in ("track_id", "xywh", "score"))):
                rows.append(f"{number},{int(tid)},object,{x - w / 2:.3f},{y - h / 2:.3f},{x + w / 2:.3f},"
                            f"{y + h / 2:.3f},{sc:.4f}")
            n += 1
    finally:
        reader.close()
    if tracks_csv is not None and boxes:
        Path(tracks_csv).write_text("frame,track_id,label,x1,y1,x2,y2,score\n" + "".join(r + "\n" for r in rows))
    return {"clip": meta.get("xen.clip") or Path(bag).name, "fps": fps, "frames": n, "boxes": len(rows),
            "image_topic": images[0].topic, "boxes_topic": boxes[0].topic if boxes else None}
