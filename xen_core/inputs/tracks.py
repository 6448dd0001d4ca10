"""Object tracks: readers for the user formats, box sanitising and the streaming track buffer.

Both object experts (Sec. 4.2, 4.3) consume, per frame, a mapping
``track_id -> [cx, cy, w, h]`` with the box centre and size normalised by the
image width and height (Sec. 4.2: "Each bounding box is normalized with
respect to the dimensions of the images").

Readers (:func:`read_tracks`) turn the three user formats into
``{clip: TrackClip}``:

* ``csv``: MOT-style ``frame,track_id,label,x1,y1,x2,y2,score`` in pixels;
  the image size must be given (``--image-size WxH``).
* ``kitti``: KITTI tracking ``label_02`` text files
  (``frame track_id type truncated occluded alpha left top right bottom ...``);
  ``DontCare`` rows and ``track_id == -1`` are not objects. Image size 1242x375
  by default (the most common KITTI size).
* ``dota``: DoTA per-clip annotation JSON (``labels[].objects[]`` with
  ``obj_track_id`` and ``bbox`` x1y1x2y2 on 1280x720).

A file that cannot be read (missing file or column, a non-numeric or NaN
coordinate, no object at all) raises :class:`XenError` with a one-line reason.
Geometrically bad boxes (zero size, outside the image) are *kept* by the
readers and dropped, counted, by :func:`sanitize_boxes` inside the stream,
so that offline scoring sees exactly what the online node sees.
"""
from __future__ import annotations

import csv
import json
import logging
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Mapping, Sequence

import numpy as np

from xen_core.errors import XenError

log = logging.getLogger("xen.tracks")

FORMATS = ("kitti", "csv", "dota")
#: Default image size (W, H) per format; ``csv`` has none and needs it given.
DEFAULT_IMAGE_SIZE = {"kitti": (1242, 375), "dota": (1280, 720)}
#: Default input frame rate per format (KITTI and DoTA are 10 fps).
DEFAULT_FPS = {"kitti": 10.0, "dota": 10.0}
#: Reasons a box is dropped by :func:`sanitize_boxes`.
BAD_REASONS = ("malformed", "nonfinite", "nonpositive_size", "out_of_image")

Box = np.ndarray  # float64 (4,) = [cx, cy, w, h], normalised


@dataclass
class TrackClip:
    """The tracks of one clip.

    Attributes:
        name: Clip name (the ``clip`` column of the scores CSV).
        boxes: ``{frame: {track_id: [cx, cy, w, h]}}`` (normalised), frames as in the file.
        image_size: ``(W, H)`` in pixels used for the normalisation.
        fps: Input frame rate (Hz), if known.
        labels: ``{track_id: class label}`` where the format has one.
        source: The file it was read from.
        first_image: Number of the clip's first image (1 for MOT-style CSV, 0 for KITTI and DoTA);
            frames before the first box are still frames of the clip.
    """

    name: str
    boxes: dict[int, dict[int, np.ndarray]]
    image_size: tuple[int, int]
    fps: float | None = None
    labels: dict[int, str] = field(default_factory=dict)
    source: Path | None = None
    first_image: int | None = None

    @property
    def first_frame(self) -> int:
        return min(self.boxes)

    @property
    def last_frame(self) -> int:
        return max(self.boxes)

    @property
    def start(self) -> int:
        """The clip's first frame: its first image, or its first box when that is unknown."""
        return self.first_frame if self.first_image is None else min(self.first_image, self.first_frame)

    def frame_range(self) -> range:
        """Every frame from the clip's first image to the last box (frames without boxes included)."""
        return range(self.start, self.last_frame + 1)

    def iter_frames(self, fps: float | None = None, rate_hz: float | None = None) -> Iterator[tuple[int, dict[int, np.ndarray]]]:
        """Yield ``(frame, boxes)`` for every frame of the range kept at ``rate_hz``.

        Frames without boxes yield an empty dict. Resampling uses
        :class:`xen_core.inputs.timing.RateSubsampler` on stamps ``(frame - start) / fps``:
        the same stamps as ``xen_core.inputs.video.iter_frames`` and ``xen bag from-video``
        give the clip's images, so the box experts keep the same frames offline
        and online.
        """
        from xen_core.inputs.timing import RateSubsampler

        fps = fps or self.fps
        sub = RateSubsampler(rate_hz if (rate_hz and fps) else None)
        for f in self.frame_range():
            if fps and rate_hz and not sub.update((f - self.start) / fps):
                continue
            yield f, self.boxes.get(f, {})

    def track_ids(self) -> list[int]:
        return sorted({t for fr in self.boxes.values() for t in fr})


# --------------------------------------------------------------------------------------------- sanitising
def sanitize_boxes(boxes: Mapping[int, Sequence[float]]) -> tuple[dict[int, np.ndarray], dict[str, int]]:
    """Drop bad boxes of one frame and count them per reason.

    A box is bad when it is not 4 numbers (``malformed``), has a NaN or inf
    (``nonfinite``), has ``w <= 0`` or ``h <= 0`` (``nonpositive_size``), or
    does not overlap the image ``[0, 1] x [0, 1]`` at all (``out_of_image``).
    Boxes that are only partly outside (truncated objects) are kept.

    Args:
        boxes: ``{track_id: [cx, cy, w, h]}`` normalised.

    Returns:
        ``(clean, counts)``: the good boxes as float64 arrays, and
        ``{reason: count}`` for the reasons that occurred (empty when all are good).
    """
    clean: dict[int, np.ndarray] = {}
    counts: Counter = Counter()
    for tid, b in boxes.items():
        try:
            a = np.asarray(b, dtype=np.float64).reshape(-1)
            tid = int(tid)
        except (TypeError, ValueError):
            counts["malformed"] += 1
            continue
        if a.shape != (4,):
            counts["malformed"] += 1
            continue
        if not np.all(np.isfinite(a)):
            counts["nonfinite"] += 1
            continue
        cx, cy, w, h = a
        if w <= 0 or h <= 0:
            counts["nonpositive_size"] += 1
            continue
        if cx + w / 2 <= 0 or cx - w / 2 >= 1 or cy + h / 2 <= 0 or cy - h / 2 >= 1:
            counts["out_of_image"] += 1
            continue
        clean[tid] = a
    return clean, dict(counts)


class BadBoxCounter:
    """Cumulative counts of dropped boxes, with one log warning per reason (not one per box)."""

    def __init__(self, owner: str = "tracks") -> None:
        self.owner = owner
        self.counts: Counter = Counter()

    def add(self, counts: Mapping[str, int]) -> None:
        for reason, n in counts.items():
            if n and self.counts[reason] == 0:
                log.warning("%s: dropping bad boxes (%s); further ones are only counted", self.owner, reason)
            self.counts[reason] += n

    @property
    def total(self) -> int:
        return int(sum(self.counts.values()))


# --------------------------------------------------------------------------------------------- buffer
@dataclass
class TrackUpdate:
    """What one :meth:`TrackBuffer.update` saw.

    Attributes:
        step: Index of this update since ``reset()`` (0-based).
        boxes: The clean boxes of this step.
        new: Track IDs seen for the first time (or again after being dropped).
        lost: Track IDs present at the previous step and absent now (tracking lost).
        dropped: Track IDs forgotten at this step (absent for more than ``max_lost`` steps).
        bad: ``{reason: count}`` of boxes dropped at this step.
    """

    step: int
    boxes: dict[int, np.ndarray]
    new: list[int]
    lost: list[int]
    dropped: list[int]
    bad: dict[str, int]


class TrackBuffer:
    """Streaming per-track history at the model rate, with lost-track notices.

    Each track keeps its last ``history`` boxes with the step at which each
    was seen. A track absent from a step is *lost* from that step on; it keeps
    its history while absent for at most ``max_lost`` steps, and is then
    *dropped* (forgotten). If it comes back before, it continues as the same
    track (short tracker gaps); after, it starts as a new track.

    Args:
        history: Boxes kept per track.
        max_lost: Steps a lost track is remembered.
    """

    def __init__(self, history: int = 16, max_lost: int = 0) -> None:
        if history < 1:
            raise XenError(f"track history must be >= 1, got {history}")
        self.history = int(history)
        self.max_lost = int(max_lost)
        self.bad = BadBoxCounter("track buffer")
        self.reset()

    def reset(self) -> None:
        """Forget every track (start of a clip); the bad-box counts are kept."""
        self.step = -1
        self._steps: dict[int, list[int]] = {}
        self._boxes: dict[int, list[np.ndarray]] = {}
        self.first_seen: dict[int, int] = {}
        self.last_seen: dict[int, int] = {}

    @property
    def bad_boxes(self) -> int:
        return self.bad.total

    def update(self, frame_boxes: Mapping[int, Sequence[float]]) -> TrackUpdate:
        """Add one frame's boxes (``{track_id: [cx, cy, w, h]}``); bad boxes are dropped and counted."""
        self.step += 1
        clean, bad = sanitize_boxes(frame_boxes)
        self.bad.add(bad)
        new, lost, dropped = [], [], []
        for tid, box in clean.items():
            if tid not in self._steps:
                new.append(tid)
                self._steps[tid], self._boxes[tid] = [], []
                self.first_seen[tid] = self.step
            self._steps[tid].append(self.step)
            self._boxes[tid].append(box)
            if len(self._steps[tid]) > self.history:
                del self._steps[tid][0], self._boxes[tid][0]
            self.last_seen[tid] = self.step
        for tid in list(self._steps):
            if tid in clean:
                continue
            gap = self.step - self.last_seen[tid]
            if gap == 1:
                lost.append(tid)
            if gap > self.max_lost:
                dropped.append(tid)
                for d in (self._steps, self._boxes, self.first_seen, self.last_seen):
                    del d[tid]
        return TrackUpdate(self.step, clean, sorted(new), sorted(lost), sorted(dropped), bad)

    def tracks(self) -> list[int]:
        """Track IDs remembered (present or lost for at most ``max_lost`` steps)."""
        return sorted(self._steps)

    def present(self) -> list[int]:
        """Track IDs seen at the current step."""
        return sorted(t for t, s in self.last_seen.items() if s == self.step)

    def steps_lost(self, tid: int) -> int:
        """:math:`\\Delta t_{lost}`: steps since the track was last seen (0 when present)."""
        return self.step - self.last_seen[tid]

    def window(self, tid: int, length: int) -> np.ndarray | None:
        """The track's boxes over the last ``length`` steps, (length, 4), or None unless present at all of them."""
        steps = self._steps.get(tid)
        if steps is None or len(steps) < length or steps[-1] != self.step or steps[-length] != self.step - length + 1:
            return None
        return np.stack(self._boxes[tid][-length:])


# --------------------------------------------------------------------------------------------- readers
def parse_image_size(text: str | Sequence[int] | None) -> tuple[int, int] | None:
    """``"1242x375"`` -> ``(1242, 375)``; None passes through."""
    if text is None:
        return None
    if not isinstance(text, str):
        w, h = text
        return int(w), int(h)
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise XenError(f"image size must be WxH in pixels (e.g. 640x360), got {text!r}") from None
    if w <= 0 or h <= 0:
        raise XenError(f"image size must be positive, got {text!r}")
    return w, h


def _normalise(x1: float, y1: float, x2: float, y2: float, size: tuple[int, int]) -> np.ndarray:
    w, h = size
    return np.array([(x1 + x2) / 2 / w, (y1 + y2) / 2 / h, (x2 - x1) / w, (y2 - y1) / h], dtype=np.float64)


def _num(text: str, where: str) -> float:
    try:
        v = float(str(text).strip())
    except (TypeError, ValueError):
        raise XenError(f"{where}: not a number: {text!r}") from None
    if not math.isfinite(v):
        raise XenError(f"{where}: {text!r} is not a finite coordinate")
    return v


def _int(text, where: str) -> int:
    try:
        v = float(str(text).strip())
    except (TypeError, ValueError):
        raise XenError(f"{where}: not an integer: {text!r}") from None
    if not math.isfinite(v) or v != int(v):
        raise XenError(f"{where}: not an integer: {text!r}")
    return int(v)


def clip_name(path: Path) -> str:
    """The clip name of a tracks file: its stem, or its folder's name for a generic ``tracks.*`` file (DAD layout)."""
    return path.parent.name if path.stem == "tracks" and path.parent.name else path.stem


def _add(boxes: dict, frame: int, tid: int, box: np.ndarray, where: str) -> None:
    fr = boxes.setdefault(frame, {})
    if tid in fr:
        raise XenError(f"{where}: track {tid} appears twice in frame {frame}")
    fr[tid] = box


def read_csv_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """MOT-style ``frame,track_id,label,x1,y1,x2,y2,score`` (pixels); rows with a negative id are skipped."""
    required = ["frame", "track_id", "x1", "y1", "x2", "y2"]
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        header = [h.strip() for h in (reader.fieldnames or [])]
        if not header:
            raise XenError(f"{path}: empty file (expected columns frame,track_id,label,x1,y1,x2,y2,score)")
        reader.fieldnames = header
        missing = [c for c in required if c not in header]
        if missing:
            raise XenError(f"{path}: missing column(s) {','.join(missing)}; found {','.join(header)}")
        boxes: dict[int, dict[int, np.ndarray]] = {}
        labels: dict[int, str] = {}
        for i, row in enumerate(reader, start=2):
            where = f"{path}:{i}"
            tid = _int(row["track_id"], f"{where}: track_id")
            if tid < 0:
                continue
            frame = _int(row["frame"], f"{where}: frame")
            x1, y1, x2, y2 = (_num(row[c], f"{where}: {c}") for c in ("x1", "y1", "x2", "y2"))
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), where)
            if row.get("label"):
                labels.setdefault(tid, row["label"].strip())
    return TrackClip(clip_name(path), boxes, image_size, None, labels, path, first_image=1)


def read_kitti_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """KITTI tracking ``label_02`` file; ``DontCare`` and ``track_id == -1`` rows are skipped."""
    boxes: dict[int, dict[int, np.ndarray]] = {}
    labels: dict[int, str] = {}
    with path.open() as f:
        for i, line in enumerate(f, start=1):
            parts = line.split()
            if not parts:
                continue
            where = f"{path}:{i}"
            if len(parts) < 10:
                raise XenError(f"{where}: a KITTI label line has at least 10 fields "
                               f"(frame track_id type truncated occluded alpha left top right bottom), got {len(parts)}")
            tid = _int(parts[1], f"{where}: track_id")
            if parts[2] == "DontCare" or tid < 0:
                continue
            frame = _int(parts[0], f"{where}: frame")
            x1, y1, x2, y2 = (_num(parts[k], f"{where}: field {k + 1}") for k in (6, 7, 8, 9))
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), where)
            labels.setdefault(tid, parts[2])
    return TrackClip(clip_name(path), boxes, image_size, DEFAULT_FPS["kitti"], labels, path, first_image=0)


def read_dota_tracks(path: Path, image_size: tuple[int, int]) -> TrackClip:
    """DoTA per-clip annotation JSON: ``labels[i].frame_id`` and ``objects[j].{obj_track_id, bbox}``."""
    try:
        d = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise XenError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(d, dict) or not isinstance(d.get("labels"), list):
        raise XenError(f"{path}: not a DoTA annotation (no 'labels' list)")
    boxes: dict[int, dict[int, np.ndarray]] = {}
    labels: dict[int, str] = {}
    for n, lab in enumerate(d["labels"]):
        where = f"{path}: labels[{n}]"
        if not isinstance(lab, dict) or "frame_id" not in lab:
            raise XenError(f"{where}: no frame_id")
        frame = _int(lab["frame_id"], f"{where}: frame_id")
        boxes.setdefault(frame, {})  # DoTA lists every frame, also those without objects
        for m, obj in enumerate(lab.get("objects") or []):
            w = f"{where}.objects[{m}]"
            if not isinstance(obj, dict) or "obj_track_id" not in obj or "bbox" not in obj:
                raise XenError(f"{w}: needs obj_track_id and bbox")
            bbox = obj["bbox"]
            if not isinstance(bbox, list) or len(bbox) != 4:
                raise XenError(f"{w}: bbox must be [x1, y1, x2, y2], got {bbox!r}")
            tid = _int(obj["obj_track_id"], f"{w}: obj_track_id")
            if tid < 0:
                continue
            x1, y1, x2, y2 = (_num(v, f"{w}: bbox") for v in bbox)
            _add(boxes, frame, tid, _normalise(x1, y1, x2, y2, image_size), w)
            if obj.get("category"):
                labels.setdefault(tid, str(obj["category"]))
    name = str(d.get("video_name") or path.stem)
    return TrackClip(name, boxes, image_size, DEFAULT_FPS["dota"], labels, path, first_image=0)


def read_tracks(
    paths: str | Path | Sequence[str | Path],
    fmt: str,
    image_size: tuple[int, int] | str | None = None,
    fps: float | None = None,
) -> dict[str, TrackClip]:
    """Read tracks files into ``{clip: TrackClip}``.

    Args:
        paths: One file or several (one clip each).
        fmt: ``kitti``, ``csv`` or ``dota``.
        image_size: ``(W, H)`` or ``"WxH"``; required for ``csv``, overrides the format default otherwise.
        fps: Input frame rate; default 10 for ``kitti``/``dota``, required by the caller for ``csv``
            when it must be resampled.

    Raises:
        XenError: Unknown format, missing file, bad content, an empty clip (no frame
            at all; a DoTA clip whose frames have no object is valid and scores 0), or two
            files with the same clip name.
    """
    if fmt not in FORMATS:
        raise XenError(f"unknown tracks format {fmt!r}; expected one of {','.join(FORMATS)}")
    size = parse_image_size(image_size) or DEFAULT_IMAGE_SIZE.get(fmt)
    if size is None:
        raise XenError("csv tracks are in pixels: give the image size with --image-size WxH")
    if isinstance(paths, (str, Path)):
        paths = [paths]
    if not paths:
        raise XenError("no tracks file given")
    reader = {"csv": read_csv_tracks, "kitti": read_kitti_tracks, "dota": read_dota_tracks}[fmt]
    out: dict[str, TrackClip] = {}
    for p in paths:
        p = Path(p)
        if not p.is_file():
            raise XenError(f"{p}: no such tracks file")
        clip = reader(p, size)
        if not clip.boxes:  # a DoTA clip lists its frames even when none has an object: that one is valid
            raise XenError(f"{p}: empty clip (no frame with an object box)")
        if fps:
            clip.fps = float(fps)
        if clip.name in out:
            raise XenError(f"{p}: clip name {clip.name!r} is also the name of {out[clip.name].source}")
        out[clip.name] = clip
    return out


# --------------------------------------------------------------------------------------------- helpers
def split_clips(names: Sequence[str], val_fraction: float, seed: int) -> tuple[list[str], list[str]]:
    """Seeded clip-level train/validation split (no validation clip when fewer than 3 clips or fraction 0).

    Whole clips go to validation so that overlapping windows of one clip never sit on both sides.
    """
    names = sorted(names)
    if val_fraction <= 0 or len(names) < 3:
        return names, []
    n_val = max(1, int(round(val_fraction * len(names))))
    order = np.random.default_rng(seed).permutation(len(names))
    val = sorted(names[i] for i in order[:n_val])
    return [n for n in names if n not in val], val


def score_clips(scorer, clips: Mapping[str, TrackClip], column: str, rate_hz: float | None,
                fps: float | None = None, progress: bool = False, extra=None):
    """Run a streaming scorer frame by frame over clips: ``{clip: ClipScores}`` with NaN where it returned None.

    Args:
        scorer: An object with ``reset()`` and ``update(boxes, **kw) -> float | None``.
        clips: The clips.
        column: Scores column name (``int`` / ``beh``).
        rate_hz: Model rate; frames are resampled by stamp ``frame / fps`` (None keeps all).
        fps: Input rate override (else each clip's own).
        progress: Show a tqdm bar over the clips.
        extra: Optional ``callable(clip, frame) -> dict`` of extra ``update`` arguments (flow, image).
    """
    from tqdm import tqdm

    from xen_core.scores.io import ClipScores

    out = {}
    for name, clip in tqdm(clips.items(), desc=f"score {column}", unit="clip", disable=not progress):
        scorer.reset()
        if extra is not None and hasattr(extra, "reset"):
            extra.reset()
        frames, values = [], []
        for f, boxes in clip.iter_frames(fps or clip.fps, rate_hz):
            kw = extra(clip, f) if extra is not None else {}
            s = scorer.update(boxes, **kw)
            frames.append(f)
            values.append(np.nan if s is None else float(s))
        out[name] = ClipScores(np.array(frames, dtype=np.int64), {column: np.array(values, dtype=float)})
    return out


def synthetic_clip(name: str = "synthetic", n_frames: int = 60, n_tracks: int = 6, seed: int = 0,
                   noise: float = 0.001, fps: float = 10.0) -> TrackClip:
    """Generated normal-looking traffic for tests and demos: boxes with smooth constant-velocity motion.

    Each track appears at a random frame, lives 20-60 frames, moves with a small constant velocity in
    normalised units per frame, slowly grows (approaching) and has Gaussian jitter ``noise``.
    """
    rng = np.random.default_rng(seed)
    boxes: dict[int, dict[int, np.ndarray]] = {f: {} for f in range(n_frames)}
    for tid in range(n_tracks):
        start = int(rng.integers(0, max(1, n_frames // 3)))
        life = int(rng.integers(20, 61))
        c = np.array([rng.uniform(0.2, 0.8), rng.uniform(0.45, 0.65)])
        v = np.array([rng.normal(0, 0.004), rng.normal(0, 0.001)])
        size = np.array([rng.uniform(0.04, 0.12), 0.0])
        size[1] = size[0] * rng.uniform(0.6, 1.0) * 1242 / 375 / 2
        grow = rng.uniform(0.995, 1.01)
        for f in range(start, min(n_frames, start + life)):
            k = f - start
            box = np.array([*(c + v * k), *(size * grow**k)]) + rng.normal(0, noise, 4) * np.array([1, 1, 0.5, 0.5])
            if 0 < box[0] < 1 and 0 < box[1] < 1:
                boxes[f][tid] = box
    return TrackClip(name, boxes, (1242, 375), fps)
