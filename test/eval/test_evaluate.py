"""xen evaluate: the DoTA loader on a generated DoTA-layout fixture, the report, and the real CLI."""
import json

import cv2
import numpy as np
import pytest

from xen_core.scores.calibration import Calibration, ExpertCalibration
from xen_core.eval.datasets import dota_code, load_clips, load_dota
from xen_core.errors import XenError
from xen_core.eval.evaluate import score_clip, write_report


def make_dota(root, n_clips=4, T=30, size=(64, 48)):
    """A tiny DoTA-layout folder: metadata, split file, frames/<clip>/images/%06d.jpg, tracks/<clip>.csv."""
    rng = np.random.default_rng(0)
    classes = ["ego: obstacle", "other: turning", "ego: leave_to_left", "other: pedestrian"]
    meta, names = {}, []
    for i in range(n_clips):
        name = f"clip{i:02d}_000100"
        names.append(name)
        meta[name] = {"video_start": 100, "video_end": 100 + T - 1, "anomaly_start": 15, "anomaly_end": 25,
                      "anomaly_class": classes[i % 4], "num_frames": T, "subset": "val"}
        d = root / "frames" / name / "images"
        d.mkdir(parents=True)
        base = rng.integers(0, 255, (size[1], size[0], 3), dtype=np.uint8)
        for f in range(T):
            img = np.roll(base, 2 * f, axis=1)
            if 15 <= f < 25:
                img = 255 - img
            cv2.imwrite(str(d / f"{f:06d}.jpg"), img)
        (root / "tracks").mkdir(exist_ok=True)
        with open(root / "tracks" / f"{name}.csv", "w") as fh:
            fh.write("frame,track_id,label,x1,y1,x2,y2,score\n")
            for f in range(T):
                fh.write(f"{f},1,car,{10 + f},10,{20 + f},20,0.9\n")
                fh.write(f"{f},2,car,30,20,{40 + (f >= 15) * 5},30,0.8\n")
    (root / "metadata_val.json").write_text(json.dumps(meta))
    (root / "val_split.txt").write_text("\n".join(names) + "\n")
    return names


class FakeScene:
    """Scores the mean image brightness: the inverted anomaly frames stand out."""

    inputs = ()

    def __init__(self):
        self.calibration = Calibration({"ffp": ExpertCalibration(100.0, 10.0, 120.0, "real"),
                                        "str": ExpertCalibration(1.0, 0.5, 2.0, "positive")})

    def reset(self):
        self.n = 0

    def update(self, frame):
        rgb = frame.image
        self.n += 1
        return {"ffp": float(rgb.mean()) if self.n >= 5 else None, "str": 1.0 if self.n >= 4 else None}


class FakeBoxes:
    inputs = ("box",)

    def __init__(self, name):
        self.name = name
        self.calibration = Calibration({name: ExpertCalibration(0.1, 0.05, 0.2, "positive")})

    def reset(self):
        pass

    def update(self, frame):
        return {self.name: float(sum(b[2] for b in frame.boxes.values()))}


def test_dota_codes():
    assert dota_code("ego: obstacle") == "VO"
    assert dota_code("other: leave_to_right") == "OO-N"
    with pytest.raises(XenError):
        dota_code("alien: landing")


def test_dota_loader_reads_layout_and_exclusive_end(tmp_path):
    names = make_dota(tmp_path)
    clips = load_dota(tmp_path, "val")
    assert [c.name for c in clips] == names
    c = clips[1]
    assert c.labels.category == "TC-N" and c.labels.ego == 0 and c.fps == 10.0
    assert c.labels.labels[14] == 0 and c.labels.labels[15] == 1 and c.labels.labels[24] == 1 and c.labels.labels[25] == 0
    assert c.tracks is not None
    with pytest.raises(XenError):
        load_dota(tmp_path, "train")


def test_dota_annotation_json_is_read_and_cross_checked(tmp_path, shared_data):
    import shutil

    from xen_core.eval.datasets import read_dota_annotation

    sample = shared_data / "dota" / "annotations_sample" / "J-j5eIHg8I0_001654.json"
    a = read_dota_annotation(sample)
    assert a["ego_involve"] is False and a["anomaly_end"] == 41 and a["n_labels"] == 41
    names = make_dota(tmp_path)
    ann = json.loads(sample.read_text())
    ann.update(video_name=names[1], num_frames=30, anomaly_start=15, anomaly_end=25, ego_involve=True)
    (tmp_path / "annotations").mkdir()
    (tmp_path / "annotations" / f"{names[1]}.json").write_text(json.dumps(ann))
    clip = load_dota(tmp_path)[1]
    assert clip.annotation is not None and clip.labels.ego == 1  # the annotation's flag wins
    ann["anomaly_end"] = 26
    (tmp_path / "annotations" / f"{names[1]}.json").write_text(json.dumps(ann))
    with pytest.raises(XenError, match="disagrees"):
        load_dota(tmp_path)
    shutil.rmtree(tmp_path / "annotations")


def test_report_on_fixture(tmp_path):
    make_dota(tmp_path / "dota")
    clips = load_dota(tmp_path / "dota")
    scorers = {"scene": FakeScene(), "interaction": FakeBoxes("int"), "behavior": FakeBoxes("beh")}
    raw = {c.name: score_clip(c, scorers) for c in clips}
    first = raw[clips[0].name]
    assert list(first.frames) == list(range(30))  # 10 fps DoTA at the 10 Hz model rate: every frame
    assert np.isnan(first.columns["ffp"][:4]).all() and np.isfinite(first.columns["ffp"][4:]).all()
    cal = Calibration()
    for s in scorers.values():
        cal = cal.merged(s.calibration)
    labels = {c.name: c.labels for c in clips}
    rep = write_report(tmp_path / "out", raw, labels, cal, ["S", "SIB"], ["all", "immediate"])
    assert set(rep["methods"]) == {"time", "ffp", "str", "int", "beh", "Xen-S", "Xen-S*", "Xen-SIB", "Xen-SIB*"}
    assert rep["methods"]["time"]["reference"] and not rep["methods"]["ffp"]["reference"]
    assert set(rep["methods"]["ffp"]["beats_references"]) == {"auc", "clip_auc"}
    assert "Alarm events" in (tmp_path / "out" / "report.md").read_text()
    assert rep["methods"]["ffp"]["auc"] > 0.5  # the inverted frames are brighter or darker: not chance
    assert set(rep["methods"]["Xen-SIB"]["by_ego"]) == {"ego", "non_ego"}
    md = (tmp_path / "out" / "report.md").read_text()
    assert "Table 2" in md and "Table 3" in md and "Table 4" in md and "TC-N" in md
    assert len(list((tmp_path / "out" / "plots").glob("*.png"))) == 4


def test_clips_loader_on_shared_dad(shared_data):
    clips = load_clips(shared_data / "dad")
    assert len(clips) == 4
    for c in clips:
        assert c.fps == 20.0 and c.tracks is not None
        assert list(c.labels.frames[c.labels.labels == 1]) == list(range(90, 101))


class FakeBaseline:
    column = "conv_ae"
    inputs = ("image",)

    def __init__(self):
        self.calibration = Calibration({"conv_ae": ExpertCalibration(0.5, 0.1, 0.7, "positive")})

    def reset(self):
        self.n = 0

    def update(self, frame):
        self.n += 1
        return {"conv_ae": float(frame.image.std() / 255) if self.n >= 3 else None}


def test_baselines_are_rows_beside_xen(tmp_path):
    make_dota(tmp_path / "dota")
    clips = load_dota(tmp_path / "dota")
    scorers = {"scene": FakeScene()}
    base = {"conv_ae": FakeBaseline()}
    raw = {c.name: score_clip(c, {**scorers, **base}) for c in clips}
    assert set(raw[clips[0].name].columns) == {"ffp", "str", "conv_ae"}
    assert np.isnan(raw[clips[0].name].columns["conv_ae"][:2]).all()
    cal = scorers["scene"].calibration.merged(base["conv_ae"].calibration)
    rep = write_report(tmp_path / "out", raw, {c.name: c.labels for c in clips}, cal, ["S"], ["all"])
    assert list(rep["methods"]) == ["time", "ffp", "str", "conv_ae", "Xen-S"]
    assert rep["methods"]["conv_ae"]["threshold"] == 0.7


def _run_evaluate(args, tmp_path):
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "evaluate", *args], capture_output=True, text=True,
                       timeout=900, cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    return p


@pytest.mark.slow
def test_evaluate_cli_with_shipped_checkpoints_on_dota_fixture(tmp_path):
    make_dota(tmp_path / "dota", n_clips=2, T=24)
    _run_evaluate(["--dataset", str(tmp_path / "dota"), "--format", "dota", "--variants", "S,SIB,fol",
                   "-o", str(tmp_path / "out")], tmp_path)
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    assert {"Xen-S", "Xen-SIB", "Xen-SIB*", "fol", "ffp", "beh"} <= set(rep["methods"])
    assert rep["methods"]["Xen-SIB"]["n_frames"] == 48 and rep["timing"]["frames_scored"] == 48
    assert len(list((tmp_path / "out" / "plots").glob("*.png"))) == 2


@pytest.mark.slow
def test_evaluate_cli_on_shared_dad(tmp_path, shared_data):
    _run_evaluate(["--dataset", str(shared_data / "dad"), "--format", "clips", "--limit", "2",
                   "-o", str(tmp_path / "out")], tmp_path)
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    assert rep["methods"]["Xen-SIB"]["n_frames"] == 100  # 2 clips x 100 frames at 20 fps -> 50 at 10 Hz each
    assert rep["methods"]["Xen-SIB"]["n_positive"] == 10  # kept frames 91, 93, 95, 97, 99 of each clip
