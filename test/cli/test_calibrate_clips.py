"""Issue 20, the small tools: ``xen track`` writes LF, ``xen calibrate --clips`` runs the track front-end for
clips without tracks, ``xen bag info``."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from xen_core.cli import main


def test_tracks_csv_has_lf_line_ends(tmp_path):
    from xen_core.inputs.track import write_tracks_csv

    p = tmp_path / "t.csv"
    write_tracks_csv([(1, 3, "car", 1.0, 2.0, 3.0, 4.0, 0.9), (2, 3, "car", 1.5, 2.0, 3.0, 4.0, 0.8)], p)
    data = p.read_bytes()
    assert b"\r" not in data and data.count(b"\n") == 3, data


class _Stop(Exception):
    pass


def _clip_dir(tmp: Path) -> Path:
    import cv2

    d = tmp / "clips" / "c1"
    d.mkdir(parents=True)
    for k in range(3):
        cv2.imwrite(str(d / f"{k + 1:03d}.png"), np.full((36, 64, 3), 40 * k, np.uint8))
    (d / "meta.json").write_text(json.dumps({"fps": 10.0}))
    return d.parent


@pytest.mark.parametrize("experts,tracks,expect", [("interaction,behavior", [], True), ("scene", [], False),
                                                    ("interaction", ["--tracks", "given"], False)])
def test_calibrate_clips_runs_the_front_end_for_clips_without_tracks(tmp_path, monkeypatch, experts, tracks,
                                                                     expect):
    import xen_core.cli.calibrate as cal
    import xen_core.eval.datasets as ds

    calls = []

    def fake_auto(clips, folder, rate=10.0, tracker=None, say=print):
        calls.append((Path(folder), [c.name for c in clips if c.tracks is None]))
        for c in clips:
            if c.tracks is None:
                c.tracks = Path(folder) / f"{c.name}.tracks.csv"
        return [c.name for c in clips]

    def fake_score(clips, args, auto_tracks=None):
        raise _Stop([c.tracks for c in clips])

    monkeypatch.setattr(ds, "add_auto_tracks", fake_auto)
    monkeypatch.setattr(cal, "_score_clips", fake_score)
    out = tmp_path / "cal.json"
    with pytest.raises(_Stop) as e:
        main(["calibrate", "--clips", str(_clip_dir(tmp_path)), "--experts", experts, "-o", str(out), *tracks])
    (got,) = e.value.args
    if expect:
        assert calls == [(tmp_path / "cal.tracks", ["c1"])]
        assert got == [tmp_path / "cal.tracks" / "c1.tracks.csv"]
    else:
        assert calls == [] and got == [None]


def test_bag_info(tmp_path, capsys):
    pytest.importorskip("rosbags")
    import cv2

    frames = tmp_path / "f"
    frames.mkdir()
    for k in range(5):
        cv2.imwrite(str(frames / f"{k + 1:03d}.png"), np.full((36, 64, 3), 30 * k, np.uint8))
    (tmp_path / "tracks.csv").write_text("frame,track_id,label,x1,y1,x2,y2,score\n1,1,car,1,2,11,12,0.9\n"
                                         "3,1,car,2,2,12,12,0.9\n")
    from xen_ros.cli import main as xmain

    assert xmain(["bag", "from-video", str(frames), "--fps", "10", "--tracks", str(tmp_path / "tracks.csv"),
                  "-o", str(tmp_path / "bag")]) == 0
    capsys.readouterr()
    assert xmain(["bag", "info", str(tmp_path / "bag"), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    topics = {t["topic"]: t for t in info["topics"]}
    assert {k: v["count"] for k, v in topics.items()} == {"/camera/image_raw": 5, "/camera/camera_info": 5,
                                                          "/tracks": 5}
    assert topics["/tracks"]["type"] == "sensor_msgs/msg/PointCloud2"
    assert info["camera"] == [64, 36] and info["duration_s"] == pytest.approx(0.4)
    assert topics["/camera/image_raw"]["rate_hz"] == pytest.approx(10.0)
    assert info["custom_data"]["xen.fps"] in ("10.0", 10.0)
    assert xmain(["bag", "info", str(tmp_path / "bag")]) == 0
    text = capsys.readouterr().out
    assert "/camera/image_raw" in text and "64x36" in text and "10.00 Hz" in text
    assert xmain(["bag", "info", str(tmp_path / "nope")]) != 0
    assert "no such bag" in capsys.readouterr().err
