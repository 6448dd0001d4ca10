#!/usr/bin/env python3
"""INT8 post-training quantisation of the track front-end's detector with ``nncf`` (OpenVINO backend).

Reads frames of **non-reserved normal-driving clips** only (:data:`CALIBRATION_CLIPS`; never ``dad/``, never a
held-out clip: the script refuses them), at ``--rate`` Hz, resizes each to the detector input exactly as
:meth:`xen_core.inputs.detect.Detector.infer` does, and runs ``nncf.quantize`` (default preset: symmetric INT8
weights and activations) on the ONNX model read by OpenVINO. The peak decoding of the graph (max-pool,
top-k, gathers) has no quantizable op; the output head convolutions are kept f32 by default
(``--keep-head-f32``) because the score is read off them. Writes ``detector.int8.xml`` + ``.bin`` next to the
ONNX file (:func:`xen_core.inputs.detect.int8_path`), recording the SHA-256 of the ONNX file it came from
(rt_info ``xen_detector_sha256``), which :class:`~xen_core.inputs.detect.Detector` checks before using it.

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/quantize_detector.py          # the shipped detector.onnx
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from xen_core.errors import XenError  # noqa: E402
from xen_core.inputs.detect import DEFAULT_MODEL, INT8_KEY, file_sha256, int8_path  # noqa: E402
from xen_core.inputs.video import iter_frames  # noqa: E402

#: Calibration clips (relative to the shared data folder): normal driving, none of them reserved.
CALIBRATION_CLIPS: tuple[tuple[str, float | None], ...] = (
    ("normal_driving/road_highway_640x360_30fps.mp4", None),
    ("normal_driving/udacity_extra/test_small1_1280x720_25fps.mp4", None),
    ("normal_driving/kitti_raw_2011_09_26_10fps", 10.0),
)
#: Reserved for the held-out evaluation: never calibrated on.
HELD_OUT = ("solidWhiteRight", "driving_highway_640x360_24fps", "night_rural_1080p_30fps")
#: ONNX node-name patterns of the detector's output heads (kept f32 with ``--keep-head-f32``).
HEAD_PATTERNS = (".*CenternetHead/centernet_cls_output.*", ".*CenternetHead/centernet_wh_output.*")


def calibration_frames(data: Path, input_hw: tuple[int, int], per_clip: int, read_rate_hz: float) -> list[np.ndarray]:
    """Detector inputs ``(1, H, W, 3)`` float32 of the first ``per_clip`` frames at ``read_rate_hz`` of each clip."""
    out = []
    for rel, fps in CALIBRATION_CLIPS:
        if "dad" in Path(rel).parts or any(h in rel for h in HELD_OUT):
            raise XenError(f"{rel}: a DAD or held-out clip cannot be a calibration clip")
        src = data / rel
        if not src.exists():
            raise XenError(f"calibration clip {src} not found (--data)")
        for k, fr in enumerate(iter_frames(src, fps, read_rate_hz)):
            if k >= per_clip:
                break
            img = cv2.resize(fr.image, (input_hw[1], input_hw[0]), interpolation=cv2.INTER_LINEAR)
            out.append(img.astype(np.float32)[None])
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default=str(DEFAULT_MODEL), help="detector ONNX (default: the shipped one)")
    p.add_argument("--data", default=str(ROOT.parent / "shared" / "data"), help="shared data folder")
    p.add_argument("--per-clip", type=int, default=100, help="calibration frames per clip")
    p.add_argument("--rate", type=float, default=2.0, help="frames per second read from each clip")
    p.add_argument("--keep-head-f32", action=argparse.BooleanOptionalAction, default=True,
                   help="keep the output head convolutions f32")
    p.add_argument("--output", default=None, help="IR to write (default: next to the model)")
    args = p.parse_args(argv)
    import nncf
    import openvino as ov

    model_path = Path(args.model)
    model = ov.Core().read_model(str(model_path))
    shape = [int(d) for d in model.inputs[0].get_shape()]
    t0 = time.time()
    data = calibration_frames(Path(args.data), (shape[1], shape[2]), args.per_clip, args.rate)
    kw = {}
    if args.keep_head_f32:
        kw["ignored_scope"] = nncf.IgnoredScope(patterns=list(HEAD_PATTERNS), validate=False)
    q = nncf.quantize(model, nncf.Dataset(data), subset_size=len(data), **kw)
    q.set_rt_info(file_sha256(model_path), INT8_KEY)
    out = Path(args.output) if args.output else int8_path(model_path)
    ov.save_model(q, str(out), compress_to_fp16=False)
    print(f"wrote {out} (+ .bin): INT8 from {len(data)} frames of {len(CALIBRATION_CLIPS)} normal clips "
          f"(head {'f32' if args.keep_head_f32 else 'int8'}), {time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except XenError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
