import numpy as np
import pytest
import torch

from xen_core.scores.calibration import Calibration, ExpertCalibration
from xen_core.checkpoint import Checkpoint, load_checkpoint, resolve_checkpoint
from xen_core.errors import XenError
from xen_core.scores.io import ClipScores, read_labels_csv, read_scores_csv, write_scores_csv
from xen_core.inputs.timing import RateSubsampler
from xen_core.config import MODEL_RATE_HZ


def test_scores_roundtrip_keeps_empty_cells(tmp_path):
    clips = {"a": ClipScores(np.array([3, 5, 9]), {"ffp": np.array([np.nan, -20.5, -21.0]), "int": np.zeros(3)})}
    p = tmp_path / "s.csv"
    write_scores_csv(p, clips)
    assert p.read_text().splitlines()[1] == "a,3,,0"
    back = read_scores_csv(p)
    np.testing.assert_array_equal(back["a"].frames, [3, 5, 9])
    assert np.isnan(back["a"].columns["ffp"][0]) and back["a"].columns["ffp"][1] == -20.5


@pytest.mark.parametrize("text", ["clip,frame,ffp\na,1,1\nb,1,1\na,2,1\n", "clip,frame,ffp\na,x,1\n",
                                  "clip,frame,ffp\na,1,inf\n", "clip,frame\na,1\n", ""])
def test_bad_scores_csv(tmp_path, text):
    p = tmp_path / "s.csv"
    p.write_text(text)
    with pytest.raises(XenError):
        read_scores_csv(p)


def test_labels_with_category_and_bad_label(tmp_path):
    p = tmp_path / "l.csv"
    p.write_text("clip,frame,label,category,ego\na,1,0,VO-N,0\na,2,1,VO-N,0\n")
    lab = read_labels_csv(p)["a"]
    assert lab.category == "VO-N" and lab.ego == 0 and list(lab.labels) == [0, 1]
    p.write_text("clip,frame,label\na,1,2\n")
    with pytest.raises(XenError):
        read_labels_csv(p)


def _ckpt():
    cal = Calibration({"ffp": ExpertCalibration(-20.0, 2.0, -17.0, "real")})
    return Checkpoint("scene", {"width": 8}, {"w": torch.ones(2)}, cal, {"data": "test"})


def test_checkpoint_roundtrip_and_errors(tmp_path):
    p = tmp_path / "c.pt"
    _ckpt().save(p)
    c = load_checkpoint(p, "scene")
    assert c.config == {"width": 8} and c.calibration["ffp"].threshold == -17.0
    assert torch.equal(c.state_dict["w"], torch.ones(2))
    with pytest.raises(XenError, match="not 'behavior'"):
        load_checkpoint(p, "behavior")
    with pytest.raises(XenError, match="no such"):
        load_checkpoint(tmp_path / "missing.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(p.read_bytes()[:100])
    with pytest.raises(XenError, match="corrupt"):
        load_checkpoint(bad)
    torch.save({"weights": 1}, tmp_path / "foreign.pt")
    with pytest.raises(XenError, match="not a xen checkpoint"):
        load_checkpoint(tmp_path / "foreign.pt")
    with pytest.raises(XenError):
        resolve_checkpoint(tmp_path / "none.pt", "scene")


def _kept(stamps, model_rate_hz):
    s = RateSubsampler(model_rate_hz)
    return [t for t in stamps if s.update(t)]


def test_subsampler_by_stamp_30_to_10hz():
    stamps = np.arange(90) / 30.0
    kept = _kept(stamps, 10.0)
    assert len(kept) == 30
    np.testing.assert_allclose(np.diff(kept), 0.1, atol=1e-9)


def test_subsampler_25hz_keeps_mean_rate_and_survives_jitter_and_gaps():
    stamps = np.arange(250) / 25.0
    kept = _kept(stamps, 10.0)
    assert len(kept) == 100  # 10 s at 10 Hz
    rng = np.random.default_rng(0)
    jittered = np.arange(300) / 30.0 + rng.normal(0, 0.003, 300)
    jittered.sort()
    assert abs(len(_kept(jittered, 10.0)) - 100) <= 1
    gap = np.r_[np.arange(10) / 10.0, 5.0 + np.arange(10) / 10.0]
    assert _kept(gap, 10.0) == list(gap)  # a gap does not cause a burst or a loss


def test_subsampler_resets_on_backwards_jump_and_is_causal():
    s = RateSubsampler(10.0)
    first = [s.update(t) for t in np.arange(20) / 30.0]
    again = [s.update(t) for t in np.arange(20) / 30.0]  # a bag loop
    assert first == again
    prefix = _kept(np.arange(40) / 30.0, 10.0)
    assert prefix == _kept(np.arange(80) / 30.0, 10.0)[: len(prefix)]
    assert _kept([0.0, 0.01, 0.02], 0) == [0.0, 0.01, 0.02]


def test_subsampler_interval_is_seconds_and_defaults_to_the_model_rate():
    assert RateSubsampler().interval_s == 1.0 / MODEL_RATE_HZ
    assert RateSubsampler(20.0).interval_s == 0.05 and RateSubsampler(None).interval_s == 0.0


def test_grid_anchor_keeps_the_same_stamps_when_the_first_frames_are_missed():
    stamps = np.arange(60) / 30.0
    full = _kept(stamps, 10.0)
    s = RateSubsampler(10.0, grid=True)
    late = [t for t in stamps[4:] if s.update(t)]  # a node that missed the first 4 frames
    assert late == [t for t in full if t >= stamps[4]]
    g = RateSubsampler(10.0, grid=True)
    assert [t for t in stamps if g.update(t)] == full  # from t = 0 the anchors agree


def test_checkpoint_build_rejects_weights_that_do_not_fit(tmp_path):
    ck = Checkpoint("interaction", {"n": 2}, {"weight": torch.ones(3, 3), "bias": torch.zeros(3)})
    model = ck.build(lambda cfg: torch.nn.Linear(3, 3), "test")
    assert torch.equal(model.weight, torch.ones(3, 3)) and not model.training
    with pytest.raises(XenError, match="do not fit the test model"):
        ck.build(lambda cfg: torch.nn.Linear(cfg["n"], 3), "test")
