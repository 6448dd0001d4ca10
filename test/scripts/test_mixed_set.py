"""scripts/make_mixed_set.py: normal clips cut to the DAD shape (100 frames, 20 fps, 640x360), labels all 0."""
import importlib.util
from pathlib import Path

import numpy as np

from xen_core.eval.datasets import load_clips

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "make_mixed_set.py"


def _module():
    spec = importlib.util.spec_from_file_location("make_mixed_set", SCRIPT)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def test_cut_clips_resamples_to_the_dad_shape(tmp_path):
    m = _module()
    frames = [np.full((90, 160, 3), i % 256, np.uint8) for i in range(330)]  # 11 s at 30 fps
    clips = m.cut_clips(frames, 30.0)
    assert len(clips) == 2  # two non-overlapping 5 s clips
    assert all(len(c) == 100 and c[0].shape == (360, 640, 3) for c in clips)
    # 20 fps from 30 fps: source frames 0, 2, 3, 5, 6, ... (nearest at each 1/20 s)
    assert [int(c[0, 0, 0]) for c in clips[0][:5]] == [0, 2, 3, 4, 6]
    assert int(clips[1][0][0, 0, 0]) == 150  # the second clip starts at 5 s
    m.write_clip(tmp_path / "normal_x_0", "normal_x_0", clips[0])
    (c,) = load_clips(tmp_path, 20.0)
    assert c.name == "normal_x_0" and c.fps == 20.0 and len(c.labels.frames) == 100 and not c.labels.labels.any()
