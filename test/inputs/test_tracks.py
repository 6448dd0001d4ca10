"""Tracks readers, box sanitising and the streaming track buffer."""
from __future__ import annotations

import json

import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.examples import synthetic_clip
from xen_core.inputs.tracks import TrackBuffer, clip_name, parse_image_size, read_tracks, sanitize_boxes, split_clips


def test_kitti_reader_skips_dontcare_and_normalises(tmp_path):
    p = tmp_path / "0007.txt"
    p.write_text(
        "0 -1 DontCare -1 -1 -10 219.3 188.4 245.5 218.5 -1000 -1000 -1000 -10 -1 -1 -1\n"
        "0 0 Car 0 0 -1.79 100 50 300 150 2 1.8 4.4 -4.5 1.8 13.4 -2.1\n"
        "2 0 Car 0 0 -1.79 110 50 310 150 2 1.8 4.4 -4.5 1.8 13.4 -2.1\n"
        "2 3 Pedestrian 0 0 0 0 0 1242 375 2 1.8 4.4 -4.5 1.8 13.4 -2.1\n")
    clips = read_tracks(p, "kitti")
    clip = clips["0007"]
    assert clip.image_size == (1242, 375) and clip.fps == 10.0
    assert set(clip.boxes) == {0, 2}
    np.testing.assert_allclose(clip.boxes[0][0], [200 / 1242, 100 / 375, 200 / 1242, 100 / 375])
    np.testing.assert_allclose(clip.boxes[2][3], [0.5, 0.5, 1.0, 1.0])
    assert clip.labels == {0: "Car", 3: "Pedestrian"}
    # frame 1 has no box but is inside the range and is yielded empty
    assert [(f, sorted(b)) for f, b in clip.iter_frames()] == [(0, [0]), (1, []), (2, [0, 3])]


def test_csv_reader_needs_image_size_and_checks_columns(tmp_path):
    d = tmp_path / "000478"
    d.mkdir()
    p = d / "tracks.csv"
    p.write_text("frame,track_id,label,x1,y1,x2,y2,score\n1,1,car,64,36,128,72,0.9\n1,-1,car,0,0,1,1,0.1\n"
                 "3,1,car,64,36,128,72,0.9\n")
    with pytest.raises(XenError, match="image-size"):
        read_tracks(p, "csv")
    clip = read_tracks(p, "csv", "640x360")["000478"]  # DAD layout: folder name, not "tracks"
    np.testing.assert_allclose(clip.boxes[1][1], [0.15, 0.15, 0.1, 0.1])
    assert list(clip.boxes) == [1, 3]
    bad = tmp_path / "bad.csv"
    bad.write_text("frame,track_id,x1,y1,x2\n1,1,0,0,1\n")
    with pytest.raises(XenError, match="missing column.*y2"):
        read_tracks(bad, "csv", (640, 360))
    nan = tmp_path / "nan.csv"
    nan.write_text("frame,track_id,label,x1,y1,x2,y2,score\n1,1,car,nan,0,1,1,1\n")
    with pytest.raises(XenError, match="not a finite"):
        read_tracks(nan, "csv", (640, 360))
    empty = tmp_path / "empty.csv"
    empty.write_text("frame,track_id,label,x1,y1,x2,y2,score\n")
    with pytest.raises(XenError, match="empty clip"):
        read_tracks(empty, "csv", (640, 360))
    with pytest.raises(XenError, match="no such"):
        read_tracks(tmp_path / "missing.csv", "csv", (640, 360))
    with pytest.raises(XenError, match="WxH"):
        parse_image_size("640by360")


def test_dota_reader(tmp_path):
    d = {"video_name": "abc_000001", "num_frames": 3, "labels": [
        {"frame_id": 0, "objects": []},
        {"frame_id": 1, "objects": [{"obj_track_id": 5, "bbox": [640, 360, 1280, 720], "category": "car"}]},
        {"frame_id": 2, "objects": []}]}
    p = tmp_path / "x.json"
    p.write_text(json.dumps(d))
    clip = read_tracks(p, "dota")["abc_000001"]
    assert clip.image_size == (1280, 720)
    np.testing.assert_allclose(clip.boxes[1][5], [0.75, 0.75, 0.5, 0.5])
    assert [f for f, _ in clip.iter_frames()] == [0, 1, 2]


def test_real_formats(shared_data):
    k = read_tracks(shared_data / "kitti_tracking/label_02/0000.txt", "kitti")["0000"]
    assert k.first_frame == 0 and k.last_frame == 153
    assert all(0 < b[2] <= 1 and 0 < b[3] <= 1 for fr in k.boxes.values() for b in fr.values())
    dota = sorted((shared_data / "dota/annotations_sample").glob("*.json"))
    clips = read_tracks(dota, "dota")
    assert "J-j5eIHg8I0_001654" in clips
    c = clips["J-j5eIHg8I0_001654"]
    assert 37 in c.boxes[21] and not c.boxes[20]
    ego = clips["0RJPQ_97dcs_000199"]  # an ego clip without any annotated object is a valid, empty clip
    assert len(list(ego.iter_frames())) == 107 and not any(ego.boxes.values())
    dad = read_tracks(shared_data / "dad/000478/tracks.csv", "csv", "640x360", fps=20)["000478"]
    kept = [f for f, _ in dad.iter_frames(model_rate_hz=10)]
    assert kept[:3] == [1, 3, 5]  # 20 fps -> 10 Hz keeps every other frame, by stamp


def test_sanitize_counts_each_reason():
    clean, bad = sanitize_boxes({1: [0.5, 0.5, 0.1, 0.1], 2: [np.nan, 0.5, 0.1, 0.1], 3: [0.5, 0.5, 0.0, 0.1],
                                 4: [1.2, 0.5, 0.1, 0.1], 5: [0.5, 0.5, 0.1], 6: [0.98, 0.5, 0.1, 0.1],
                                 7: [0.5, 0.5, 0.1, -1], 8: [0.5, np.inf, 0.1, 0.1]})
    assert sorted(clean) == [1, 6]  # 6 is truncated by the border but overlaps the image
    assert bad == {"nonfinite": 2, "nonpositive_size": 2, "out_of_image": 1, "malformed": 1}


def test_track_buffer_lost_and_dropped():
    buf = TrackBuffer(history=3, max_lost=2)
    b = [0.5, 0.5, 0.1, 0.1]
    u = buf.update({1: b, 2: b})
    assert u.new == [1, 2] and u.lost == [] and u.step == 0
    u = buf.update({1: b, 2: [np.nan] * 4})  # a bad box is dropped and counted, and 2 is lost
    assert u.lost == [2] and u.bad == {"nonfinite": 1} and buf.bad_boxes == 1
    assert buf.steps_lost(2) == 1 and buf.present() == [1]
    u = buf.update({1: b})
    assert u.lost == [] and u.dropped == [] and buf.steps_lost(2) == 2
    u = buf.update({1: b})
    assert u.dropped == [2] and buf.tracks() == [1]
    u = buf.update({1: b, 2: b})
    assert u.new == [2]  # back after being dropped: a new track
    assert buf.window(1, 3).shape == (3, 4) and buf.window(2, 3) is None and buf.window(1, 4) is None
    buf.reset()
    assert buf.tracks() == [] and buf.bad_boxes == 1


def test_track_buffer_gap_continues_track():
    buf = TrackBuffer(history=5, max_lost=3)
    b = [0.5, 0.5, 0.1, 0.1]
    buf.update({1: b})
    buf.update({})
    u = buf.update({1: b})
    assert u.new == [] and buf.first_seen[1] == 0
    assert buf.window(1, 2) is None  # not present at every step of the window


def test_split_and_synthetic():
    tr, va = split_clips(["a", "b", "c", "d", "e", "f", "g"], 0.3, seed=0)
    assert len(va) == 2 and sorted(tr + va) == list("abcdefg") and not set(tr) & set(va)
    assert split_clips(["a", "b"], 0.3, 0) == (["a", "b"], [])
    c1, c2 = synthetic_clip(seed=3), synthetic_clip(seed=3)
    assert all(np.array_equal(c1.boxes[f][t], c2.boxes[f][t]) for f in c1.boxes for t in c1.boxes[f])
    assert clip_name(__import__("pathlib").Path("/x/000478/tracks.csv")) == "000478"


def test_csv_tracks_keep_the_same_frames_as_the_images(tmp_path):
    """A track that starts late is resampled on the clip's image clock (frame 1 = t 0), as online."""
    from xen_core.inputs.timing import RateSubsampler
    from xen_core.inputs.tracks import read_tracks

    p = tmp_path / "clip.csv"
    p.write_text("frame,track_id,label,x1,y1,x2,y2,score\n"
                 + "".join(f"{f},1,car,10,10,20,20,0.9\n" for f in range(4, 60)))
    clip = read_tracks(p, "csv", (100, 100), 25.0)["clip"]
    kept = [f for f, _ in clip.iter_frames(25.0, 10.0)]
    sub = RateSubsampler(10.0)
    images = [n for n in range(1, 60) if sub.update((n - 1) / 25.0)]  # what video.iter_frames keeps
    assert kept == images and kept[0] == 1
