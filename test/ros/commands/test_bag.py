"""``xen bag``'s command line: ``--wait-for-subscribers TOPIC=N`` values and ``xen bag info``."""
from __future__ import annotations

import json

import numpy as np
import pytest

from xen_core.errors import XenError
from xen_ros.commands.bag import parse_subscribers


def test_parse_subscribers():
    assert parse_subscribers(["tracks=2", "/camera/image_raw=3"]) == {"tracks": 2, "/camera/image_raw": 3}
    for bad in ("tracks", "tracks=0", "=2", "tracks=x"):
        with pytest.raises(XenError, match="TOPIC=N"):
            parse_subscribers([bad])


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
