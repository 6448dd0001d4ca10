"""Scene expert: losses, score, frame-count rules, causality, training, checkpoint and CLI."""
from __future__ import annotations

import csv
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch
from torch import nn

from xen_core.inputs.frame import Frame
from xen_core.checkpoint import default_checkpoint_path, load_checkpoint
from xen_core.cli import run as xen_run
from xen_core.inputs.depth import ExpansionDisparity
from xen_core.errors import XenError
from xen_core.inputs.flow import DISFlow
from xen_core.experts.scene import PROFILES, SceneScorer, describe
from xen_core.experts.scene.losses import (
    LAMBDA_D,
    LAMBDA_TV,
    ffp_loss,
    gradient_loss,
    neg_psnr,
    smooth_l1_flow_loss,
    str_loss,
    tv_loss,
)
from xen_core.complexity import count_macs, count_params
from xen_core.experts.scene.model import OFP, SceneNets, SceneProfile, backward_warp
from xen_core.experts.scene.clips import extract_clip
from xen_core.experts.scene.train import (
    calibration_scores,
    ffp_indices,
    scene_config,
    str_indices,
    train_ffp,
    train_scene,
    train_str,
)
from xen_core.experts.scene.scorer import SceneFeatures, flow_tensor
from xen_core.train_options import TrainOptions

torch.set_num_threads(2)
TINY = SceneProfile("tiny", (4, 8), 4, (4, 2), "ultrafast")
SIZE = (32, 32)


# ----------------------------------------------------------------------------------------- losses
def test_gradient_loss_hand_computed():
    pred = torch.tensor([[1.0, 2.0], [4.0, 8.0]]).view(1, 1, 2, 2)
    target = torch.tensor([[0.0, 0.0], [0.0, 1.0]]).view(1, 1, 2, 2)
    # i (rows): ||4-1|-|0-0|| = 3, ||8-2|-|1-0|| = 5; j (cols): ||2-1|-0| = 1, ||8-4|-|1-0|| = 3
    assert gradient_loss(pred, target, "sum").item() == pytest.approx(3 + 5 + 1 + 3)
    assert gradient_loss(pred, target, "mean").item() == pytest.approx((3 + 5) / 2 + (1 + 3) / 2)
    assert gradient_loss(pred, target).item() == pytest.approx((3 + 5 + 1 + 3) / 4)  # "pixel": sum / (H W)
    assert gradient_loss(target, target, "sum").item() == 0.0


def test_tv_loss_hand_computed():
    x = torch.tensor([[1.0, 2.0], [4.0, 8.0]]).view(1, 1, 2, 2)
    # (4-1)^2 + (8-2)^2 + (2-1)^2 + (8-4)^2 = 9 + 36 + 1 + 16
    assert tv_loss(x, "sum").item() == pytest.approx(62.0)
    assert tv_loss(x, "mean").item() == pytest.approx((9 + 36) / 2 + (1 + 16) / 2)
    assert tv_loss(x).item() == pytest.approx(62.0 / 4)
    assert tv_loss(torch.ones(1, 3, 5, 5), "sum").item() == 0.0


def test_smooth_l1_and_ffp_loss_hand_computed():
    pred = torch.tensor([0.5, 2.0, -3.0]).view(1, 3, 1, 1)
    zero = torch.zeros_like(pred)
    # 0.5 * 0.5^2 = 0.125; |2| - 0.5 = 1.5; |-3| - 0.5 = 2.5
    assert smooth_l1_flow_loss(pred, zero, "sum").item() == pytest.approx(0.125 + 1.5 + 2.5)
    img = torch.tensor([[0.0, 1.0]]).view(1, 1, 1, 2).expand(1, 3, 1, 2)
    pimg = torch.zeros(1, 3, 1, 2)
    flow, pflow = torch.zeros(1, 2, 1, 1), torch.full((1, 2, 1, 1), 2.0)
    total, parts = ffp_loss(pimg, img, pflow, flow, "sum")
    # L2 = 3 * 1; grad (j only) = 3 * |0 - 1|; L_of = 2 * 1.5; equal weights
    assert parts == pytest.approx({"l2": 3.0, "grad": 3.0, "of": 3.0})
    assert total.item() == pytest.approx(9.0)


def test_str_loss_matches_the_objective_by_hand():
    target = torch.zeros(1, 3, 2, 2)
    recon = torch.zeros(1, 3, 2, 2)
    recon[0, 0] = torch.tensor([[1.0, 0.0], [0.0, 0.0]])  # flow u: L1 = 1, TV = 1 + 1
    recon[0, 2] = torch.tensor([[0.0, 0.0], [0.5, 0.0]])  # disparity: L1 = 0.5, TV = 0.25 + 0.25
    expected = (LAMBDA_D * 0.5 + 1.0) + LAMBDA_TV * (LAMBDA_D * 0.5 + 2.0)
    assert str_loss(recon, target, reduction="sum").item() == pytest.approx(expected)
    assert str_loss(recon, target).item() == pytest.approx(expected / 4)  # "pixel": the sum / (H W)
    # per-sample score ("none") = the sum of that sample / (H W)
    two = torch.cat([recon, torch.zeros_like(recon)])
    per = str_loss(two, torch.zeros_like(two), reduction="none")
    assert per.shape == (2,) and per[1].item() == 0.0
    assert per[0].item() == pytest.approx(expected / 4)
    assert str_loss(two, torch.zeros_like(two)).item() == pytest.approx(expected / 8)  # batch of 2


def test_reductions_keep_the_papers_relative_weights():
    """The training reduction divides the paper's sums by one constant, so its weights stay."""
    h, w = 2, 3
    # STR: flow error a on both channels of every pixel, disparity error b: the paper's sum is
    # HW (lambda_d b + 2 a) (+ no TV: constant maps); flow weighs 2a against lambda_d b
    a, b = 0.3, 0.002
    target = torch.zeros(1, 3, h, w)
    recon = torch.cat([torch.full((1, 2, h, w), a), torch.full((1, 1, h, w), b)], dim=1)
    assert str_loss(recon, target, reduction="sum").item() == pytest.approx(h * w * (LAMBDA_D * b + 2 * a))
    assert str_loss(recon, target).item() == pytest.approx(LAMBDA_D * b + 2 * a)
    assert str_loss(recon, target, reduction="mean").item() == pytest.approx(LAMBDA_D * b + a)  # flow halved
    # FFP: image error 1 on one colour channel of the top-middle pixel: L2 = 1; L_grad = 3 (its two
    # j-differences in the row and its one i-difference down the column each change by 1)
    img = torch.zeros(1, 3, h, w)
    pimg = img.clone()
    pimg[0, 0, 0, 1] = 1.0
    # flow error 2 px on one channel of one pixel: smooth L1 = 2 - 0.5 = 1.5
    flow, pflow = torch.zeros(1, 2, h, w), torch.zeros(1, 2, h, w)
    pflow[0, 1, 1, 2] = 2.0
    _, s = ffp_loss(pimg, img, pflow, flow, "sum")
    assert s == pytest.approx({"l2": 1.0, "grad": 3.0, "of": 1.5})
    _, p = ffp_loss(pimg, img, pflow, flow)
    assert p == pytest.approx({k: v / (h * w) for k, v in s.items()})  # one divisor: same relative weights
    _, m = ffp_loss(pimg, img, pflow, flow, "mean")
    assert m["of"] / m["l2"] == pytest.approx(1.5 * s["of"] / s["l2"])  # element means: L_of gains x1.5
    with pytest.raises(XenError, match="unknown reduction"):
        str_loss(recon, target, reduction="avg")


def test_neg_psnr_against_opencv(rng):
    a = rng.random((2, 3, 16, 16))
    b = np.clip(a + rng.normal(0, 0.05, a.shape), 0, 1)
    s = neg_psnr(torch.from_numpy(a), torch.from_numpy(b))
    for k in range(2):
        ref = cv2.PSNR(a[k].transpose(1, 2, 0).astype(np.float64), b[k].transpose(1, 2, 0).astype(np.float64), 1.0)
        assert s[k].item() == pytest.approx(-ref, rel=1e-9)
    # MSE 0.01 -> -20 dB
    assert neg_psnr(torch.full((1, 3, 4, 4), 0.5), torch.full((1, 3, 4, 4), 0.6)).item() == pytest.approx(-20.0)


# ------------------------------------------------------------------------------------ complexity
def test_mac_counter_hand_computed():
    conv = nn.Conv2d(3, 5, 3, padding=1)
    assert count_macs(conv, torch.zeros(1, 3, 8, 8)) == 5 * 8 * 8 * 3 * 9
    assert count_macs(conv, torch.zeros(1, 3, 8, 8), "input") == 5 * 8 * 8 * 3 * 9  # same for convolutions
    up = nn.ConvTranspose2d(6, 4, 2, stride=2)
    x = torch.zeros(1, 6, 4, 4)
    assert count_macs(up, x, convention="input") == 6 * 4 * 4 * 4 * 4  # each input element feeds cout * k * k
    assert count_macs(up, x) == 4 * 8 * 8 * 6 * 4  # "output" (default, Table 7 / thop): conv formula on the output
    lin, cell = nn.Linear(7, 3), nn.GRUCell(5, 4)
    assert count_macs(lin, torch.zeros(2, 7)) == 2 * 3 * 7
    assert count_macs(cell, torch.zeros(2, 5)) == 2 * 3 * (5 * 4 + 4 * 4)  # three gates, input and hidden products
    # builders are called on the meta device: no memory, and the same count
    assert count_macs(lambda: nn.Conv2d(3, 5, 3, padding=1), lambda: (torch.zeros(1, 3, 8, 8),)) == 5 * 8 * 8 * 3 * 9
    with pytest.raises(XenError, match="convention"):
        count_macs(conv, torch.zeros(1, 3, 8, 8), "thop")
    # the AnoPred / Liu et al. u-net (12 in, 3 out) is AnoPred's row of Table 7: 7.7M, 42.2G
    anopred = OFP((64, 128, 256, 512), t_ffp=7)
    anopred.out = nn.Conv2d(64, 3, 3, padding=1)
    assert count_params(anopred) / 1e6 == pytest.approx(7.7, abs=0.05)
    with torch.device("meta"):
        x12 = torch.zeros(1, 12, 256, 256)
    assert count_macs(anopred.to("meta"), x12) / 1e9 == pytest.approx(42.2, abs=0.3)


def test_describe_profiles_against_table7():
    rows = {d["profile"]: d for d in describe()}
    assert set(rows) == {"paper", "mid", "edge"}
    for d in rows.values():
        assert set(d) == {"model", "profile", "params", "flops", "paper_params", "paper_flops", "note"}
        assert d["paper_params"] == 8_100_000 and d["paper_flops"] == 57_900_000_000
    assert rows["paper"]["params"] == pytest.approx(8.1e6, rel=0.03)
    assert rows["paper"]["flops"] == pytest.approx(57.9e9, rel=0.03)
    assert 0.02e6 < rows["edge"]["params"] < 0.5e6
    assert rows["edge"]["flops"] < rows["paper"]["flops"] / 20
    assert rows["edge"]["flops"] < rows["mid"]["flops"] < rows["paper"]["flops"] / 20


def test_profile_config_roundtrip_and_errors():
    from xen_core.experts.scene.model import profile_from_config

    for prof in PROFILES.values():
        d = prof.to_dict()
        assert isinstance(d["ofp_widths"], list)
        assert SceneProfile.from_dict(d) == prof == profile_from_config({"profile": d})
    with pytest.raises(XenError, match="lacks"):
        profile_from_config({})
    with pytest.raises(XenError, match="malformed"):
        profile_from_config({"profile": {"name": "x", "ofp_widths": [4], "str_widths": [2]}})
    with pytest.raises(XenError, match="malformed"):
        profile_from_config({"profile": {"name": "x", "ofp_widths": [4, "a"], "ffp_width": 4, "str_widths": [2]}})


def test_networks_keep_the_resolution():
    nets = SceneNets(PROFILES["edge"])
    with torch.no_grad():
        fhat = nets.ofp(torch.zeros(2, 6, 64, 64))
        assert fhat.shape == (2, 2, 64, 64)
        img = nets.ffp(torch.zeros(2, 3, 64, 64), fhat)
        assert img.shape == (2, 3, 64, 64) and img.abs().max() <= 1
        assert nets.str(torch.zeros(2, 3, 64, 64)).shape == (2, 3, 64, 64)


# --------------------------------------------------------------------------------- generated clip
def _scene_frames(rng, n=12, h=72, w=128, speed=(2.0, 1.0), zoom=0.0):
    """A textured scene translating (and optionally zooming): a clip with real motion."""
    base = cv2.GaussianBlur(rng.random((h * 2, w * 2)).astype(np.float32), (0, 0), 3.0)
    base = (255 * (base - base.min()) / (base.max() - base.min())).astype(np.uint8)
    base = cv2.merge([base, np.roll(base, 7, 0), np.roll(base, 13, 1)])
    frames = []
    for k in range(n):
        s = 1.0 + zoom * k
        m = np.float32([[s, 0, -w / 2 + speed[0] * k], [0, s, -h / 2 + speed[1] * k]])
        frames.append(cv2.warpAffine(base, m, (w, h), flags=cv2.WARP_INVERSE_MAP | cv2.INTER_LINEAR,
                                     borderMode=cv2.BORDER_REFLECT))
    return frames


def _scorer(seed=0):
    torch.manual_seed(seed)
    cfg = scene_config(TINY, DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    return SceneScorer(SceneNets(TINY), cfg)


def _run(scorer, frames):
    scorer.reset()
    return [scorer.update(Frame(0.0, f)) for f in frames]


def test_frame_count_rules(rng):
    out = _run(_scorer(), _scene_frames(rng, 7))
    assert [o["str"] is None for o in out] == [True, True, True, False, False, False, False]  # STR from T_ffp = 4
    assert [o["ffp"] is None for o in out] == [True, True, True, True, False, False, False]  # FFP from T_ffp + 1
    assert all(np.isfinite(o["ffp"]) and o["ffp"] < 0 for o in out[4:])
    assert all(np.isfinite(o["str"]) and o["str"] > 0 for o in out[3:])


def test_causality_and_reset(rng):
    frames = _scene_frames(rng, 10)
    scorer = _scorer()
    full = _run(scorer, frames)
    prefix = _run(scorer, frames[:6])
    assert prefix == full[:6]  # a prefix's scores do not change when later frames are appended
    assert _run(scorer, frames) == full  # reset() forgets the previous clip


def test_scorer_rejects_bad_frames(rng):
    scorer = _scorer()
    good = _scene_frames(rng, 1)[0]
    for bad in (good.astype(np.float32), good[..., 0], good[..., :2], np.zeros((4, 4, 3), np.uint8), "x"):
        with pytest.raises(XenError, match="RGB uint8|too small"):
            scorer.update(Frame(0.0, bad))
    scorer.update(Frame(0.0, good))  # the stream still works after a rejected frame


# -------------------------------------------------------------------------------------- training
def _clips(rng, n_clips=2, n=10):
    feats = SceneFeatures(DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    return [extract_clip(f"c{k}", [Frame(i / 10, f, index=i + 1) for i, f in
                                   enumerate(_scene_frames(rng, n, speed=(1.5 + k, 0.5), zoom=0.01 * k))], feats)
            for k in range(n_clips)]


def test_sample_indices(rng):
    clip = _clips(rng, 1, 8)[0]
    assert len(clip) == 8 and clip.flows.shape == (7, *SIZE, 2) and clip.disps.shape == (8, *SIZE)
    assert ffp_indices(clip) == [3, 4, 5, 6]  # needs f_{t-3:t-1}, f_t and I_{t+1}
    assert str_indices(clip) == [3, 4, 5, 6, 7]


def test_training_steps_lower_the_losses(rng):
    torch.manual_seed(0)
    clips = _clips(rng)
    nets = SceneNets(TINY)
    samples = [(c, t) for c in range(len(clips)) for t in ffp_indices(clips[c])]
    r = train_ffp(nets, clips, samples, [], epochs=8, lr=2e-3, rng=np.random.default_rng(0), progress=False)
    assert r.history[-1]["train_loss"] < 0.8 * r.history[0]["train_loss"]
    samples = [(c, t) for c in range(len(clips)) for t in str_indices(clips[c])]
    before = [p.clone() for p in nets.ofp.parameters()]
    r = train_str(nets, clips, samples, [], epochs=8, lr=2e-3, rng=np.random.default_rng(0), progress=False)
    assert r.history[-1]["train_loss"] < 0.8 * r.history[0]["train_loss"]
    assert all(torch.equal(a, b) for a, b in zip(before, nets.ofp.parameters()))  # OFP frozen in the STR stage


def _write_folder(d: Path, frames, start=1):
    d.mkdir(parents=True)
    for i, f in enumerate(frames):
        cv2.imwrite(str(d / f"{start + i:04d}.png"), cv2.cvtColor(f, cv2.COLOR_RGB2BGR))
    return d


def test_train_checkpoint_score_roundtrip(tmp_path, rng):
    a = _write_folder(tmp_path / "clipA", _scene_frames(rng, 12, speed=(2.0, 0.5)))
    b = _write_folder(tmp_path / "clipB", _scene_frames(rng, 10, speed=(1.0, 1.0)), start=101)
    ckpt, hist = train_scene([f"{a}@10", f"{b}@10"], TINY, TrainOptions(epochs=1, progress=False), epochs_str=1,
                             size=SIZE, flow=DISFlow("ultrafast"), log=None, require_reference=False)
    assert ckpt.meta["clips"]["clipB"]["role"] == "validation"
    assert hist["train_clips"] == ["clipA"] and hist["val_clips"] == ["clipB"]
    assert len(hist["ffp"]) == len(hist["str"]) == 1 and ckpt.meta["ffp"]["val_loss"] == [hist["ffp"][0]["loss"]]
    assert (ckpt.meta["batch"], ckpt.meta["lr"], ckpt.meta["epochs"]) == (4, 2e-4, {"ffp": 1, "str": 1})  # Table 8
    cal = ckpt.calibration
    assert cal["ffp"].support == "real" and cal["str"].support == "positive"
    assert cal["ffp"].n == 12 - 4 and cal["str"].n == 12 - 3  # training clip only, its scored frames
    path = tmp_path / "scene.pt"
    ckpt.save(path)
    loaded = load_checkpoint(path, "scene")
    scorer = SceneScorer.from_checkpoint(path)
    assert scorer.calibration["str"].mean == pytest.approx(cal["str"].mean)
    # offline (CLI) == the streaming scorer == the training-time calibration pass
    out = tmp_path / "scores.csv"
    assert xen_run(["score", "scene", "--frames", str(a), "--fps", "10", "--checkpoint", str(path), "-o", str(out),
                    "--quiet"]) == 0
    rows = list(csv.DictReader(out.open()))
    assert [r["clip"] for r in rows] == ["clipA"] * 12
    assert [int(r["frame"]) for r in rows] == list(range(1, 13))
    assert [r["str"] == "" for r in rows[:4]] == [True, True, True, False]
    assert [r["ffp"] == "" for r in rows[:5]] == [True, True, True, True, False]
    feats = SceneFeatures(DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    from xen_core.inputs.video import read_clip

    clip = extract_clip("clipA", read_clip(a, fps=10), feats)
    ref = calibration_scores(SceneScorer.from_loaded(loaded), clip)
    got = np.array([float(r["str"]) if r["str"] else np.nan for r in rows])
    np.testing.assert_allclose(got, ref.columns["str"], rtol=1e-6, equal_nan=True)
    # a 20 fps folder is resampled to 10 Hz and keeps its file numbers
    assert xen_run(["score", "scene", "--frames", f"{b}@20", "--checkpoint", str(path), "-o", str(out),
                    "--quiet"]) == 0
    assert [int(r["frame"]) for r in csv.DictReader(out.open())] == list(range(101, 111, 2))


def test_cli_errors_exit_2(tmp_path, capsys):
    assert xen_run(["score", "scene", "--frames", str(tmp_path / "nope"), "--fps", "10", "-o",
                    str(tmp_path / "s.csv"), "--checkpoint", str(tmp_path / "none.pt")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "error" in err[0]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert xen_run(["train", "scene", "--frames", str(empty), "--fps", "10", "-o", str(tmp_path / "c.pt")]) == 2
    assert "no image files" in capsys.readouterr().err


def test_shipped_checkpoint_scores_a_dad_clip(shared_data):
    path = default_checkpoint_path("scene")
    assert path.is_file(), f"no shipped scene checkpoint at {path}"
    from xen_core.inputs.video import iter_frames

    scorer = SceneScorer.from_checkpoint(None)
    assert {"ffp", "str"} <= set(scorer.calibration.experts)
    clip = sorted((shared_data / "dad").iterdir())[0]
    out = [scorer.update(f) for f in iter_frames(clip, fps=20)]
    assert len(out) == 50 and out[3]["str"] is not None and out[4]["ffp"] is not None
    assert all(np.isfinite(o["ffp"]) for o in out[4:])


def test_random_crop_takes_one_window_of_every_tensor(rng):
    from xen_core.experts.scene.train import random_crop

    a = torch.arange(2 * 3 * 16 * 16, dtype=torch.float32).view(2, 3, 16, 16)
    b = a * 2
    ca, cb = random_crop([a, b], 8, np.random.default_rng(1))
    assert ca.shape == (2, 3, 8, 8) and torch.equal(cb, ca * 2)  # the same window in both
    y, x = divmod(int(ca[0, 0, 0, 0]), 16)
    assert torch.equal(ca, a[..., y:y + 8, x:x + 8])
    assert random_crop([a], None, rng)[0] is a
    with pytest.raises(XenError, match="multiple of 8"):
        random_crop([a], 12, rng)


def test_feature_cache_is_reused_and_keyed(tmp_path, rng):
    from xen_core.experts.scene.clips import load_clip
    from xen_core.inputs.video import parse_source

    folder = _write_folder(tmp_path / "clipC", _scene_frames(rng, 6))
    feats = SceneFeatures(DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    cache = tmp_path / "cache"
    first = load_clip(parse_source(f"{folder}@10"), feats, 10.0, cache)
    files = list(cache.glob("clipC-*.npz"))
    assert len(files) == 1
    again = load_clip(parse_source(f"{folder}@10"), feats, 10.0, cache)
    for k in ("numbers", "images", "flows", "disps"):
        np.testing.assert_array_equal(getattr(again, k), getattr(first, k))
    # another rate or another provider is another cache file
    load_clip(parse_source(f"{folder}@20"), feats, 10.0, cache)
    load_clip(parse_source(f"{folder}@10"), SceneFeatures(DISFlow("fast"), ExpansionDisparity(), SIZE), 10.0, cache)
    assert len(list(cache.glob("clipC-*.npz"))) == 3
    files[0].write_bytes(b"not an npz")
    with pytest.raises(XenError, match="unreadable feature cache"):
        load_clip(parse_source(f"{folder}@10"), feats, 10.0, cache)


def test_checkpoint_with_the_old_loss_reduction_keeps_its_scale(rng):
    """A checkpoint of the element-mean reduction (``loss_reduction`` "mean") is scored on its own scale, one of
    the pixel reduction on sum / HW."""
    frames = _scene_frames(rng, 5)
    cfg = scene_config(TINY, DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    assert cfg["loss_reduction"] == "pixel"
    torch.manual_seed(0)
    nets = SceneNets(TINY)
    new = _run(SceneScorer(nets, cfg), frames)[3]["str"]
    old = _run(SceneScorer(nets, {**cfg, "loss_reduction": "mean"}), frames)[3]["str"]
    # the same reconstruction: recompute both from the scorer's inputs
    sc = SceneScorer(nets, cfg)
    feats = [sc.features.update(f) for f in frames[:4]]
    with torch.no_grad():
        x = torch.cat([nets.ofp(flow_tensor(np.stack([f[1] for f in feats[1:]]))),
                       torch.from_numpy(feats[3][2])[None, None]], 1)
        rec = nets.str(x)
    assert new == pytest.approx(str_loss(rec, x, reduction="sum").item() / (SIZE[0] * SIZE[1]), rel=1e-5)
    assert old == pytest.approx(str_loss(rec, x, reduction="mean").item(), rel=1e-5)


#: Normal clips held out of every shipped checkpoint (never trained, validated or calibrated on).
HELD_OUT = ("udacity/solidWhiteRight.mp4", "normal_driving/driving_highway_640x360_24fps.mp4",
            "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4")


def _held_out_clip(shared_data, clip="udacity/solidWhiteRight.mp4"):
    """The shipped scorer and a held-out clip it never saw, streamed: (scorer, clip, ClipScores)."""
    path = default_checkpoint_path("scene")
    assert path.is_file(), f"no shipped scene checkpoint at {path}"
    if not (shared_data / clip).exists():
        pytest.skip(f"no {clip} in the shared data")
    from xen_core.inputs.video import iter_frames

    scorer = SceneScorer.from_checkpoint(None, runtime="torch")
    ckpt = load_checkpoint(path, "scene")
    val = [c for c, v in ckpt.meta["clips"].items() if v["role"] == "validation"]
    assert val == ["test_small2_1280x720_25fps"]
    assert not set(ckpt.meta["clips"]) & {Path(h).stem for h in HELD_OUT}  # held out: never trained or validated on
    assert not any(Path(h).stem in str(ckpt.meta.get("calibration_data")) for h in HELD_OUT)  # nor calibrated on
    assert not set(ckpt.meta["clips"]) & {d.name for d in (shared_data / "dad").iterdir()}  # no DAD frame, ever
    name = Path(clip).stem
    c = extract_clip(name, iter_frames(shared_data / clip), scorer.features)
    return scorer, c, calibration_scores(scorer, c)


@pytest.mark.parametrize("clip", HELD_OUT)
def test_shipped_str_beats_a_constant_reconstruction_on_held_out_data(shared_data, clip):
    scorer, clip, s = _held_out_clip(shared_data, clip)
    strs = s.columns["str"]
    # reference: reconstruct [f_hat_t, d_t] by its per-channel mean (a constant map, no TV)
    triv = []
    with torch.inference_mode():
        for t in np.where(~np.isnan(strs))[0]:
            x = torch.cat([scorer.nets.ofp(flow_tensor(clip.flows[t - 3:t])),
                           torch.from_numpy(np.ascontiguousarray(clip.disps[t]))[None, None]], 1)
            triv.append(float(str_loss(x.mean((2, 3), keepdim=True).expand_as(x), x, reduction="none")[0]))
    assert np.nanmean(strs) < np.mean(triv)


@pytest.mark.parametrize("clip", HELD_OUT)
def test_shipped_ffp_beats_copying_the_last_frame_on_held_out_data(shared_data, clip):
    from xen_core.experts.scene.scorer import image_tensor

    _, clip, s = _held_out_clip(shared_data, clip)
    ffp = s.columns["ffp"]
    imgs = (image_tensor(clip.images) + 1) / 2
    copy = neg_psnr(imgs[:-1], imgs[1:]).numpy()  # -PSNR of I_{t-1} taken as the prediction of I_t
    scored = np.where(~np.isnan(ffp))[0]
    assert np.mean(ffp[scored]) < np.mean(copy[scored - 1])


# ------------------------------------------------------------------------------ D-residual
def test_backward_warp_by_hand():
    img = torch.arange(12.0).view(1, 1, 3, 4)
    right = torch.zeros(1, 2, 3, 4)
    right[:, 0] = 1.0  # everything moves one pixel to the right: out(x) = img(x - 1), border replicated
    np.testing.assert_allclose(backward_warp(img, right)[0, 0].numpy(),
                               [[0, 0, 1, 2], [4, 4, 5, 6], [8, 8, 9, 10]], atol=1e-5)
    half = torch.zeros(1, 2, 3, 4)
    half[:, 1] = -0.5  # half a pixel up: out(y) = img(y + 0.5), bilinear
    np.testing.assert_allclose(backward_warp(img, half)[0, 0].numpy(),
                               [[2, 3, 4, 5], [6, 7, 8, 9], [8, 9, 10, 11]], atol=1e-5)
    assert torch.equal(backward_warp(img, torch.zeros(1, 2, 3, 4)), img)


def test_untrained_residual_nets_are_the_references():
    """D-residual: before training OFP predicts the last past flow and FFP the last frame warped by it."""
    torch.manual_seed(0)
    nets = SceneNets(TINY, residual=True).eval()
    flows = 3 * torch.randn(2, 6, 32, 32)
    img = torch.rand(2, 3, 32, 32) * 2 - 1
    with torch.no_grad():
        fhat = nets.ofp(flows)
        assert torch.equal(fhat, flows[:, -2:])
        np.testing.assert_allclose(nets.ffp(img, fhat).numpy(), backward_warp(img, fhat).clamp(-1, 1).numpy(), atol=1e-6)
    paper = SceneNets(TINY).eval()  # the paper's outputs (a config without "residual")
    with torch.no_grad():
        assert not torch.allclose(paper.ofp(flows), flows[:, -2:])


def test_residual_key_missing_means_the_old_networks():
    from xen_core.experts.scene.scorer import build_nets

    cfg = scene_config(TINY, DISFlow("ultrafast"), ExpansionDisparity(), SIZE)
    assert cfg["residual"] is True and any(d and d.startswith("D-residual") for d in cfg["deviations"])
    assert build_nets(cfg).residual and build_nets(cfg).ffp.residual
    old = {k: v for k, v in cfg.items() if k != "residual"}
    assert not build_nets(old).residual and not build_nets(old).ofp.residual


def test_trained_ffp_beats_copying_the_last_frame_on_a_fixture(tmp_path, rng):
    """The trivial-reference comparison on a small fixture: a held-out moving clip, PSNR of FFP vs copy."""
    a = _write_folder(tmp_path / "trainA", _scene_frames(rng, 14, speed=(2.0, 0.5)))
    b = _write_folder(tmp_path / "trainB", _scene_frames(rng, 14, speed=(-1.5, 1.0)), start=101)
    v = _write_folder(tmp_path / "val", _scene_frames(rng, 12, speed=(1.0, -1.0)), start=201)
    torch.manual_seed(0)
    ckpt, _ = train_scene([f"{a}@10", f"{b}@10", f"{v}@10"], TINY, epochs=3, epochs_str=1, size=SIZE,
                          flow=DISFlow("ultrafast"), progress=False, log=None)  # raises if it does not beat the copy
    best = ckpt.meta["ffp"]["val_terms"]
    assert best["neg_psnr"] < best["copy_neg_psnr"]
    # and streamed by the scorer on a clip it never saw
    from xen_core.inputs.video import read_clip
    from xen_core.experts.scene.scorer import image_tensor

    test = _write_folder(tmp_path / "test", _scene_frames(rng, 12, speed=(-2.0, -0.5)), start=301)
    scorer = SceneScorer.from_loaded(ckpt, runtime="torch")
    clip = extract_clip("test", read_clip(test, fps=10), scorer.features)
    ffp = calibration_scores(scorer, clip).columns["ffp"]
    imgs = (image_tensor(clip.images) + 1) / 2
    copy = neg_psnr(imgs[:-1], imgs[1:]).numpy()
    scored = np.where(~np.isnan(ffp))[0]
    assert np.mean(ffp[scored]) < np.mean(copy[scored - 1])


def test_training_fails_loudly_when_ffp_does_not_beat_the_copy(tmp_path, rng):
    a = _write_folder(tmp_path / "clipA", _scene_frames(rng, 10, speed=(2.0, 0.5)))
    b = _write_folder(tmp_path / "clipB", _scene_frames(rng, 10, speed=(1.0, 1.0)), start=101)
    with pytest.raises(XenError, match="FFP did not learn"):  # the paper's tanh output, 1 step: far from the copy
        train_scene([f"{a}@10", f"{b}@10"], TINY, epochs=1, epochs_str=1, size=SIZE, max_steps=1,
                    flow=DISFlow("ultrafast"), progress=False, log=None, residual=False, require_reference=True)
    # a --max-steps smoke run warns instead, and records it
    with pytest.warns(UserWarning, match="FFP did not learn.*smoke run"):
        ck, _ = train_scene([f"{a}@10", f"{b}@10"], TINY, epochs=1, epochs_str=1, size=SIZE, max_steps=1,
                            flow=DISFlow("ultrafast"), progress=False, log=None, residual=False)
    assert ck.meta["beats_copy"] is False


@pytest.mark.parametrize("period", [2, 3])
def test_scheduled_scores_are_the_full_rate_scores_of_their_frames(rng, period):
    """With ``period`` k the networks run on frames 0, k, 2k, ... only (``update(frame, score=False)``
    between: flow only); ``str`` of a scored frame and ``ffp`` of the frame after it (its prediction costs no
    network) are exactly the scores of every-frame scoring, the other frames have none."""
    from xen_core.experts.offline import ScoreSchedule, scheduled_update

    frames = _scene_frames(rng, 13)
    scorer = _scorer()
    full = _run(scorer, frames)
    sched = ScoreSchedule(period)
    scorer.reset()
    got = [scheduled_update(scorer, Frame(0.0, f), sched.due()) for f in frames]
    for t, (g, f) in enumerate(zip(got, full)):
        want_str = f["str"] if t % period == 0 else None
        want_ffp = f["ffp"] if t % period == 1 else None
        assert g.get("str") == want_str and g.get("ffp") == want_ffp, (t, g, f)
    assert sum(g.get("str") is not None for g in got) >= 2 and sum(g.get("ffp") is not None for g in got) >= 2


def test_update_flushes_subnormals_on_the_thread_that_runs_it():
    """The FTZ/DAZ flags are per thread: a scorer built on one thread and updated on another (a lifecycle node
    configured in one executor worker, its frames on another) sets them on the updating thread too."""
    import threading

    sc = _scorer()
    seen = {}

    def subnormal_survives() -> float:
        x = torch.full((4,), 2.0 ** -130, dtype=torch.float32)  # subnormal in float32 (made on this thread)
        return float((x * 1.5)[0])

    def worker():
        torch.set_flush_denormal(False)
        seen["before"] = subnormal_survives()
        sc.update(Frame(0.0, np.zeros((64, 64, 3), np.uint8), None, 0))
        seen["after"] = subnormal_survives()
        torch.set_flush_denormal(False)

    t = threading.Thread(target=worker)
    t.start()
    t.join(60)
    assert seen["before"] > 0 and seen["after"] == 0.0, seen
