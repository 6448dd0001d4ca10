"""Reading frame folders and videos at the model rate (xen_core.inputs.video)."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.inputs.video import iter_frames, parse_source, read_clip, source_fps


def _folder(tmp_path: Path, n: int, start: int = 1, name: str = "clipA") -> Path:
    d = tmp_path / name
    d.mkdir()
    for i in range(start, start + n):
        img = np.full((24, 32, 3), (i * 7) % 256, np.uint8)
        img[0, 0] = (255, 0, 0)  # red pixel in RGB: checks the BGR->RGB conversion
        cv2.imwrite(str(d / f"{i:03d}.png"), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    return d


def _video(tmp_path: Path, n: int, fps: float, name: str = "drive.avi") -> Path:
    p = tmp_path / name
    w = cv2.VideoWriter(str(p), cv2.VideoWriter_fourcc(*"MJPG"), fps, (32, 24))
    assert w.isOpened()
    for i in range(n):
        w.write(np.full((24, 32, 3), i * 4, np.uint8))
    w.release()
    return p


def test_folder_resampled_by_stamp_keeps_file_numbers(tmp_path):
    d = _folder(tmp_path, 30)
    frames = read_clip(d, fps=30, model_rate_hz=10)
    assert [f.index for f in frames] == list(range(1, 31, 3))
    assert np.allclose([f.stamp for f in frames], [(n - 1) / 30 for n in range(1, 31, 3)])
    assert frames[0].image.dtype == np.uint8 and frames[0].image.shape == (24, 32, 3)
    assert tuple(frames[0].image[0, 0]) == (255, 0, 0)


def test_folder_15fps_to_10hz_alternates(tmp_path):
    d = _folder(tmp_path, 13)
    # stamps k/15; the 10 Hz grid 0, .1, .2, ... keeps 0, 2/15, 3/15, 5/15, 6/15, ...
    assert [f.index for f in iter_frames(d, fps=15)] == [1, 3, 4, 6, 7, 9, 10, 12, 13]


def test_rate_none_keeps_every_frame(tmp_path):
    d = _folder(tmp_path, 5, start=7)
    assert [f.index for f in iter_frames(d, fps=20, model_rate_hz=None)] == [7, 8, 9, 10, 11]


def test_spec_fps_and_range(tmp_path):
    d = _folder(tmp_path, 40)
    src = parse_source(f"{d}@20:11-30")
    assert (src.fps, src.first, src.last, src.clip) == (20.0, 11, 30, "clipA")
    nums = [f.index for f in iter_frames(src)]
    assert nums == list(range(11, 31, 2))
    assert parse_source(str(d), 5.0).fps == 5.0


def test_video_numbers_are_one_based_and_own_fps_wins(tmp_path):
    v = _video(tmp_path, 50, 25)
    assert source_fps(parse_source(v, fps=99)) == pytest.approx(25)
    frames = read_clip(v, fps=99, model_rate_hz=10)
    # 25 -> 10 Hz: stamps (n-1)/25 against the 0.1 s grid with a quarter-period (0.025 s)
    # tolerance: frame 3 (0.08 s) is due for 0.1, frame 6 (0.2), frame 8 (0.28 s) for 0.3, ...
    nums = [f.index for f in frames]
    assert nums[:5] == [1, 3, 6, 8, 11]
    assert len(nums) == 20
    assert parse_source(v).clip == "drive"
    assert [f.index for f in iter_frames(f"{v}:10-20", model_rate_hz=None)] == list(range(10, 21))


def test_errors(tmp_path):
    with pytest.raises(XenError, match="no such file"):
        read_clip(tmp_path / "missing", fps=10)
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(XenError, match="no image files"):
        read_clip(empty, fps=10)
    d = _folder(tmp_path, 3)
    with pytest.raises(XenError, match="no frame rate known"):
        read_clip(d)
    bad = tmp_path / "broken.mp4"
    bad.write_bytes(b"\x00not a video" * 100)
    with pytest.raises(XenError, match="video"):
        read_clip(bad, fps=10)
    txt = tmp_path / "notes.txt"
    txt.write_text("hello")
    with pytest.raises(XenError, match="not a video"):
        read_clip(txt, fps=10)
    with pytest.raises(XenError, match="no frames in the range"):
        read_clip(f"{d}@10:50-60")
    with pytest.raises(XenError, match="empty"):
        parse_source(f"{d}@10:9-3")
