"""The ROS-free CLI end to end on the generated example, and its one-line errors."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from xen_core.examples import make_example
from xen_core.scores.io import read_scores_csv
from xen_ros.cli import main


@pytest.fixture()
def example(tmp_path):
    return make_example(tmp_path), tmp_path


def test_calibrate_fuse_metrics_classify(example, capsys):
    paths, d = example
    cal = d / "cal.json"
    assert main(["calibrate", str(paths["normal"]), "-o", str(cal)]) == 0
    c = json.loads(cal.read_text())
    assert set(c["experts"]) == {"ffp", "str", "int", "beh"}
    assert c["experts"]["ffp"]["support"] == "real" and c["experts"]["int"]["support"] == "nonnegative"

    fused = d / "fused.csv"
    assert main(["fuse", str(paths["test"]), "--calibration", str(cal), "--experts", "SIB", "-o", str(fused)]) == 0
    out = read_scores_csv(fused, ["score", "threshold", "alarm", "x_ffp", "x_str", "x_int", "x_beh"])
    assert len(out) == 6 and all(len(v) == 100 for v in out.values())

    capsys.readouterr()
    assert main(["metrics", str(fused), "--labels", str(paths["labels"])]) == 0
    m = json.loads(capsys.readouterr().out)
    for key in ("auc", "f1", "precision", "recall", "threshold", "n_frames", "by_category", "by_ego"):
        assert key in m
    assert m["n_frames"] == 600 and m["auc"] > 0.8  # the example's anomalies are strong
    assert m["threshold"] == pytest.approx(out["test_00"].columns["threshold"][0])

    assert main(["metrics", str(fused), "--labels", str(paths["labels"]), "--protocol", "minmax"]) == 0
    capsys.readouterr()
    assert main(["classify", str(fused), "--labels", str(paths["labels"]), "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert set(r["clips"]) == set(out)
    correct = sum(v["class"] == v["actual"] for v in r["clips"].values())
    assert correct >= 5  # the generated ego/non-ego anomalies are separable by the rule


def test_fuse_subset_and_immediate(example):
    paths, d = example
    cal = d / "cal.json"
    main(["calibrate", str(paths["normal"]), "-o", str(cal)])
    for start in ("all", "immediate"):
        f = d / f"s_{start}.csv"
        assert main(["fuse", str(paths["test"]), "--calibration", str(cal), "--experts", "S", "--start", start,
                     "-o", str(f)]) == 0
        cols = read_scores_csv(f, ["score", "x_ffp", "x_str"])["test_00"].columns
        assert np.isfinite(cols["score"]).all()


@pytest.mark.parametrize("case", ["missing_file", "wrong_column", "nan", "empty_clip", "unordered"])
def test_bad_input_is_one_line_and_exit_2(tmp_path, case):
    f = tmp_path / "s.csv"
    content = {
        "wrong_column": "clip,frame,psnr\na,1,3\n",
        "nan": "clip,frame,ffp\na,1,nan\n",
        "empty_clip": "clip,frame,ffp\na,1,\na,2,\n",
        "unordered": "clip,frame,ffp\na,2,1\na,1,1\n",
    }
    if case != "missing_file":
        f.write_text(content[case])
    env = {k: v for k, v in os.environ.items()}
    p = subprocess.run([sys.executable, "-m", "xen_ros.cli", "calibrate", str(f), "-o", str(tmp_path / "c.json")],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "error" in lines[0], p.stderr


def test_every_command_has_help(capsys):
    for cmd in (["calibrate"], ["fuse"], ["metrics"], ["classify"], ["calibration", "show"], ["info"]):
        with pytest.raises(SystemExit) as e:
            main([*cmd, "--help"])
        assert e.value.code == 0
        assert "example" in capsys.readouterr().out or cmd == ["info"]
