"""The camera benchmark set (xen_core.eval.camera_set): every crash clip, normal clips of every normal video
no checkpoint trained on, each tagged by camera; xen evaluate's clips loader reads the tags."""
from __future__ import annotations

import csv
import json

from xen_core.eval.camera_set import CRASHES, N_FRAMES, NORMALS, TRAINING_VIDEOS, build
from xen_core.eval.datasets import load_clips


def test_the_set_holds_every_crash_and_no_training_video(shared_data, tmp_path):
    cams = build(shared_data, tmp_path / "set", say=lambda m: None)
    clips = {c.name: c for c in load_clips(tmp_path / "set")}
    assert set(clips) == set(cams)
    crashes = [c for c in clips.values() if c.labels.labels.any()]
    assert len(crashes) == len(CRASHES) == 6
    assert {c.camera for c in crashes} == {s.camera for s in CRASHES}
    normals = [c for c in clips.values() if not c.labels.labels.any()]
    assert len(normals) >= 15
    assert {c.source for c in normals} == {s.path for s in NORMALS}
    assert not {c.source for c in clips.values()} & set(TRAINING_VIDEOS)
    for c in normals:
        assert len(list(c.frames.glob("*.jpg"))) == N_FRAMES and c.fps == 20.0
    ccd = clips["ccd_000007"]
    assert ccd.fps == 10.0 and int(ccd.labels.frames[ccd.labels.labels == 1].min()) == 32
    with open(tmp_path / "set" / "cameras.csv") as f:
        assert {r["clip"]: r["camera"] for r in csv.DictReader(f)} == cams
    assert json.loads((tmp_path / "set" / "000478" / "meta.json").read_text())["camera"] == "dad_000478"
