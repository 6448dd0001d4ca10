"""Message <-> NumPy conversions (xen_ros.messages): images, boxes, scores, the fusion state, calibrations."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import fake_calibration as cal  # noqa: E402
from xen_ros.messages.boxes import _track_int, Boxes, boxes_to_cloud, cloud_to_boxes, detections_to_boxes  # noqa: E402
from xen_ros.messages.common import ConversionError  # noqa: E402
from xen_ros.messages.diagnostics import (diagnostic_to_scores, fusion_state_to_msg, msg_to_fusion_state,  # noqa: E402
                                          nothing_to_score, scores_to_diagnostic, ScoreValue)
from xen_ros.messages.images import compressed_to_rgb, image_to_rgb, rgb_to_compressed, rgb_to_image  # noqa: E402
from xen_core.errors import XenError  # noqa: E402
from xen_core.scores.calibration import Calibration  # noqa: E402


def test_image_encodings_and_padding(rng):
    rgb = rng.integers(0, 256, (5, 7, 3), dtype=np.uint8)
    for enc in ("rgb8", "bgr8"):
        msg = rgb_to_image(rgb, 123, "cam", enc)
        assert msg.encoding == enc and msg.header.stamp.nanosec == 123
        np.testing.assert_array_equal(image_to_rgb(msg), rgb)
    mono = image_to_rgb(rgb_to_image(rgb, encoding="mono8"))
    assert mono.shape == (5, 7, 3) and (mono[..., 0] == mono[..., 2]).all()
    # a padded step (row stride > width * 3) is honoured
    msg = rgb_to_image(rgb)
    padded = np.zeros((5, 7 * 3 + 4), np.uint8)
    padded[:, :21] = rgb.reshape(5, 21)
    msg.step, msg.data = 25, padded.tobytes()
    np.testing.assert_array_equal(image_to_rgb(msg), rgb)


def test_bad_images_raise_with_reason(rng):
    msg = rgb_to_image(rng.integers(0, 256, (4, 4, 3), dtype=np.uint8))
    msg.encoding = "yuv422"
    with pytest.raises(ConversionError) as e:
        image_to_rgb(msg)
    assert e.value.reason == "encoding"
    msg = rgb_to_image(rng.integers(0, 256, (4, 4, 3), dtype=np.uint8))
    msg.height = 40
    with pytest.raises(ConversionError) as e:
        image_to_rgb(msg)
    assert e.value.reason == "size"


def test_compressed_png_is_lossless(rng):
    rgb = rng.integers(0, 256, (6, 9, 3), dtype=np.uint8)
    np.testing.assert_array_equal(compressed_to_rgb(rgb_to_compressed(rgb, fmt="png")), rgb)
    bad = rgb_to_compressed(rgb, fmt="png")
    bad.data = b"not an image"
    with pytest.raises(ConversionError):
        compressed_to_rgb(bad)


def test_box_cloud_round_trip_and_layout():
    b = Boxes.from_pixels([(3, 10.5, 20.25, 4.0, 8.0, 0.9, 2), (7, 100.0, 50.0, 30.0, 10.0, 0.5, 1)])
    msg = boxes_to_cloud(b, 5, "cam")
    assert [f.name for f in msg.fields] == ["track_id", "x", "y", "w", "h", "score", "class_id"]
    assert msg.point_step == 28 and msg.width == 2 and len(msg.data) == 56
    # hand-decoded: the first point's x is the little-endian float32 at offset 4
    assert np.frombuffer(bytes(msg.data[4:8]), "<f4")[0] == np.float32(10.5)
    back = cloud_to_boxes(msg)
    np.testing.assert_array_equal(back.track_id, [3, 7])
    np.testing.assert_allclose(back.xywh, b.xywh)
    assert back.normalized(200, 100)[7] == [0.5, 0.5, 0.15, 0.1]
    empty = cloud_to_boxes(boxes_to_cloud(Boxes()))
    assert len(empty) == 0


def test_box_cloud_duplicates_missing_fields_short_data():
    b = Boxes.from_pixels([(1, 1, 1, 1, 1), (1, 2, 2, 2, 2), (2, 3, 3, 3, 3)])
    out = cloud_to_boxes(boxes_to_cloud(b))
    assert out.duplicates == 1 and list(out.track_id) == [1, 2] and out.xywh[0, 0] == 1
    msg = boxes_to_cloud(b)
    msg.data = bytes(msg.data[:30])
    with pytest.raises(ConversionError) as e:
        cloud_to_boxes(msg)
    assert e.value.reason == "size"
    msg = boxes_to_cloud(b)
    msg.fields = [f for f in msg.fields if f.name != "h"]
    with pytest.raises(ConversionError) as e:
        cloud_to_boxes(msg)
    assert e.value.reason == "fields"


def test_nan_box_passes_through_and_limit_keeps_most_confident():
    b = Boxes.from_pixels([(1, math.nan, 1, 1, 1, 0.1), (2, 5, 5, 2, 2, 0.9), (3, 5, 5, 2, 2, 0.5)])
    back = cloud_to_boxes(boxes_to_cloud(b))
    assert math.isnan(back.normalized(10, 10)[1][0])  # the experts' sanitiser counts it, as offline
    kept, cut = back.limit(2)
    assert cut == 1 and list(kept.track_id) == [2, 3]


def test_detections_duck_typed():
    from types import SimpleNamespace as NS

    det = lambda i, x: NS(id=i, bbox=NS(center=NS(position=NS(x=x, y=2.0), theta=0.0), size_x=4.0, size_y=6.0),
                          results=[NS(hypothesis=NS(class_id="3", score=0.7))])
    b = detections_to_boxes(NS(detections=[det("12", 1.0), det("car-a", 5.0)]))
    assert b.track_id[0] == 12 and b.class_id[0] == 3 and b.score[0] == 0.7
    assert b.track_id[1] == _track_int("car-a") >= 0
    np.testing.assert_array_equal(b.xywh[1], [5.0, 2.0, 4.0, 6.0])


def test_scores_round_trip_exact():
    v = 0.1 + 0.2  # not representable in few digits
    msg = scores_to_diagnostic(1_500_000_000, "cam", {"ffp": ScoreValue(v, 1.25, True),
                                                         "str": ScoreValue(None)})
    assert [s.name for s in msg.status] == ["xen/ffp", "xen/str"]
    from diagnostic_msgs.msg import DiagnosticStatus

    assert msg.status[0].level == DiagnosticStatus.WARN and msg.status[1].level == DiagnosticStatus.OK
    vals = {kv.key: kv.value for kv in msg.status[1].values}
    assert vals["valid"] == "false"
    stamp, scores = diagnostic_to_scores(msg)
    assert stamp == 1_500_000_000 and scores == {"ffp": v, "str": None}
    assert nothing_to_score(msg) == () and msg.status[1].message == "no score"


def test_nothing_to_score_only_on_a_column_without_a_score():
    msg = scores_to_diagnostic(0, "cam", {"int": ScoreValue(None, nothing_to_score=True),
                                          "beh": ScoreValue(0.5, nothing_to_score=True)})
    vals = [{kv.key: kv.value for kv in s.values} for s in msg.status]
    assert vals[0]["nothing_to_score"] == "true" and "nothing_to_score" not in vals[1]
    assert msg.status[0].message == "nothing to score" and nothing_to_score(msg) == ("int",)
    assert diagnostic_to_scores(msg)[1] == {"int": None, "beh": 0.5}


def test_fusion_state_round_trip():
    from xen_core.fusion.kalman import FusionStep

    step = FusionStep(0.5, 0.25, True, {"ffp": 1.0, "int": -0.5}, {"ffp": 2.0, "int": None}, ("ffp",))
    stamp, st = msg_to_fusion_state(fusion_state_to_msg(7, "cam", step, False, ["interaction"]))
    assert stamp == 7 and st["score"] == 0.5 and st["alarm"] is False and st["alarm_raw"] is True
    assert st["x_int"] == -0.5 and math.isnan(st["norm_int"]) and st["contributed"] == ("ffp",)
    assert st["missing"] == ("interaction",) and st["nothing_to_score"] == ()
    _, st = msg_to_fusion_state(fusion_state_to_msg(7, "cam", step, False, nothing_to_score=("int", "beh")))
    assert st["nothing_to_score"] == ("int", "beh") and st["health"] == "ok"


def test_heartbeat_state_round_trip():
    from diagnostic_msgs.msg import DiagnosticStatus

    m = fusion_state_to_msg(7, "cam", None, True, ("scene",), health="blind", stale=("scene",),
                               columns=("ffp", "str"), threshold=1.25)
    assert m.status[0].level == DiagnosticStatus.ERROR
    stamp, st = msg_to_fusion_state(m)
    assert stamp == 7 and st["fused"] is False and st["health"] == "blind" and st["alarm"] is True
    assert np.isnan(st["score"]) and np.isnan(st["x_ffp"]) and st["threshold"] == 1.25
    assert st["contributed"] == () and st["missing"] == ("scene",) and st["stale"] == ("scene",)
    with pytest.raises(XenError):
        fusion_state_to_msg(7, "cam", None, False, health="fine")


def test_calibration_message_round_trip():
    from std_msgs.msg import String

    from xen_ros.messages.calibration import calibration_to_msg, msg_to_calibration

    m = calibration_to_msg(cal(), ("ffp", "str"))
    back = msg_to_calibration(m)
    assert set(back.columns) == {"ffp", "str"} and back.columns["ffp"] == cal().columns["ffp"]
    # every low-pass setting travels with the columns (without the start, online would differ from offline)
    import dataclasses

    lp = dataclasses.replace(cal(), cutoff_hz=1.0, lowpass_start="steady")
    back = msg_to_calibration(calibration_to_msg(lp, ("ffp",)))
    assert (back.cutoff_hz, back.lowpass_start, back.alpha) == (1.0, "steady", lp.alpha)
    assert back.model_rate_hz == lp.model_rate_hz
    # the model rate travels as model_rate_hz; an older publisher's "fs" is read under that name
    d = json.loads(calibration_to_msg(lp, ("ffp",)).data)
    assert "fs" not in d and d["model_rate_hz"] == lp.model_rate_hz
    d["fs"] = 20.0
    del d["model_rate_hz"]
    assert msg_to_calibration(String(data=json.dumps(d))).model_rate_hz == 20.0
    with pytest.raises(ConversionError) as e:
        msg_to_calibration(String(data="{not json"))
    assert e.value.reason == "calibration"
    with pytest.raises(ConversionError):
        msg_to_calibration(String(data='{"columns": {"zzz": {}}}'))
    with pytest.raises(XenError):
        calibration_to_msg(Calibration({"ffp": cal().columns["ffp"]}), ("ffp", "str"))
