"""Frames paired with a tracks file, for the flow and image modalities of the behavior expert.

A frames source is a folder of images whose file stem is the frame number (the DAD layout
``001.jpg`` .. ``100.jpg``), or a video file whose k-th decoded frame (0-based) is frame
``k + frame_base`` (``frame_base`` 1 for MOT-style CSV tracks, 0 for KITTI / DoTA). Frames are asked
for in increasing order, as a stream.
"""
from __future__ import annotations

from pathlib import Path
from typing import Iterable, Iterator

import numpy as np

from xen_core.errors import XenError
from xen_core.inputs.frame import Frame

IMAGE_SUFFIXES = {".jpg", ".jpeg", ".png", ".bmp"}


class FrameSource:
    """RGB uint8 frames by frame number from a folder or a video."""

    def __init__(self, path: str | Path, frame_base: int = 1) -> None:
        import cv2

        self.path = Path(path)
        self.frame_base = int(frame_base)
        self._cv2 = cv2
        if self.path.is_dir():
            files = {}
            for p in self.path.iterdir():
                if p.suffix.lower() in IMAGE_SUFFIXES:
                    try:
                        files[int(p.stem)] = p
                    except ValueError:
                        continue
            if not files:
                raise XenError(f"{self.path}: no numbered image (e.g. 001.jpg) in this folder")
            self.files = files
            self.cap = None
        elif self.path.is_file():
            self.files = None
            self.cap = cv2.VideoCapture(str(self.path))
            if not self.cap.isOpened():
                raise XenError(f"{self.path}: cannot open as a video")
            self._next = self.frame_base
        else:
            raise XenError(f"{self.path}: no such frames folder or video")

    def get(self, frame: int) -> np.ndarray | None:
        """The RGB frame ``frame``, or None when it does not exist."""
        if self.files is not None:
            p = self.files.get(int(frame))
            if p is None:
                return None
            bgr = self._cv2.imread(str(p), self._cv2.IMREAD_COLOR)
            if bgr is None:
                raise XenError(f"{p}: cannot read image")
            return bgr[..., ::-1].copy()
        if frame < self._next:
            # An earlier frame (a second pass over the clip, e.g. training then calibration): rewind by
            # reopening the video, since seeking is not frame-exact for every codec.
            self.cap.release()
            self.cap = self._cv2.VideoCapture(str(self.path))
            self._next = self.frame_base
        img = None
        while self._next <= frame:
            ok, img = self.cap.read()
            self._next += 1
            if not ok:
                return None
        return img[..., ::-1].copy()


def with_images(frames: Iterable[Frame], source: FrameSource | None) -> Iterator[Frame]:
    """The frames (e.g. ``TrackClip.frames()``) with their images from ``source`` by frame number.

    ``source`` None passes the frames through unchanged (tracks only).
    """
    for fr in frames:
        yield fr if source is None or fr.index is None else Frame(fr.stamp, source.get(fr.index), fr.boxes, fr.index)
