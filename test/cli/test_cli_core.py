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
    assert set(c["columns"]) == {"ffp", "str", "int", "beh"}
    # int is normalised as its novelty (a difference: real support), as the shipped pipeline does
    assert c["columns"]["ffp"]["support"] == "real" and c["columns"]["int"]["support"] == "real"
    assert c["novelty"]["columns"] == ["int", "beh"]

    fused = d / "fused.csv"
    assert main(["fuse", str(paths["test"]), "--calibration", str(cal), "--columns", "SIB", "-o", str(fused)]) == 0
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
        assert main(["fuse", str(paths["test"]), "--calibration", str(cal), "--columns", "S", "--start", start,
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


def test_box_trainer_flags_are_train_options():
    """``xen train interaction|behavior`` flags become the trainers' one TrainOptions (with the meta)."""
    from xen_core.cli import build_parser
    from xen_core.cli.options import box_train_options
    from xen_core.train_options import TrainOptions

    for expert, epochs in (("interaction", 10), ("behavior", 5)):
        args = build_parser().parse_args(["train", expert, "--tracks", "a.csv", "-o", "x.pt", "--max-steps", "7",
                                          "--lr", "0.01", "--val-fraction", "0.3", "--seed", "4", "--no-progress"])
        args.format = "csv"
        o = box_train_options(args, {"b": None, "a": None})
        assert isinstance(o, TrainOptions)
        assert (o.epochs, o.max_steps, o.lr, o.val_fraction, o.seed, o.progress) == (epochs, 7, 0.01, 0.3, 4, False)
        assert o.batch_size == args.batch_size and o.batch_size > 0
        assert o.meta["data"] == "csv tracks: a, b" and o.meta["tracks_format"] == "csv"
        assert o.meta["normal_data_only"] is True


def test_run_script_turns_a_xen_error_into_one_line_and_status_2(capsys):
    from xen_core.cli import run_script
    from xen_core.errors import XenError

    def bad() -> int:
        raise XenError("no such clip")

    with pytest.raises(SystemExit) as e:
        run_script(bad)
    assert e.value.code == 2 and capsys.readouterr().err == "error: no such clip\n"
    with pytest.raises(SystemExit) as e:
        run_script(lambda: 0)
    assert e.value.code == 0


def test_save_trained_prints_the_summary_and_the_calibration(tmp_path, capsys):
    from xen_core.checkpoint import Checkpoint, load_checkpoint
    from xen_core.cli import save_trained
    from xen_core.scores.calibration import Calibration, ExpertCalibration

    cal = Calibration({"int": ExpertCalibration(mean=0.5, std=0.25, threshold=1.25, support="nonnegative")})
    save_trained(Checkpoint("interaction", {"a": 1}, {}, cal), str(tmp_path / "x.pt"), "3 steps")
    assert capsys.readouterr().out == (f"wrote {tmp_path / 'x.pt'}: 3 steps, calibrated tau_int = 1.25 "
                                       "(mean 0.5, std 0.25)\n")
    assert load_checkpoint(tmp_path / "x.pt").calibration["int"].threshold == 1.25


def test_fuse_refuses_a_calibration_with_a_column_the_registry_does_not_know(example, capsys):
    """A user's calibration file is checked against the registry's score columns, in one line."""
    paths, d = example
    cal = d / "cal.json"
    assert main(["calibrate", str(paths["normal"]), "-o", str(cal)]) == 0
    doc = json.loads(cal.read_text())
    doc["columns"]["xyz"] = doc["columns"]["ffp"]
    cal.write_text(json.dumps(doc))
    capsys.readouterr()
    assert main(["fuse", str(paths["test"]), "--calibration", str(cal), "-o", str(d / "f.csv")]) == 2
    err = capsys.readouterr().err
    assert "unknown score(s) xyz" in err and "ffp" in err, err
    assert not (d / "f.csv").exists()
