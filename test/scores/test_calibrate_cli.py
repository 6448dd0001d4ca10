"""``xen calibrate --clips`` / ``--bag`` end to end on a real normal clip (Udacity solidWhiteRight + its tracks)."""
from __future__ import annotations

import json

import pytest

from xen_ros.cli import main
from xen_core.experts import DEFAULT_SUPPORT
from xen_core.scores.calibration import Calibration, calibrate_clips, fraction_above
from xen_core.scores.io import read_scores_csv
from xen_core.eval.recalibrate import normal_clips
from xen_core.errors import XenError

SECONDS = 6.0  # a 6 s prefix of the clip (60 model-rate frames) keeps the test to about a minute on 1 thread


@pytest.fixture(scope="module")
def normal_dir(shared_data, tmp_path_factory):
    """A clips folder: ``sWR/`` with the first SECONDS of solidWhiteRight as PNG frames, tracks.csv, meta.json."""
    import cv2

    from xen_core.inputs.video import iter_frames

    src = shared_data / "udacity" / "solidWhiteRight.mp4"
    d = tmp_path_factory.mktemp("normal") / "sWR"
    d.mkdir()
    n_last = int(SECONDS * 25)
    for fr in iter_frames(src, None, None):
        if fr.index > n_last:
            break
        cv2.imwrite(str(d / f"{fr.index:04d}.png"), cv2.cvtColor(fr.image, cv2.COLOR_RGB2BGR))
    rows = (shared_data / "udacity" / "solidWhiteRight.tracks.csv").read_text().splitlines()
    keep = [rows[0]] + [r for r in rows[1:] if int(r.split(",")[0]) <= n_last]
    (d / "tracks.csv").write_text("\n".join(keep) + "\n")
    (d / "meta.json").write_text(json.dumps({"fps": 25.0}))
    return d.parent


def test_calibrate_clips_end_to_end(normal_dir, tmp_path, capsys):
    out, scores = tmp_path / "cal.json", tmp_path / "scores.csv"
    assert main(["calibrate", "--clips", str(normal_dir), "-o", str(out), "--save-scores", str(scores),
                 "--threads", "1", "--no-progress"]) == 0
    cal = Calibration.load(out)
    from xen_core.cli.calibrate import shipped_lowpass
    from xen_core.experts import NOVELTY_COLUMNS

    cutoff, start = shipped_lowpass()  # the pipeline the calibration will be used in
    assert set(cal.experts) == {"ffp", "str", "int", "beh"} and cal.lowpass_start == start
    raw = read_scores_csv(scores)
    assert list(raw) == ["sWR"] and len(raw["sWR"]) == pytest.approx(SECONDS * 10, abs=1)
    # The file is exactly the fit of these scores (independent path: scores CSV -> calibrate_clips).
    ref = calibrate_clips(raw, support=DEFAULT_SUPPORT, lowpass=("int", "beh"), cutoff=cutoff, start=start,
                          novelty=NOVELTY_COLUMNS)
    for e in cal.experts:
        assert cal[e].mean == pytest.approx(ref[e].mean) and cal[e].threshold == pytest.approx(ref[e].threshold)
    # Thresholds mean what they say on the user's own data: alpha of the frames at or below (within one frame).
    for e, f in fraction_above(raw, cal).items():
        n = cal[e].n
        assert abs(f - 0.05) <= 0.01 + 1.0 / n, (e, f, n)
    assert "wrote" in capsys.readouterr().out


def test_calibrate_bag_from_video_matches_clips(normal_dir, tmp_path):
    """A camera + tracks bag (``xen bag from-video``) is scored as the same clip would be (interaction only)."""
    pytest.importorskip("rosbags")
    pytest.importorskip("rclpy")
    from xen_ros.tools import bag

    clip = normal_dir / "sWR"
    b = tmp_path / "bag"
    bag.from_video(str(clip), b, str(clip / "tracks.csv"), fps=25.0, progress=False)
    a_out, b_out = tmp_path / "a.json", tmp_path / "b.json"
    assert main(["calibrate", "--clips", str(normal_dir), "--experts", "interaction", "-o", str(a_out),
                 "--no-progress"]) == 0
    assert main(["calibrate", "--bag", str(b), "--experts", "interaction", "-o", str(b_out), "--no-progress"]) == 0
    a, bb = Calibration.load(a_out)["int"], Calibration.load(b_out)["int"]
    assert bb.n == a.n
    # Boxes travel as float32 in the cloud: equal up to that rounding.
    assert bb.mean == pytest.approx(a.mean, rel=1e-3) and bb.threshold == pytest.approx(a.threshold, rel=1e-3)


def test_calibrate_errors(tmp_path, normal_dir, capsys, monkeypatch):
    assert main(["calibrate", "-o", str(tmp_path / "x.json")]) == 2
    assert "exactly one input" in capsys.readouterr().err
    # The ROS-free core reads no bag itself: without xen_ros's reader, --bag says so in one line.
    from xen_core.cli import calibrate
    from xen_core.cli import main as core_main

    monkeypatch.setattr(calibrate, "_BAG_READER", [])
    assert core_main(["calibrate", "--bag", str(tmp_path), "-o", str(tmp_path / "x.json")]) == 2
    assert "--bag needs xen_ros" in capsys.readouterr().err
    monkeypatch.undo()
    assert main(["calibrate", "--clips", str(tmp_path / "nope"), "-o", str(tmp_path / "x.json")]) == 2
    assert "no such folder" in capsys.readouterr().err
    empty = tmp_path / "empty"
    (empty / "c").mkdir(parents=True)
    (empty / "c" / "001.png").write_bytes(b"")
    with pytest.raises(XenError, match="without a rate"):
        normal_clips(empty)
    # Frames without tracks and --tracks given (no front-end; the default runs it): the box experts
    # cannot be calibrated; a clear error names them.
    notracks = tmp_path / "nt"
    (notracks / "c").mkdir(parents=True)
    for p in (normal_dir / "sWR").glob("000*.png"):
        (notracks / "c" / p.name).write_bytes(p.read_bytes())
    (notracks / "c" / "meta.json").write_text('{"fps": 25}')
    assert main(["calibrate", "--clips", str(notracks), "--experts", "interaction", "-o", str(tmp_path / "x.json"),
                 "--no-progress", "--tracks", "given"]) == 2
    assert "need tracked boxes" in capsys.readouterr().err


def test_calibrate_takes_xen_evaluates_scores_and_describes_the_shipped_pipeline(tmp_path, capsys, rng):
    """The scores.csv of xen evaluate (with its cv_box reference column) calibrates; the low-pass defaults to the
    shipped calibration's and the novelty to the registry's; --cutoff and --novelty none override them."""
    import numpy as np

    from xen_core.cli.calibrate import shipped_lowpass
    from xen_core.experts import NOVELTY_COLUMNS
    from xen_core.scores.io import ClipScores, write_scores_csv

    f = np.arange(1, 61)
    clips = {f"c{k}": ClipScores(f.copy(), {"ffp": -25 + rng.standard_normal(60), "int": np.abs(rng.standard_normal(60)),
                                            "beh": np.abs(rng.standard_normal(60)), "cv_box": np.abs(rng.standard_normal(60))})
             for k in range(3)}
    write_scores_csv(tmp_path / "scores.csv", clips)
    assert main(["calibrate", str(tmp_path / "scores.csv"), "-o", str(tmp_path / "cal.json")]) == 0
    out = capsys.readouterr().out
    assert "skipping cv_box" in out
    cal = Calibration.load(tmp_path / "cal.json")
    assert set(cal.experts) == {"ffp", "int", "beh"}
    assert (cal.lowpass_cutoff, cal.lowpass_start) == shipped_lowpass()
    assert cal.novelty_columns == tuple(c for c in NOVELTY_COLUMNS if c in cal.experts) and cal.novelty_columns
    assert main(["calibrate", str(tmp_path / "scores.csv"), "-o", str(tmp_path / "cal1.json"), "--cutoff", "1",
                 "--novelty", "none"]) == 0
    cal1 = Calibration.load(tmp_path / "cal1.json")
    assert cal1.lowpass_cutoff == 1.0 and cal1.novelty_columns == ()
    assert main(["calibrate", str(tmp_path / "scores.csv"), "-o", str(tmp_path / "x.json"), "--cutoff", "7"]) == 2
    assert "--cutoff must be in" in capsys.readouterr().err
