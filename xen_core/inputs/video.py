"""Reading clips (frame folders and videos) with frame numbers and stamps, at the model rate.

A *source* is a frame folder (``001.jpg``, ``002.jpg``, ...) or a video file.
Frames carry

* ``number``: the input's own frame number: the number in the file name for a
  folder (``001.jpg`` is 1), the 1-based position for a video (the first
  frame is 1, as in the ``tracks.csv`` files of ``../shared/data``);
* ``t``: the stamp in seconds, ``(number - first number) / fps``;
* ``rgb``: the image, RGB uint8 HxWx3.

They are resampled to the model rate by stamp with
:class:`xen_core.inputs.timing.RateSubsampler`, as the ROS nodes do with message
stamps, so offline and online keep the same frames.

A source spec on the command line is ``PATH[@FPS][:FIRST-LAST]``: ``@FPS``
gives a folder's frame rate (a video's own rate wins when it has one);
``:FIRST-LAST`` keeps the input frame numbers FIRST..LAST (inclusive; either
may be empty), e.g. ``dad/000478@20:1-60``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import cv2

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.inputs.frame import Frame
from xen_core.inputs.timing import RateSubsampler

IMAGE_EXTS = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".ppm", ".webp")
VIDEO_EXTS = (".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg")


@dataclass
class Source:
    """A parsed source spec: ``path``, optional ``fps`` and inclusive frame-number range."""

    path: Path
    fps: float | None = None
    first: int | None = None
    last: int | None = None

    @property
    def clip(self) -> str:
        """Clip name: the folder name or the video stem."""
        return clip_name(self.path)

    def __str__(self) -> str:
        s = str(self.path)
        if self.fps:
            s += f"@{self.fps:g}"
        if self.first is not None or self.last is not None:
            s += f":{'' if self.first is None else self.first}-{'' if self.last is None else self.last}"
        return s


_SPEC = re.compile(r"^(?P<path>.*?)(?:@(?P<fps>\d+(?:\.\d+)?))?(?::(?P<first>\d*)-(?P<last>\d*))?$")


def parse_source(spec: str | Path, fps: float | None = None) -> Source:
    """Parse ``PATH[@FPS][:FIRST-LAST]``; a path that exists as written is taken literally.

    Args:
        spec: The spec or a plain path.
        fps: Default frame rate when the spec has none.
    """
    text = str(spec)
    if Path(text).exists():
        return Source(Path(text), fps)
    m = _SPEC.match(text)
    if m is None or not m.group("path"):
        raise XenError(f"{text}: not a source (expected PATH[@FPS][:FIRST-LAST])")
    first = int(m.group("first")) if m.group("first") else None
    last = int(m.group("last")) if m.group("last") else None
    if first is not None and last is not None and last < first:
        raise XenError(f"{text}: frame range {first}-{last} is empty")
    return Source(Path(m.group("path")), float(m.group("fps")) if m.group("fps") else fps, first, last)


def clip_name(path: str | Path) -> str:
    """The clip name of a source: a folder's name, a video's stem."""
    p = Path(path)
    return p.name if p.is_dir() else p.stem


def _file_number(p: Path) -> int | None:
    m = re.search(r"(\d+)$", p.stem)
    return int(m.group(1)) if m else None


def list_frame_files(folder: Path) -> list[tuple[int, Path]]:
    """``(number, path)`` of the images in ``folder``, by number (file number, or 1-based sorted position)."""
    files = sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_EXTS)
    if not files:
        raise XenError(f"{folder}: no image files ({', '.join(IMAGE_EXTS)})")
    numbers = [_file_number(p) for p in files]
    if all(n is not None for n in numbers) and len(set(numbers)) == len(numbers):
        return sorted(zip(numbers, files))  # type: ignore[arg-type]
    return [(i + 1, p) for i, p in enumerate(files)]


def video_fps(path: Path) -> float | None:
    """A video's own frame rate, or None when the container gives none."""
    cap = cv2.VideoCapture(str(path))
    try:
        if not cap.isOpened():
            raise XenError(f"{path}: cannot open the video")
        fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0)
    finally:
        cap.release()
    return fps if 0 < fps < 1000 else None


def source_fps(src: Source) -> float:
    """The frame rate a source is read at: a video's own, else the spec's/``--fps``."""
    if not src.path.exists():
        raise XenError(f"{src.path}: no such file or folder")
    if src.path.is_file():
        if src.path.suffix.lower() not in VIDEO_EXTS:
            raise XenError(f"{src.path}: not a video ({', '.join(VIDEO_EXTS)}) or a frame folder")
        own = video_fps(src.path)
        if own:
            return own
    if not src.fps:
        kind = "frame folder" if src.path.is_dir() else "video without a frame rate"
        raise XenError(f"{src.path}: {kind}: no frame rate known; pass --fps (or PATH@FPS)")
    if not src.fps > 0:
        raise XenError(f"{src.path}: fps must be > 0, got {src.fps}")
    return float(src.fps)


def _in_range(n: int, src: Source) -> bool:
    return (src.first is None or n >= src.first) and (src.last is None or n <= src.last)


def iter_frames(source: str | Path | Source, fps: float | None = None,
                model_rate_hz: float | None = MODEL_RATE_HZ) -> Iterator[Frame]:
    """Yield a clip's frames, resampled to ``model_rate_hz`` by stamp.

    Args:
        source: A :class:`Source`, a spec ``PATH[@FPS][:FIRST-LAST]`` or a path.
        fps: The input's frame rate when the source has none of its own
            (a video's own rate is used when it has one).
        model_rate_hz: Model rate in Hz; ``None`` or 0 keeps every frame.

    Raises:
        XenError: Missing path, not a video/folder, unreadable or empty video,
            unreadable image, no frame rate known, or no frame in the range.
    """
    src = source if isinstance(source, Source) else parse_source(source, fps)
    if src.fps is None and fps is not None:
        src = Source(src.path, fps, src.first, src.last)
    f = source_fps(src)
    sub = RateSubsampler(model_rate_hz)
    count = 0
    if src.path.is_dir():
        files = [(n, p) for n, p in list_frame_files(src.path) if _in_range(n, src)]
        if not files:
            raise XenError(f"{src}: no frames in the range")
        n0 = files[0][0]
        for n, p in files:
            t = (n - n0) / f
            if not sub.update(t):
                continue
            bgr = cv2.imread(str(p), cv2.IMREAD_COLOR)
            if bgr is None:
                raise XenError(f"{p}: unreadable image")
            count += 1
            yield Frame(t, cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), index=n)
    else:
        cap = cv2.VideoCapture(str(src.path))
        if not cap.isOpened():
            raise XenError(f"{src.path}: cannot open the video")
        try:
            n = 0
            n0 = src.first if src.first is not None else 1
            while True:
                ok, bgr = cap.read()
                if not ok:
                    break
                n += 1
                if src.last is not None and n > src.last:
                    break
                if not _in_range(n, src):
                    continue
                t = (n - n0) / f
                if not sub.update(t):
                    continue
                count += 1
                yield Frame(t, cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), index=n)
        finally:
            cap.release()
        if n == 0:
            raise XenError(f"{src.path}: unreadable or empty video (no frame decoded)")
    if count == 0:
        raise XenError(f"{src}: no frames in the range")


def read_clip(source: str | Path | Source, fps: float | None = None,
              model_rate_hz: float | None = MODEL_RATE_HZ) -> list[Frame]:
    """All frames of :func:`iter_frames` as a list."""
    return list(iter_frames(source, fps, model_rate_hz))
