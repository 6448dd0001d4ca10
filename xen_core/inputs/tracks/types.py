"""Track types: the normalised box, a clip of tracks, and box sanitising (Sec. 4.2: boxes normalised by the
image size). Geometrically bad boxes are kept by the readers and dropped, counted, by :func:`sanitize_boxes`
inside the stream, so that offline scoring sees exactly what the online node sees."""
from __future__ import annotations

import logging
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Mapping, Sequence

import numpy as np

from xen_core.inputs.frame import Frame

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

    def iter_frames(self, fps: float | None = None,
                    model_rate_hz: float | None = None) -> Iterator[tuple[int, dict[int, np.ndarray]]]:
        """Yield ``(frame, boxes)`` for every frame of the range kept at ``model_rate_hz``.

        Frames without boxes yield an empty dict. Resampling uses
        :class:`xen_core.inputs.timing.RateSubsampler` on stamps ``(frame - start) / fps``:
        the same stamps as ``xen_core.inputs.video.iter_frames`` and ``xen bag from-video``
        give the clip's images, so the box experts keep the same frames offline
        and online.
        """
        from xen_core.inputs.timing import RateSubsampler

        fps = fps or self.fps
        sub = RateSubsampler(model_rate_hz if (model_rate_hz and fps) else None)
        for f in self.frame_range():
            if fps and model_rate_hz and not sub.update((f - self.start) / fps):
                continue
            yield f, self.boxes.get(f, {})

    def frames(self, fps: float | None = None, model_rate_hz: float | None = None) -> Iterator[Frame]:
        """The clip's model-rate frames as a scorer takes them: ``Frame(stamp, None, boxes, frame)``.

        Stamps are ``(frame - start) / fps``, as ``xen_core.inputs.video.iter_frames`` and ``xen bag
        from-video`` give the clip's images, so the box experts keep the same frames offline and online.
        """
        fps = fps or self.fps
        for f, boxes in self.iter_frames(fps, model_rate_hz):
            yield Frame((f - self.start) / fps if fps else float(f), None, boxes, f)

    def track_ids(self) -> list[int]:
        return sorted({t for fr in self.boxes.values() for t in fr})


# --------------------------------------------------------------------------------------------- sanitising
#: Largest box side kept, in image sizes: a larger box (``oversize``) is no detection (a tracker's overflow).
MAX_BOX_SIZE = 4.0


def sanitize_boxes(boxes: Mapping[int, Sequence[float]]) -> tuple[dict[int, np.ndarray], dict[str, int]]:
    """Drop bad boxes of one frame and count them per reason.

    A box is bad when it is not 4 numbers (``malformed``), has a NaN or inf
    (``nonfinite``), has ``w <= 0`` or ``h <= 0`` (``nonpositive_size``), has
    ``w`` or ``h`` above :data:`MAX_BOX_SIZE` image sizes (``oversize``), or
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
        if w > MAX_BOX_SIZE or h > MAX_BOX_SIZE:
            counts["oversize"] += 1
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
