"""A clip given as one video with meta.json labels is labelled on the video's own frame numbers (1-based)."""
import json

import cv2
import numpy as np

from xen_core.eval.datasets import load_clips
from xen_core.inputs.video import iter_frames


def test_video_clip_with_meta_labels_uses_the_video_frame_numbers(tmp_path):
    d = tmp_path / "clip"
    d.mkdir()
    w = cv2.VideoWriter(str(d / "v.mp4"), cv2.VideoWriter_fourcc(*"mp4v"), 10.0, (32, 16))
    for i in range(10):
        w.write(np.full((16, 32, 3), 20 * i, np.uint8))
    w.release()
    (d / "meta.json").write_text(json.dumps({"anomaly_start": 8, "anomaly_end": 11, "fps": 10}))
    (c,) = load_clips(tmp_path)
    frames = [f.index for f in iter_frames(c.frames, c.fps, 10.0)]
    assert list(c.labels.frames) == frames == list(range(1, 11))
    assert list(c.labels.frames[c.labels.labels == 1]) == [8, 9, 10]
