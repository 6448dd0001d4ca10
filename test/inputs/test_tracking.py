"""Track front-end: detector (ONNX, onnxruntime), tracker (``trackers`` library), ``xen track``."""
from __future__ import annotations

import csv
from pathlib import Path

import cv2
import numpy as np
import pytest

pytest.importorskip("onnxruntime", reason="onnxruntime not installed")
pytest.importorskip("trackers", reason="trackers not installed")

from xen_core.errors import XenError  # noqa: E402
from xen_core.inputs.detect import COCO_LABELS, DEFAULT_MODEL, Detections, Detector, box_iou, nms, view_windows  # noqa: E402
from xen_core.inputs.track import METHODS, Tracker, normalized_boxes, rows_for_frame, write_tracks_csv  # noqa: E402


# ------------------------------------------------------------------------------------------------ geometry
def test_box_iou_hand_computed():
    a = np.array([[0, 0, 10, 10]])
    b = np.array([[5, 5, 15, 15], [0, 0, 10, 10], [20, 20, 30, 30], [0, 0, 10, 5]])
    # overlap 5x5 = 25, union 100 + 100 - 25 = 175; identical; disjoint; half inside: 50 / 100
    np.testing.assert_allclose(box_iou(a, b), [[25 / 175, 1.0, 0.0, 0.5]])


def test_nms_keeps_best_first_per_class_or_across_classes():
    xyxy = np.array([[0, 0, 10, 10], [1, 0, 11, 10], [0, 0, 10, 10], [50, 50, 60, 60]], float)
    score = np.array([0.6, 0.9, 0.8, 0.5])
    cls = np.array([2, 2, 0, 2])
    # box 1 (0.9) suppresses box 0 (IoU 90/110 = 0.82, same class); box 2 is another class; box 3 is apart.
    assert nms(xyxy, score, cls, 0.5).tolist() == [1, 2, 3]
    assert nms(xyxy, score, cls, 0.9).tolist() == [1, 2, 0, 3]
    # class-agnostic (the detector's choice): box 1 also suppresses box 2 (IoU 0.82)
    assert nms(xyxy, score, None, 0.5).tolist() == [1, 3]


def test_view_windows_hand_computed():
    assert view_windows(640, 360, 0) == [(0, 0, 640, 360)]
    # strips of 320 px widened by 0.1 * 640 / 2 = 32 px on the inner side
    assert view_windows(640, 360, 2) == [(0, 0, 640, 360), (0, 0, 352, 360), (288, 0, 640, 360)]


# ------------------------------------------------------------------------------------------------ detector
@pytest.fixture(scope="module")
def detector() -> Detector:
    return Detector(threads=1)


def test_shipped_model_is_small_and_described():
    assert DEFAULT_MODEL.is_file() and DEFAULT_MODEL.stat().st_size < 10e6
    assert (DEFAULT_MODEL.parent / "detector.md").is_file()
    assert len(COCO_LABELS) == 80 and COCO_LABELS[2] == "car"


def test_detector_bad_inputs_are_one_line_errors(tmp_path, detector):
    with pytest.raises(XenError, match="no such detector model"):
        Detector(tmp_path / "missing.onnx")
    bad = tmp_path / "bad.onnx"
    bad.write_bytes(b"not an onnx file")
    with pytest.raises(XenError, match="not a readable ONNX model"):
        Detector(bad)
    with pytest.raises(XenError, match="unknown COCO class"):
        Detector(classes=("car", "spaceship"))
    with pytest.raises(XenError, match="RGB image"):
        detector.detect(np.zeros((360, 640), np.uint8))


def test_detector_on_a_blank_image_finds_nothing(detector):
    d = detector.detect(np.full((360, 640, 3), 128, np.uint8))
    assert len(d) == 0


def _reference(path: Path, frame: int) -> np.ndarray:
    with open(path) as f:
        return np.array([[float(r[k]) for k in ("x1", "y1", "x2", "y2")] for r in csv.DictReader(f)
                         if int(r["frame"]) == frame])


def test_detector_finds_the_reference_cars_of_a_dad_frame(shared_data, detector):
    clip = shared_data / "dad" / "000478"
    rgb = cv2.cvtColor(cv2.imread(str(clip / "001.jpg")), cv2.COLOR_BGR2RGB)
    ref = _reference(clip / "tracks.csv", 1)
    d = detector.detect(rgb)
    assert set(d.labels) <= {"person", "bicycle", "car", "motorcycle", "bus", "truck"}
    assert np.all(np.diff(d.score) <= 0) and np.all(d.score >= detector.score_threshold)
    assert (d.xyxy[:, 2] > d.xyxy[:, 0]).all() and (d.xyxy[:, 0] >= 0).all() and (d.xyxy[:, 2] <= 640).all()
    # The reference boxes of frame 1 came from the same network (512x512, + tiles): most of them are found.
    hits = (box_iou(ref, d.xyxy).max(1) >= 0.5).sum()
    assert hits >= 0.6 * len(ref), (hits, len(ref))
    # Channel order matters: the model wants RGB 0..255; the shipped preprocessing must match it.
    assert d.labels.count("car") >= 4


# ------------------------------------------------------------------------------------------------ tracker
class ScriptedDetector:
    """A detector that returns scripted boxes per call: two cars moving right, one appearing at frame 5."""

    def __init__(self) -> None:
        self.k = 0

    def detect(self, rgb: np.ndarray) -> Detections:
        k = self.k
        self.k += 1
        boxes = [[100 + 4 * k, 200, 160 + 4 * k, 240], [400 - 3 * k, 180, 440 - 3 * k, 260]]
        score, cls = [0.8, 0.7], [2, 0]
        if k >= 5:
            boxes.append([250, 150, 290, 190])
            score.append(0.6)
            cls.append(3)
        return Detections(np.array(boxes, float), np.array(score), np.array(cls))


def textured_frames(n: int, seed: int = 0) -> list[np.ndarray]:
    """Frames of a random texture panned by 2 px per frame (something for the camera-motion compensation)."""
    rng = np.random.default_rng(seed)
    base = cv2.GaussianBlur(rng.integers(0, 255, (360, 700, 3), dtype=np.uint8), (5, 5), 0)
    return [np.ascontiguousarray(base[:, 2 * k:2 * k + 640]) for k in range(n)]


class StatelessScript(ScriptedDetector):
    """The script indexed by the frame content (its first pixel row hash), so a replay gives the same boxes."""

    def __init__(self, frames: list[np.ndarray]) -> None:
        super().__init__()
        self.index = {f.tobytes()[:4096]: i for i, f in enumerate(frames)}

    def detect(self, rgb: np.ndarray) -> Detections:
        self.k = self.index[rgb.tobytes()[:4096]]
        return super().detect(rgb)


@pytest.mark.parametrize("method", METHODS)
def test_tracker_one_id_per_object_with_label_and_score(method):
    frames = textured_frames(12)
    tr = Tracker(StatelessScript(frames), method=method, min_hits=2)
    out = [tr.update(f) for f in frames]
    assert out[0] == [] or method == "botsort"  # min_hits 2: a track is output from its 2nd match on
    last = out[-1]
    assert len(last) == 3
    by_label = {b.label: b for b in last}
    assert set(by_label) == {"car", "person", "motorcycle"}
    assert by_label["car"].score == pytest.approx(0.8, abs=1e-6)
    # Each object keeps one ID over the frames where it is output.
    for label in by_label:
        ids = {b.track_id for o in out for b in o if b.label == label}
        assert len(ids) == 1, (label, ids)
    assert len({b.track_id for b in last}) == 3
    # The output box is the detection (not the Kalman prediction): frame 11's car box exactly.
    np.testing.assert_allclose(by_label["car"].xyxy, (144, 200, 204, 240), atol=1e-3)


@pytest.mark.parametrize("method", ["sort", "botsort"])
def test_tracker_is_causal_prefix_invariant_and_resets(method):
    frames = textured_frames(14, seed=1)
    det = StatelessScript(frames)
    tr = Tracker(det, method=method)
    full = [tr.update(f) for f in frames]
    tr.reset()
    prefix = [tr.update(f) for f in frames[:8]]
    assert prefix == full[:8]
    tr.reset()
    again = [tr.update(f) for f in frames]
    assert again == full
    assert min(b.track_id for o in full for b in o) == 1  # IDs start at 1 after a reset


def test_tracker_rejects_unknown_method():
    with pytest.raises(XenError, match="unknown tracker"):
        Tracker(ScriptedDetector(), method="deepsort")


def test_rows_csv_round_trip_through_the_project_reader(tmp_path):
    from xen_core.inputs.tracks import read_tracks

    frames = textured_frames(6)
    tr = Tracker(StatelessScript(frames), method="sort")
    rows = []
    for k, f in enumerate(frames):
        boxes = tr.update(f)
        rows += rows_for_frame(k + 1, boxes)
        last = boxes
    path = tmp_path / "clip.tracks.csv"
    assert write_tracks_csv(rows, path) == len(rows) > 0
    assert path.read_text().splitlines()[0] == "frame,track_id,label,x1,y1,x2,y2,score"
    clip = next(iter(read_tracks(path, "csv", (640, 360), 10.0).values()))
    got = clip.boxes[6]
    want = normalized_boxes(last, 640, 360)
    assert set(got) == set(want)
    for tid in want:
        np.testing.assert_allclose(got[tid], want[tid], atol=0.1 / 360)


def test_tracks_csv_has_lf_line_ends(tmp_path):
    p = tmp_path / "t.csv"
    write_tracks_csv([(1, 3, "car", 1.0, 2.0, 3.0, 4.0, 0.9), (2, 3, "car", 1.5, 2.0, 3.0, 4.0, 0.8)], p)
    data = p.read_bytes()
    assert b"\r" not in data and data.count(b"\n") == 3, data


# ------------------------------------------------------------------------------------------------ CLI
def _video(path: Path, frames: list[np.ndarray], fps: float) -> None:
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (frames[0].shape[1], frames[0].shape[0]))
    for f in frames:
        w.write(cv2.cvtColor(f, cv2.COLOR_RGB2BGR))
    w.release()


def test_xen_track_cli_writes_tracks_at_the_model_rate(tmp_path, shared_data, capsys):
    from xen_core.cli import run

    clip = shared_data / "dad" / "000478"
    frames = [cv2.cvtColor(cv2.imread(str(clip / f"{k:03d}.jpg")), cv2.COLOR_BGR2RGB) for k in range(1, 9)]
    video = tmp_path / "dash.mp4"
    _video(video, frames, 20.0)
    out = tmp_path / "dash.tracks.csv"
    assert run(["track", str(video), "-o", str(out), "--no-progress"]) == 0
    msg = capsys.readouterr().out
    assert "xen track: 4 frames (640x360)" in msg  # 8 frames at 20 fps -> 4 at the 10 Hz model rate
    rows = list(csv.DictReader(open(out)))
    assert rows, "no boxes written"
    assert {int(r["frame"]) for r in rows} <= {1, 3, 5, 7}  # 1-based input numbers of the kept frames
    assert {r["label"] for r in rows} <= {"person", "bicycle", "car", "motorcycle", "bus", "truck"}


def test_xen_track_cli_missing_source_is_one_line_error(tmp_path, capsys):
    from xen_core.cli import run

    assert run(["track", str(tmp_path / "nope.mp4"), "-o", str(tmp_path / "t.csv"), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("xen track: error:") and "no such file" in err and "\n" not in err


def test_evaluate_clips_without_tracks_get_front_end_tracks(tmp_path):
    from xen_core.eval.datasets import add_auto_tracks, load_clips

    frames = textured_frames(8)
    d = tmp_path / "clips" / "c1"
    d.mkdir(parents=True)
    for k, f in enumerate(frames):
        cv2.imwrite(str(d / f"{k + 1:03d}.png"), cv2.cvtColor(f, cv2.COLOR_RGB2BGR))
    (d / "meta.json").write_text('{"anomaly_start": 5, "anomaly_end": 7, "fps": 10}')
    clips = load_clips(tmp_path / "clips")
    assert clips[0].tracks is None
    said = []
    # PNG is lossless, so the scripted detector recognises each frame.
    got = add_auto_tracks(clips, tmp_path / "cache", tracker=Tracker(StatelessScript(frames), method="sort"),
                          say=said.append)
    assert got == ["c1"] and clips[0].tracks == tmp_path / "cache" / "c1.tracks.csv"
    assert "running the track front-end" in said[0]
    rows = list(csv.DictReader(open(clips[0].tracks)))
    assert {int(r["frame"]) for r in rows} == set(range(2, 9))  # min_hits 2: from the 2nd frame on
    # a second call reuses the cached file
    clips = load_clips(tmp_path / "clips")
    add_auto_tracks(clips, tmp_path / "cache", say=said.append)
    assert "using the front-end tracks" in said[-1]
