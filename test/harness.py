"""ROS-free helpers of the tests: fake expert scorers, generated clips and the offline references they meet.

Test modules import their shared helpers from here or from ``ros_harness`` (the ROS scaffolding), never from
each other (``test/`` is on ``sys.path`` through ``test/conftest.py``):

* The node fakes :class:`FakeScene`, :class:`FakeInteraction`, :class:`FakeBehavior`: the expert API
  (``from_checkpoint``/``reset``/``update``, ``calibration``, ``bad_boxes``), deterministic, so that the fused
  output of a graph can be compared with :class:`~xen_core.fusion.kalman.XenFusion` stepped offline over the
  same frames (:func:`offline_fused`). Child processes load them by dotted path (the expert nodes'
  ``scorer_class`` ``harness:FakeScene`` ...; :func:`ros_harness.ros_env` puts ``test/`` on their
  ``PYTHONPATH``). :func:`make_clip` is their in-memory clip, :func:`fake_calibration` their calibration.
* The data-set fakes of ``xen evaluate`` and ``xen calibrate --clips``: :func:`make_clips` writes clip folders,
  :func:`fake_load` stands in for ``xen_core.experts.offline.load_scorers`` (a child interpreter imports this
  module for it; Ray workers get it pickled by value); :func:`demo_frames`, :func:`folder_bytes` and
  :func:`without_timing` compare the runs.
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np

from xen_core.errors import XenError
from xen_core.fusion.kalman import XenFusion
from xen_core.inputs.frame import Frame
from xen_core.inputs.tracks import sanitize_boxes
from xen_core.scores.calibration import Calibration, ExpertCalibration

REPO = Path(__file__).resolve().parents[1]


# ----------------------------------------------------------------------------------------------- node fakes
#: The fakes' calibration: ``(mean, std, threshold, support)`` of each column.
FAKE_CALIBRATION = {"ffp": (-0.5, 0.2, -0.2, "real"), "str": (0.3, 0.1, 0.5, "positive"),
                    "int": (0.5, 0.2, 0.8, "positive"), "beh": (0.2, 0.1, 0.35, "positive")}


def fake_calibration(names=tuple(FAKE_CALIBRATION), shift: float = 0.0) -> Calibration:
    """The calibration of the fakes' columns ``names`` (all four by default), every threshold moved by ``shift``."""
    return Calibration({n: ExpertCalibration(m, s, th + shift, sup)
                        for n, (m, s, th, sup) in ((n, FAKE_CALIBRATION[n]) for n in names)})


class FakeScene:
    """ffp/str from image statistics; not ready on the first frame after reset."""

    calibration = fake_calibration(("ffp", "str"))

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    def __init__(self):
        self.reset()

    def reset(self):
        self.n = 0

    def update(self, frame, score=True):
        rgb = frame.image
        if not (isinstance(rgb, np.ndarray) and rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3):
            raise XenError("expected RGB uint8")
        self.n += 1
        if self.n < 2 or not score:  # score=False: the multi-rate hook (state advanced, no score)
            return {"ffp": None, "str": None}
        return {"ffp": float(rgb.mean()) / 255.0 - 1.0, "str": float(rgb[..., 0].std()) / 100.0}


class _BoxFake:
    def __init__(self):
        self.bad_boxes = 0
        self.reset()

    def reset(self):
        self.n = 0
        self.prev: dict = {}

    def _clean(self, boxes):
        clean, counts = sanitize_boxes(boxes)
        self.bad_boxes += sum(counts.values())
        return clean


class FakeInteraction(_BoxFake):
    """int = mean |displacement| of tracks over the last frame (+0.1 per box); None for 2 frames."""

    calibration = fake_calibration(("int",))

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    frame_inputs = ("boxes",)

    def update(self, frame):
        return {"int": self._int(frame.boxes)}

    def _int(self, boxes):
        b = self._clean(boxes)
        self.n += 1
        d = [float(np.abs(b[t][:2] - self.prev[t][:2]).sum()) for t in b if t in self.prev]
        self.prev = b
        if self.n < 3:
            return None
        return (float(np.mean(d)) if d else 0.0) + 0.1 * len(b)


class FakeBehavior(_BoxFake):
    """Box-only: beh = mean box area * 10 + frame parity; None on the first frame."""

    calibration = fake_calibration(("beh",))
    frame_inputs = ("boxes",)

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    def update(self, frame):
        return {"beh": self._beh(frame.boxes)}

    def _beh(self, boxes):
        b = self._clean(boxes)
        self.n += 1
        if self.n < 2:
            return None
        return float(np.mean([v[2] * v[3] for v in b.values()]) * 10 if b else 0.0) + 0.01 * (self.n % 2)


def make_clip(n: int, w: int = 32, h: int = 18, seed: int = 0):
    """n frames and per-frame boxes {tid: [cx, cy, bw, bh]} in pixels (moving tracks)."""
    rng = np.random.default_rng(seed)
    frames = [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for _ in range(n)]
    boxes = []
    for k in range(n):
        fb = {1: [4.0 + k, 5.0, 4.0, 3.0], 2: [20.0, 8.0 + 0.5 * k, 6.0, 4.0]}
        if k % 4 == 3:
            fb[9] = [10.0, 10.0, 2.0, 2.0]
        boxes.append(fb)
    return frames, boxes


def offline_fused(frames, boxes, w, h, experts=("ffp", "str", "int", "beh"), interaction=None):
    """What `xen score` + `xen fuse` compute with the fakes (``interaction``: another interaction fake):
    every frame scored, then XenFusion."""
    sc, it, bh = FakeScene(), interaction or FakeInteraction(), FakeBehavior()
    cal = sc.calibration.merged(it.calibration).merged(bh.calibration)
    fusion = XenFusion(cal, experts)
    out = []
    for rgb, fb in zip(frames, boxes):
        nb = {t: [b[0] / w, b[1] / h, b[2] / w, b[3] / h] for t, b in fb.items()}
        raw = {**sc.update(Frame(0.0, rgb)), "int": it._int(nb), "beh": bh._beh(nb)}
        out.append(fusion.update(raw))
    return out, cal


# ----------------------------------------------------------------------------------------------- data-set fakes
LONG = "c00"  # the one clip of make_clips with frames past SHORT_T: its scorer can tell it apart
SHORT_T, LONG_T = 12, 40


def make_clips(root: Path, n: int = 6) -> Path:
    """``root/cNN/`` clips (clips format): PNG frames, meta.json (10 fps, anomaly 6-9), tracks.csv; c00 is long."""
    import cv2

    rng = np.random.default_rng(1)
    for i in range(n):
        d = root / f"c{i:02d}"
        d.mkdir(parents=True)
        T = LONG_T if i == 0 else SHORT_T
        base = rng.integers(0, 255, (24, 32, 3), dtype=np.uint8)
        for f in range(T):
            img = np.roll(base, (i + 1) * f, axis=1)
            if 6 <= f < 9:
                img = 255 - img
            cv2.imwrite(str(d / f"{f:04d}.png"), img)
        (d / "meta.json").write_text(json.dumps({"anomaly_start": 6, "anomaly_end": 9, "fps": 10, "category": "VO"}))
        rows = ["frame,track_id,label,x1,y1,x2,y2,score"]
        for f in range(T):
            rows += [f"{f},1,car,{2 + f % 9},3,{9 + f % 9 + i},10,0.9", f"{f},2,car,20,8,{26 + (f >= 6) * 3},16,0.8"]
        (d / "tracks.csv").write_text("\n".join(rows) + "\n")
    return root


class FakeClipScene:
    """ffp: mean brightness (from frame 3 on), str: its spread; logs each clip it starts; can wait on a flag."""

    def __init__(self, log: str | None, wait_for: list[str] | None):
        self.log, self.wait_for = log, wait_for
        self.calibration = Calibration({"ffp": ExpertCalibration(120.0, 15.0, 140.0, "real"),
                                        "str": ExpertCalibration(70.0, 5.0, 78.0, "positive")})

    def reset(self):
        self.n = 0
        if self.log:
            with open(self.log, "a") as f:
                f.write("clip\n")

    def update(self, frame):
        self.n += 1
        if self.wait_for and frame.index == LONG_T - 1:  # only the long clip has this frame
            t = time.monotonic()
            while not all(os.path.exists(p) for p in self.wait_for):
                assert time.monotonic() - t < 120, "the short clips never finished"
                time.sleep(0.05)
        img = frame.image.astype(float)
        return {"ffp": img.mean() / 3.0 + np.sin(img[0, 0, 0]) if self.n >= 3 else None,
                "str": float(img.std()) if self.n >= 2 else None}


class FakeClipBoxes:
    """``column``: how much the summed box area changed since the last frame, plus 0.1 per box (None at first)."""

    def __init__(self, column):
        self.column = column
        self.calibration = Calibration({column: ExpertCalibration(0.3, 0.1, 0.5, "positive")})

    def reset(self):
        self.prev = None

    def update(self, frame):
        w = sum(b[2] * b[3] for b in frame.boxes.values())
        out = None if self.prev is None else abs(w - self.prev) * 7.3 + 0.1 * len(frame.boxes)
        self.prev = w
        return {self.column: out}


def fake_load(names, checkpoints=None, *, log=None, wait_for=None, **options):
    """Stands in for ``xen_core.experts.offline.load_scorers`` (same call) with the fakes above."""
    from xen_core.eval.events import ConstantVelocityScorer

    make = {"scene": lambda: FakeClipScene(log, wait_for), "interaction": lambda: FakeClipBoxes("int"),
            "behavior": lambda: FakeClipBoxes("beh"), "cv_box": ConstantVelocityScorer}  # the reference: no weights
    return {n: make[n]() for n in names}


def without_timing(p: Path) -> dict:
    """A ``report.json`` without its ``timing`` (the one part that differs between equal runs)."""
    rep = json.loads(p.read_text())
    rep.pop("timing")
    return rep


def folder_bytes(d: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(d.iterdir())}


def demo_frames(d: Path) -> None:
    """Replace the frames of clip folder ``d`` by as many frames of the bundled road video (cars in view, so
    that the front-end tracks something)."""
    import cv2

    frames = sorted(d.glob("*.png"))
    cap = cv2.VideoCapture(str(REPO / "xen_core" / "data" / "demo" / "solidWhiteRight.mp4"))
    for p in frames:
        ok, img = cap.read()
        assert ok, "the bundled demo video is unreadable"
        cv2.imwrite(str(p), img)
    cap.release()
