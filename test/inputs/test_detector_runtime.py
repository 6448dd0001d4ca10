"""Runtime / precision choice of the track front-end's detector: ONNX Runtime f32 (shipped ``auto``),
OpenVINO f32, and an INT8 IR (``scripts/quantize_detector.py``) accepted only when it belongs to the model."""
from __future__ import annotations

import shutil

import numpy as np
import pytest

pytest.importorskip("onnxruntime", reason="onnxruntime not installed")

from xen_core.errors import XenError  # noqa: E402
from xen_core.inputs.detect import (DEFAULT_MODEL, INT8_KEY, Detections, Detector,  # noqa: E402
                                    detection_agreement, file_sha256, int8_path)

#: Tolerance of another runtime / precision against ONNX Runtime f32 (docs/runtime.md, detector).
MATCHED_MIN, DRIFT_P99_MAX = 0.95, 0.05


def normal_frames(shared_data, n: int) -> list[np.ndarray]:
    """``n`` frames at 10 Hz of a non-reserved normal-driving clip (never DAD, never a held-out clip)."""
    from xen_core.inputs.video import iter_frames

    src = shared_data / "normal_driving" / "udacity_extra" / "project_video_cut_1280x720_25fps.mp4"
    if not src.is_file():
        pytest.skip(f"{src} not found")
    return [f.image for _, f in zip(range(n), iter_frames(src, None, 10.0))]


def test_agreement_counts_by_hand():
    a = Detections(np.array([[0, 0, 10, 10], [20, 20, 30, 30.]]), np.array([0.9, 0.5]), np.array([2, 2]))
    # first box shifted by 2 px (IoU 80/120 = 0.667 < 0.7: unmatched), second equal with score 0.45
    b = Detections(np.array([[2, 0, 12, 10], [20, 20, 30, 30.]]), np.array([0.8, 0.45]), np.array([2, 2]))
    r = detection_agreement([a], [b], 0.7)
    assert (r["ref_boxes"], r["other_boxes"], r["matched"]) == (2, 2, 1)
    assert r["matched_fraction"] == 0.5 and r["score_drift_max"] == pytest.approx(0.05)
    assert detection_agreement([a], [b], 0.6)["matched"] == 2


def test_auto_is_onnxruntime_f32_without_an_int8_ir(tmp_path):
    model = tmp_path / "det.onnx"
    shutil.copy(DEFAULT_MODEL, model)
    assert Detector(model).runtime == "onnxruntime"
    assert Detector(model, precision="f32").runtime == "onnxruntime"
    with pytest.raises(XenError, match="no INT8 model"):
        Detector(model, precision="int8")
    with pytest.raises(XenError, match="needs runtime openvino"):
        Detector(model, runtime="onnxruntime", precision="int8")
    with pytest.raises(XenError, match="unknown detector runtime"):
        Detector(model, runtime="tensorrt")


def test_int8_ir_used_only_when_it_belongs_to_the_model(tmp_path):
    ov = pytest.importorskip("openvino", reason="openvino not installed")
    model = tmp_path / "det.onnx"
    shutil.copy(DEFAULT_MODEL, model)
    ir = ov.Core().read_model(str(model))  # an f32 IR stands in for the INT8 one: the key check is the same
    ir.set_rt_info("0" * 64, INT8_KEY)
    ov.save_model(ir, str(int8_path(model)), compress_to_fp16=False)
    assert Detector(model).runtime == "onnxruntime"  # foreign key: f32 on ONNX Runtime
    with pytest.raises(XenError, match="quantized from another detector"):
        Detector(model, precision="int8")
    ir.set_rt_info(file_sha256(model), INT8_KEY)
    ov.save_model(ir, str(int8_path(model)), compress_to_fp16=False)
    assert Detector(model).runtime == "openvino"  # the IR at hand (no FakeQuantize: not reported as int8)
    assert Detector(model, precision="f32").runtime == "onnxruntime"


def test_openvino_f32_within_tolerance_of_onnxruntime(shared_data):
    pytest.importorskip("openvino", reason="openvino not installed")
    frames = normal_frames(shared_data, 12)
    ref, ov = Detector(runtime="onnxruntime", precision="f32"), Detector(runtime="openvino", precision="f32")
    assert ov.runtime == "openvino"
    r = detection_agreement([ref.detect(f) for f in frames], [ov.detect(f) for f in frames], 0.7)
    assert r["ref_boxes"] >= 12, r  # the clip has road users: the check is not vacuous
    assert r["matched_fraction"] >= 0.99 and r["score_drift_max"] < 1e-3, r


def test_shipped_int8_detector_within_tolerance_of_f32(shared_data):
    """The gate an INT8 detector must pass to be shipped (none is: measured slower than f32 on the 2-core
    AVX2 target, and 52 % of the f32 boxes matched at IoU 0.7; docs/runtime.md)."""
    if not int8_path(DEFAULT_MODEL).is_file():
        pytest.skip("no INT8 detector shipped (measured slower than f32 and out of tolerance: docs/runtime.md)")
    pytest.importorskip("openvino", reason="openvino not installed")
    frames = normal_frames(shared_data, 40)
    ref, q = Detector(precision="f32"), Detector(precision="int8")
    r = detection_agreement([ref.detect(f) for f in frames], [q.detect(f) for f in frames], 0.7)
    assert r["matched_fraction"] >= MATCHED_MIN and r["score_drift_p99"] <= DRIFT_P99_MAX, r
