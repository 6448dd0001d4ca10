"""``xen track``: tracked boxes from a video or frame folder (detector + tracker front-end)."""
from __future__ import annotations

import argparse
import time

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError


def add_tracker_args(p: argparse.ArgumentParser) -> None:
    """The detector/tracker options shared by ``xen track`` and the commands that run the front-end."""
    from xen_core.cli.defaults import TRACKER_DEFAULT as DEFAULT_METHOD
    from xen_core.cli.defaults import TRACKER_METHODS as METHODS

    g = p.add_argument_group("track front-end (detector + tracker)")
    g.add_argument("--tracker", default=DEFAULT_METHOD, choices=METHODS, help="tracker of the 'trackers' library")
    g.add_argument("--detector", default=None, help="detector ONNX (default: the shipped xen_core/weights/detector.onnx)")
    g.add_argument("--tiles", type=int, default=0, choices=(0, 2),
                   help="0: detect on the whole frame; 2: also on two strips (3x the time, more small objects)")
    g.add_argument("--score-threshold", type=float, default=0.3, help="detections below this score are dropped")
    g.add_argument("--detector-threads", type=int, default=1, help="detector intra-op threads")
    g.add_argument("--detector-runtime", default="auto", choices=("auto", "onnxruntime", "openvino"),
                   help="auto: INT8 on OpenVINO where detector.int8.xml is valid, else f32 on ONNX Runtime")
    g.add_argument("--detector-precision", default="auto", choices=("auto", "f32", "int8"),
                   help="auto: the INT8 IR next to the detector when valid; f32; int8 (required)")


def build_tracker(args: argparse.Namespace, model_rate_hz: float | None):
    """A :class:`xen_core.inputs.track.Tracker` from the options of :func:`add_tracker_args`."""
    from xen_core.inputs.detect import Detector
    from xen_core.inputs.track import Tracker

    det = Detector(args.detector, threads=args.detector_threads, score_threshold=args.score_threshold,
                   tiles=args.tiles, runtime=getattr(args, "detector_runtime", "auto"),
                   precision=getattr(args, "detector_precision", "auto"))
    return Tracker(det, method=args.tracker, model_rate_hz=model_rate_hz or MODEL_RATE_HZ)


DESCRIPTION = """\
Run the shipped COCO detector (CenterNet-MobileNetV3, CPU: f32 ONNX Runtime by default, OpenVINO on
request, docs/tracking.md) and a tracker of the
'trackers' library (ByteTrack by default) on a video or a
frame folder, at the model rate, and write the tracks CSV
frame,track_id,label,x1,y1,x2,y2,score (1-based input frame numbers, pixels) that
'xen score', 'xen evaluate', 'xen bag from-video' and 'xen demo' read.

examples:
  xen track dashcam.mp4 -o dashcam.tracks.csv
  xen track ../shared/data/dad/000478 --fps 20 -o 000478.tracks.csv --tiles 2"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "track", help="detect and track road users in a video, writing tracks.csv",
        description=DESCRIPTION)
    p.add_argument("source", help="video file or frame folder: PATH[@FPS][:FIRST-LAST]")
    p.add_argument("--fps", type=float, default=None, help="frame rate of a frame folder (a video's own rate wins)")
    p.add_argument("--model-rate-hz", type=float, default=MODEL_RATE_HZ,
                   help="frames per second tracked (by stamp, as the nodes do); 0: every input frame")
    p.add_argument("-o", "--output", required=True, help="tracks CSV to write")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_tracker_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from xen_core.inputs.track import track_source

    if args.model_rate_hz < 0:
        raise XenError(f"--model-rate-hz must be >= 0, got {args.model_rate_hz}")
    model_rate_hz = args.model_rate_hz or None
    if model_rate_hz is None:  # every input frame: the tracker's clock is the input's frame rate
        from xen_core.inputs.video import parse_source, source_fps

        tracker = build_tracker(args, source_fps(parse_source(args.source, args.fps)))
    else:
        tracker = build_tracker(args, model_rate_hz)
    t0 = time.monotonic()
    rows, (w, h), n = track_source(args.source, args.output, args.fps, model_rate_hz, tracker,
                                   progress=not args.no_progress)
    dt = time.monotonic() - t0
    ids = len({r[1] for r in rows})
    print(f"xen track: {n} frames ({w}x{h}) -> {len(rows)} boxes, {ids} tracks ({args.tracker}) in {dt:.1f} s "
          f"({1e3 * dt / max(n, 1):.0f} ms/frame); wrote {args.output}")
    return 0
