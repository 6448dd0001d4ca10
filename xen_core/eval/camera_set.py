"""The camera benchmark set: every real crash clip here and normal clips of every normal video, tagged by camera.

A detector is judged on the next camera, not on the clips that tuned it. This set is built for camera-grouped
cross-validation (:mod:`xen_core.eval.crossval`): each clip carries the camera it was recorded with (its
source video or data set), so that everything fitted on data is fitted on folds without the test clip's
camera.

* **Crash clips**: the 4 DAD clips of ``dad/`` and the 2 of ``crashes/`` (a DAD test clip and a Car Crash
  Dataset clip), linked as they are (frames and ``labels.csv``), each its own camera. Never trained on.
* **Normal clips**: non-overlapping 5 s cuts in the DAD shape (100 frames at 20 fps, 640x360 JPEG, labels 0)
  of every normal video that **no shipped checkpoint trained or validated on** (the model cards list their
  data). The videos the scene expert and the image baselines trained on (``road_highway``, ``kitti_raw``,
  ``camvid``, Udacity's ``project_video`` and its ``udacity_extra`` cuts) are not scored:
  :data:`TRAINING_VIDEOS`.

Cameras: the two Udacity lane-line videos (``solidWhiteRight``, ``solidYellowLeft``) share a car and camera,
and so do the advanced lane-line videos (``challenge``, ``harder_challenge``; ``project_video``, on which the
scene expert trained, is from the same car: the one camera of the set a checkpoint has seen, in other footage).

Layout: the ``clips`` format of ``xen evaluate`` (``ROOT/<clip>/001.jpg ...``, ``labels.csv``), plus a
``meta.json`` per clip with ``camera``, ``source`` and ``fps``.
"""
from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from xen_core.errors import XenError

#: The DAD shape of the normal clips: frames per clip, frame rate, (width, height).
N_FRAMES, FPS, SIZE = 100, 20.0, (640, 360)


@dataclass(frozen=True)
class Source:
    """A video or clip of the shared data and its camera.

    Attributes:
        path: Relative to the shared data folder.
        camera: The camera group of cross-validation.
        crash: A crash clip (linked as is) or normal driving (cut into clips).
        fps: Frame rate of a crash clip's frame folder (a video knows its own).
    """

    path: str
    camera: str
    crash: bool = False
    fps: float = FPS


CRASHES = (
    Source("dad/000478", "dad_000478", True),
    Source("dad/000487", "dad_000487", True),
    Source("dad/000493", "dad_000493", True),
    Source("dad/000512", "dad_000512", True),
    Source("crashes/dad_000481", "dad_000481", True),
    Source("crashes/ccd_000007", "ccd_000007", True, 10.0),
)
NORMALS = (
    Source("udacity/solidWhiteRight.mp4", "udacity_lanes"),
    Source("udacity/solidYellowLeft.mp4", "udacity_lanes"),
    Source("normal_driving/driving_highway_640x360_24fps.mp4", "driving_highway"),
    Source("normal_driving/udacity_extra/night_rural_1080p_30fps.mp4", "night_rural"),
    Source("normal_driving/udacity_full/challenge_video_1280x720_30fps.mp4", "udacity_advanced"),
    Source("normal_driving/udacity_full/harder_challenge_video_1280x720_25fps.mp4", "udacity_advanced"),
)
#: Normal videos a shipped checkpoint trained or validated on: never scored by the benchmark.
TRAINING_VIDEOS = (
    "normal_driving/road_highway_640x360_30fps.mp4",
    "normal_driving/kitti_raw_2011_09_26_10fps",
    "normal_driving/camvid_0016E5_15fps",
    "normal_driving/udacity_full/project_video_1280x720_25fps.mp4",
    "normal_driving/udacity_extra/project_video_cut_1280x720_25fps.mp4",
    "normal_driving/udacity_extra/test_small1_1280x720_25fps.mp4",
    "normal_driving/udacity_extra/test_small2_1280x720_25fps.mp4",
)


def read_video(path: Path) -> tuple[list[np.ndarray], float]:
    """Every frame of a video (BGR) and its frame rate."""
    import cv2

    cap = cv2.VideoCapture(str(path))
    if not cap.isOpened():
        raise XenError(f"cannot open {path}")
    fps = cap.get(cv2.CAP_PROP_FPS)
    frames = []
    while True:
        ok, im = cap.read()
        if not ok:
            break
        frames.append(im)
    cap.release()
    return frames, float(fps)


def cut_clips(frames: list[np.ndarray], fps: float, n_frames: int = N_FRAMES, clip_fps: float = FPS,
              size: tuple[int, int] = SIZE) -> list[list[np.ndarray]]:
    """Non-overlapping ``n_frames``-frame clips at ``clip_fps`` (the nearest source frame at each step),
    resized to ``size``; the tail shorter than a clip is dropped."""
    import cv2

    duration = len(frames) / fps
    per_clip = n_frames / clip_fps
    out = []
    for k in range(int(duration // per_clip)):
        t = k * per_clip + np.arange(n_frames) / clip_fps
        idx = np.minimum(np.round(t * fps).astype(int), len(frames) - 1)
        out.append([cv2.resize(frames[i], size, interpolation=cv2.INTER_AREA) for i in idx])
    return out


def write_clip(d: Path, name: str, images: list[np.ndarray], meta: dict | None = None) -> None:
    """A normal clip: ``001.jpg ...`` (JPEG quality 92), ``labels.csv`` all 0, and ``meta.json``."""
    import cv2

    d.mkdir(parents=True, exist_ok=True)
    for i, im in enumerate(images, 1):
        cv2.imwrite(str(d / f"{i:03d}.jpg"), im, [cv2.IMWRITE_JPEG_QUALITY, 92])
    with open(d / "labels.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["clip", "frame", "label"])
        for i in range(1, len(images) + 1):
            w.writerow([name, i, 0])
    if meta is not None:
        (d / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")


def link_clip(src: Path, dst: Path, tracks: bool = False, meta: dict | None = None) -> None:
    """Link a clip folder's frames and ``labels.csv`` (and its ``tracks.csv`` if ``tracks``); write ``meta.json``."""
    dst.mkdir(parents=True, exist_ok=True)
    for p in sorted(src.iterdir()):
        if p.suffix == ".jpg" or p.name == "labels.csv" or (tracks and p.name == "tracks.csv"):
            q = dst / p.name
            if not q.exists():
                q.symlink_to(p.resolve())
    if meta is not None:
        (dst / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")


def normal_clip_name(src: Source, k: int) -> str:
    """``normal_<video stem>_<k>`` (``normal_solidWhiteRight_0``)."""
    return f"normal_{Path(src.path).stem.split('_640x')[0].split('_1280x')[0].split('_1080p')[0]}_{k}"


def build(data: Path, out: Path, say: Callable[[str], None] = print) -> dict[str, str]:
    """Write the benchmark set into ``out``; returns ``{clip: camera}`` (also written as ``out/cameras.csv``).

    Raises:
        XenError: When a source is missing from ``data``.
    """
    missing = [s.path for s in CRASHES + NORMALS if not (data / s.path).exists()]
    if missing:
        raise XenError(f"{data}: missing {', '.join(missing)} (the shared data folder, see its README)")
    cameras: dict[str, str] = {}
    for s in CRASHES:
        name = Path(s.path).name
        link_clip(data / s.path, out / name, meta={"fps": s.fps, "camera": s.camera, "source": s.path})
        cameras[name] = s.camera
    for s in NORMALS:
        frames, fps = read_video(data / s.path)
        clips = cut_clips(frames, fps)
        for k, images in enumerate(clips):
            name = normal_clip_name(s, k)
            write_clip(out / name, name, images, {"fps": FPS, "camera": s.camera, "source": s.path,
                                                  "source_seconds": [k * N_FRAMES / FPS, (k + 1) * N_FRAMES / FPS]})
            cameras[name] = s.camera
        say(f"{s.path}: {len(clips)} normal clip(s) ({len(frames) / fps:.1f} s of video), camera {s.camera}")
    with open(out / "cameras.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["clip", "camera"])
        w.writerows(sorted(cameras.items()))
    return cameras
