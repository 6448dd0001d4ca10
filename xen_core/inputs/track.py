"""Tracks from video: the detector of :mod:`xen_core.inputs.detect` followed by a multi-object tracker.

The interaction and behavior experts (Sec. 4.2, 4.3) need per-frame boxes with one ID per object. With only a
dashcam video or a camera topic, :class:`Tracker` makes them: per frame it detects road users and associates
them with the tracks of the previous frames by one of the trackers of the ``trackers`` library (Apache-2.0,
Roboflow): ``sort``, ``bytetrack`` (the default), ``ocsort`` or ``botsort`` (BoT-SORT with camera-motion
compensation by sparse optical flow); see ``docs/tracking.md`` for the measurements behind the choice.

It is causal and streaming (``reset()`` / ``update(rgb)``): frame *k*'s boxes depend on frames 1..k only, so
offline (``xen track``) and online (the ``tracker`` node) give the same tracks for the same frames. A frame's
output holds the tracks *matched in that frame* (a track that only coasts on its Kalman prediction is left
out, as in the ``tracks.csv`` files of ``shared/data``), each with its class label and detection score.
Output rows are the project's track format ``frame,track_id,label,x1,y1,x2,y2,score`` (1-based input frame
numbers, pixels), read back by :func:`xen_core.inputs.tracks.read_tracks`.
"""
from __future__ import annotations

import csv
import logging
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Iterator, Sequence

import cv2
import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.inputs.detect import Detections, Detector

log = logging.getLogger("xen.track")

#: Trackers of the ``trackers`` library by name.
METHODS = ("sort", "bytetrack", "ocsort", "botsort")
DEFAULT_METHOD = "bytetrack"
#: Header of the track format (``shared/data/README.md``).
CSV_HEADER = ("frame", "track_id", "label", "x1", "y1", "x2", "y2", "score")


@dataclass(frozen=True)
class TrackedBox:
    """One tracked object in one frame: ID, class, box ``x1, y1, x2, y2`` (pixels) and detection score."""

    track_id: int
    label: str
    class_id: int
    xyxy: tuple[float, float, float, float]
    score: float

    def cxcywh(self) -> tuple[float, float, float, float]:
        """Centre and size in pixels (the box-cloud convention of ``xen_ros.messages.boxes``)."""
        x1, y1, x2, y2 = self.xyxy
        return (x1 + x2) / 2, (y1 + y2) / 2, x2 - x1, y2 - y1


def make_backend(method: str, model_rate_hz: float, lost_s: float = 0.5, min_hits: int = 2) -> Any:
    """A tracker of the ``trackers`` library configured for frames at ``model_rate_hz``.

    Args:
        method: One of :data:`METHODS`.
        model_rate_hz: Frame rate of the calls to ``update`` (the model rate).
        lost_s: Seconds a lost track is kept for re-association.
        min_hits: Consecutive matches before a track gets an ID (and is output).

    Raises:
        XenError: Unknown method, or the ``trackers`` package is missing.
    """
    if method not in METHODS:
        raise XenError(f"unknown tracker {method!r}; choose from {', '.join(METHODS)}")
    if not model_rate_hz or model_rate_hz <= 0:
        raise XenError(f"tracker frame rate must be > 0, got {model_rate_hz}")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import trackers
    except ImportError:
        raise XenError("the 'trackers' package is not installed (pip install trackers): the tracker needs it") from None
    # The library counts lost_track_buffer in frames of a 30 fps video and rescales it by frame_rate.
    common = {"lost_track_buffer": max(1, int(round(lost_s * 30))), "frame_rate": float(model_rate_hz),
              "minimum_consecutive_frames": int(min_hits)}
    if method == "sort":
        return trackers.SORTTracker(track_activation_threshold=0.3, minimum_iou_threshold=0.3, **common)
    if method == "bytetrack":
        return trackers.ByteTrackTracker(track_activation_threshold=0.3, high_conf_det_threshold=0.35,
                                         minimum_iou_threshold=0.1, **common)
    if method == "ocsort":
        return trackers.OCSORTTracker(high_conf_det_threshold=0.35, minimum_iou_threshold=0.3, **common)
    return trackers.BoTSORTTracker(track_activation_threshold=0.3, high_conf_det_threshold=0.35,
                                   enable_cmc=True, cmc_method="sparseOptFlow", cmc_downscale=4, **common)


class Tracker:
    """Streaming detector + tracker: ``update(rgb) -> [TrackedBox]`` per model-rate frame.

    Args:
        detector: A :class:`Detector` (or any object with ``detect(rgb) -> Detections``); None: the shipped
            detector with ``threads`` threads.
        method: Tracker of the ``trackers`` library (:data:`METHODS`).
        model_rate_hz: Rate of the frames fed to :meth:`update` (the model rate).
        lost_s: Seconds a lost track is kept for re-association.
        min_hits: Consecutive matches before a track is output.
        threads: Detector threads when ``detector`` is None.
    """

    def __init__(self, detector: Any = None, method: str = DEFAULT_METHOD, model_rate_hz: float = MODEL_RATE_HZ,
                 lost_s: float = 0.5, min_hits: int = 2, threads: int = 1) -> None:
        self.detector = detector if detector is not None else Detector(threads=threads)
        self.method, self.model_rate_hz = method, float(model_rate_hz)
        self.lost_s, self.min_hits = float(lost_s), int(min_hits)
        self.backend = make_backend(method, self.model_rate_hz, self.lost_s, self.min_hits)
        self.frames = 0

    def reset(self) -> None:
        """Forget every track (a new clip, a time jump); IDs start again at 1."""
        self.backend = make_backend(self.method, self.model_rate_hz, self.lost_s, self.min_hits)
        self.frames = 0

    def update(self, rgb: np.ndarray) -> list[TrackedBox]:
        """Detect and track one RGB ``uint8`` frame ``(H, W, 3)``; returns the tracks matched in it.

        Raises:
            XenError: The image is not ``(H, W, 3)``.
        """
        dets = self.detector.detect(rgb)
        return self.update_detections(dets, rgb)

    def update_detections(self, dets: Detections, rgb: np.ndarray | None = None) -> list[TrackedBox]:
        """Track given detections (``rgb`` is used by the camera-motion compensation of ``botsort``)."""
        import supervision as sv

        self.frames += 1
        if len(dets):
            det = sv.Detections(xyxy=np.asarray(dets.xyxy, np.float32).reshape(-1, 4),
                                confidence=np.asarray(dets.score, np.float32),
                                class_id=np.asarray(dets.class_id, int))
        else:
            det = sv.Detections.empty()
        frame = None
        if self.method == "botsort" and rgb is not None:
            frame = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = self.backend.update(det, frame) if frame is not None else self.backend.update(det)
        ids = np.asarray(getattr(out, "tracker_id", None) if len(out) else [], dtype=int)
        boxes: list[TrackedBox] = []
        for i in np.flatnonzero(ids >= 0) if len(out) else []:
            cid = int(out.class_id[i]) if out.class_id is not None else -1
            from xen_core.inputs.detect import COCO_LABELS

            label = COCO_LABELS[cid] if 0 <= cid < len(COCO_LABELS) else "object"
            score = float(out.confidence[i]) if out.confidence is not None else 1.0
            x1, y1, x2, y2 = (float(v) for v in out.xyxy[i])
            boxes.append(TrackedBox(int(ids[i]) + 1, label, cid, (x1, y1, x2, y2), score))
        boxes.sort(key=lambda b: b.track_id)
        return boxes


def normalized_boxes(boxes: Sequence[TrackedBox], width: int, height: int) -> dict[int, list[float]]:
    """``{track_id: [cx, cy, w, h]}`` divided by the image size, the experts' input (Sec. 4.2)."""
    out = {}
    for b in boxes:
        cx, cy, w, h = b.cxcywh()
        out[b.track_id] = [cx / width, cy / height, w / width, h / height]
    return out


def rows_for_frame(number: int, boxes: Iterable[TrackedBox]) -> list[tuple]:
    """Track-format rows ``(frame, track_id, label, x1, y1, x2, y2, score)`` of one frame."""
    return [(int(number), b.track_id, b.label, *b.xyxy, b.score) for b in boxes]


def write_tracks_csv(rows: Iterable[Sequence], path: str | Path) -> int:
    """Write track-format rows (pixels to 0.1 px, score to 0.001); returns the number of rows."""
    p = Path(path)
    if p.parent and not p.parent.exists():
        p.parent.mkdir(parents=True, exist_ok=True)
    n = 0
    with open(p, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")  # LF, like every other xen CSV (csv's default is CRLF)
        w.writerow(CSV_HEADER)
        for fr, tid, label, x1, y1, x2, y2, score in rows:
            w.writerow([int(fr), int(tid), label, f"{x1:.1f}", f"{y1:.1f}", f"{x2:.1f}", f"{y2:.1f}", f"{score:.3f}"])
            n += 1
    return n


def track_frames(frames: Iterable[Any], tracker: Tracker, progress: bool = False,
                 total: int | None = None, desc: str = "track") -> Iterator[tuple[Any, list[TrackedBox]]]:
    """Run ``tracker`` over frames (objects with ``number`` and ``rgb``, e.g. ``xen_core.inputs.video.Frame``).

    Yields ``(frame, boxes)`` per frame, with a tqdm bar when ``progress``.
    """
    it: Iterable[Any] = frames
    if progress:
        from tqdm import tqdm

        it = tqdm(frames, total=total, desc=desc, unit="frame", leave=False)
    for fr in it:
        yield fr, tracker.update(fr.image)


def count_model_frames(source: Any, fps: float | None, model_rate_hz: float | None) -> int | None:
    """How many frames :func:`xen_core.inputs.video.iter_frames` keeps (for the progress bar), or None."""
    from xen_core.inputs.video import parse_source, source_fps, list_frame_files
    from xen_core.inputs.timing import RateSubsampler

    try:
        src = parse_source(source, fps)
        f = source_fps(src)
        if src.path.is_dir():
            numbers = [n for n, _ in list_frame_files(src.path)
                       if (src.first is None or n >= src.first) and (src.last is None or n <= src.last)]
        else:
            cap = cv2.VideoCapture(str(src.path))
            n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0)
            cap.release()
            if n <= 0:
                return None
            lo = src.first or 1
            hi = min(n, src.last) if src.last else n
            numbers = list(range(lo, hi + 1))
        if not numbers:
            return None
        sub = RateSubsampler(model_rate_hz)
        return sum(sub.update((k - numbers[0]) / f) for k in numbers)
    except XenError:
        return None


def track_source(source: Any, out: str | Path | None = None, fps: float | None = None,
                 model_rate_hz: float | None = MODEL_RATE_HZ, tracker: Tracker | None = None,
                 progress: bool = True) -> tuple[list[tuple], tuple[int, int], int]:
    """Track a video or frame folder (``PATH[@FPS][:FIRST-LAST]``) at ``model_rate_hz``; optionally write the CSV.

    Returns:
        ``(rows, (width, height), frames)``: the track rows, the image size, the number of frames processed.

    Raises:
        XenError: Unreadable source (see :func:`xen_core.inputs.video.iter_frames`).
    """
    from xen_core.inputs.video import iter_frames

    tracker = tracker or Tracker(model_rate_hz=model_rate_hz or MODEL_RATE_HZ)
    tracker.reset()
    rows: list[tuple] = []
    size = (0, 0)
    n = 0
    total = count_model_frames(source, fps, model_rate_hz) if progress else None
    for fr, boxes in track_frames(iter_frames(source, fps, model_rate_hz), tracker, progress, total):
        size = (fr.image.shape[1], fr.image.shape[0])
        rows.extend(rows_for_frame(fr.index, boxes))
        n += 1
    if out is not None:
        write_tracks_csv(rows, out)
    return rows, size, n
