"""``xen calibrate --clips`` runs the track front-end for the clips without tracks (and only for the box experts)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from xen_core.cli import main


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

    def fake_auto(clips, folder, model_rate_hz=10.0, tracker=None, say=print):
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
