"""Interaction expert: anchor transform, eq. (im-loss), pair queue, streaming scorer, training, CLI."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.experts.interaction import GRUAE, InteractionConfig, InteractionScorer, describe
from xen_core.experts.interaction.model import anchor_transform, interaction_loss, inverse_anchor_transform, loss_scales
from xen_core.experts.interaction.scorer import distance_score, select_pairs
from xen_core.examples import synthetic_clip


def test_anchor_transform_hand_values():
    anchor = torch.tensor([0.5, 0.4, 0.2, 0.1])
    p = torch.tensor([0.1, -0.05, np.log(2.0), 0.0])
    np.testing.assert_allclose(anchor_transform(anchor, p).numpy(), [0.6, 0.35, 0.4, 0.1], rtol=1e-6)
    box = torch.tensor([0.3, 0.3, 0.05, 0.4])
    np.testing.assert_allclose(anchor_transform(anchor, inverse_anchor_transform(anchor, box)).numpy(), box.numpy(),
                               rtol=1e-6)
    # P = 0 reproduces the anchor (the first step of a trained model, endnote)
    np.testing.assert_allclose(anchor_transform(anchor, torch.zeros(4)).numpy(), anchor.numpy())


def _pair():
    i = np.array([[0.10, 0.50, 0.04, 0.08], [0.12, 0.50, 0.04, 0.08], [0.14, 0.50, 0.04, 0.08]])
    j = np.array([[0.60, 0.55, 0.10, 0.20], [0.60, 0.55, 0.10, 0.20], [0.60, 0.55, 0.10, 0.26]])
    return i, j


def test_loss_terms_hand_computed():
    i, j = _pair()
    x = torch.tensor(np.concatenate([i, j], 1)[None])
    # lambda_h = mean height over 2 objects x 3 steps
    lam_h = (0.08 * 3 + 0.20 + 0.20 + 0.26) / 6
    # lambda_std = mean over the 8 coordinates of the population STD over time
    std_i_cx = np.std([0.10, 0.12, 0.14])
    std_j_h = np.std([0.20, 0.20, 0.26])
    lam_std = (std_i_cx + std_j_h) / 8
    lh, ls = loss_scales(x, tau_std=1e-6)
    assert float(lh) == pytest.approx(lam_h, rel=1e-6)
    assert float(ls) == pytest.approx(lam_std, rel=1e-6)
    # an error of 0.01 on cx of box i at k=2 and 0.02 on h of box j at k=3
    xt = x.clone()
    xt[0, 1, 0] += 0.01
    xt[0, 2, 7] += 0.02
    expected = np.sqrt(0.01**2 / (lam_h * lam_std)) + np.sqrt(0.02**2 / (lam_h * lam_std))
    assert float(interaction_loss(xt, x, tau_std=1e-6)) == pytest.approx(expected, rel=1e-4)
    # tau_std bounds lambda_std from below
    tau = 0.05
    assert float(loss_scales(x, tau)[1]) == tau
    expected_tau = np.sqrt(0.01**2 / (lam_h * tau)) + np.sqrt(0.02**2 / (lam_h * tau))
    assert float(interaction_loss(xt, x, tau_std=tau)) == pytest.approx(expected_tau, rel=1e-4)
    assert float(interaction_loss(x, x)) == pytest.approx(0.0, abs=1e-4)


def test_distance_score_hand_value():
    i, j = _pair()
    # k=3: |0.14-0.60| - 0.07 + |0.50-0.55| - (0.08+0.26)/2 = 0.39 + 0.05 - 0.17 = 0.27 (the minimum)
    assert distance_score(i, j) == pytest.approx(0.27)


def test_pair_queue_ordering_and_capacity():
    rng = np.random.default_rng(1)
    windows = {}
    for t in range(9):  # 36 pairs
        c = rng.uniform(0.1, 0.9, 2)
        windows[t * 10] = np.tile([*c, 0.05, 0.1], (3, 1)) + rng.normal(0, 0.002, (3, 4))
    q = select_pairs(windows, 20)
    assert len(q) == 20
    ds = [d for d, _, _ in q]
    assert ds == sorted(ds)
    all_ds = sorted(distance_score(windows[a], windows[b]) for a in windows for b in windows if a < b)
    np.testing.assert_allclose(ds, all_ds[:20])
    for _, a, b in q:  # canonical order: the left box first
        assert windows[a][0, 0] <= windows[b][0, 0]
    assert len(select_pairs(windows, 100)) == 36
    assert select_pairs({1: windows[0]}, 20) == []


def _frames(clip):
    return [b for _, b in clip.iter_frames()]


def test_scorer_window_readiness_and_zero():
    torch.manual_seed(0)
    s = InteractionScorer(GRUAE())
    b = [0.5, 0.5, 0.1, 0.1]
    assert s.score({1: b, 2: [0.7, 0.5, 0.1, 0.1]}) is None
    assert s.score({1: b, 2: [0.7, 0.5, 0.1, 0.1]}) is None
    assert s.score({1: b, 2: [0.7, 0.5, 0.1, 0.1]}) > 0  # T_int = 3 frames seen
    assert s.score({1: b}) is None  # no pair present over the whole window: nothing to score, not observed
    assert s.score({1: b, 2: [0.7, 0.5, 0.1, 0.1]}) is None  # 2 missing at t-1
    assert s.score({}) is None
    assert s.score({1: [np.nan, 0, 0, 0], 2: [0.5, 0.5, -1, 0.1]}) is None  # bad boxes counted, no exception
    assert s.bad_boxes == 2
    s.reset()
    assert s.score({1: b, 2: b}) is None


def test_scorer_tells_not_ready_from_nothing_to_score():
    """A None of the first T_int - 1 frames is the warm-up; a None with a whole window but no pair is
    "nothing to score"; a score clears it."""
    torch.manual_seed(0)
    s = InteractionScorer(GRUAE())
    pair = {1: [0.5, 0.5, 0.1, 0.1], 2: [0.7, 0.5, 0.1, 0.1]}
    seen = []
    for boxes in (pair, pair, pair, {1: pair[1]}, {}, pair, pair, pair):
        v = s.score(boxes)
        seen.append((v is None, s.nothing_to_score))
    assert seen == [(True, False), (True, False), (False, False), (True, True), (True, True),
                    (True, True), (True, True), (False, False)]  # 2 absent at t-1, t-2: no pair in the window
    s.reset()
    assert s.score({}) is None and not s.nothing_to_score


def test_scorer_is_mean_over_queued_pairs_in_one_batch(monkeypatch):
    torch.manual_seed(0)
    model = GRUAE(InteractionConfig(n_max=2))
    s = InteractionScorer(model)
    calls = []
    orig = GRUAE.forward

    def spy(self, x):
        calls.append(x.shape[0])
        return orig(self, x)

    monkeypatch.setattr(GRUAE, "forward", spy)
    boxes = {1: [0.2, 0.5, 0.1, 0.1], 2: [0.3, 0.5, 0.1, 0.1], 3: [0.9, 0.5, 0.1, 0.1]}
    for _ in range(3):
        v = s.score(boxes)
    assert calls == [2]  # 3 pairs, queue capacity 2, one forward pass
    assert [(i, j) for i, j, _, _ in s.last_pairs] == [(1, 2), (2, 3)]  # the two closest pairs
    assert v == pytest.approx(np.mean([l for *_, l in s.last_pairs]))


def test_causality_prefix_scores_do_not_change():
    torch.manual_seed(0)
    model = GRUAE()
    frames = _frames(synthetic_clip(n_frames=50, n_tracks=8, seed=2))
    s = InteractionScorer(model)
    full = [s.score(b) for b in frames]
    s.reset()
    prefix = [s.score(b) for b in frames[:30]]
    assert prefix == full[:30]
    assert any(v and v > 0 for v in full)


def test_training_loss_falls_and_checkpoint_roundtrip(tmp_path):
    from xen_core.experts.interaction.train import train_interaction

    torch.set_num_threads(1)
    clips = {f"c{k}": synthetic_clip(f"c{k}", n_frames=60, n_tracks=8, seed=k) for k in range(4)}
    # the paper's decoder (residual="none"): its loss starts at copying the anchor and must fall; the residual
    # decoder starts at the window's line (test_box_references.py)
    ck, hist = train_interaction(clips, InteractionConfig(residual="none"), epochs=50, max_steps=60, batch_size=64,
                                 lr=2e-3, seed=0, progress=False, check=False)
    tl = hist["train_loss"]
    assert np.mean(tl[-10:]) < 0.7 * np.mean(tl[:5])
    assert "int" in ck.calibration.experts and ck.meta["validation_loss"] == hist["best_val_loss"]
    path = tmp_path / "int.pt"
    ck.save(path)
    s1 = InteractionScorer.from_checkpoint(path)
    assert s1.calibration["int"].threshold == ck.calibration["int"].threshold
    s2 = InteractionScorer(GRUAE(InteractionConfig.from_dict(ck.config)))
    s2.model.load_state_dict(ck.state_dict)
    frames = _frames(clips["c0"])
    assert [s1.score(b) for b in frames] == [s2.score(b) for b in frames]


def test_train_options_object_equals_keywords_and_defaults():
    """TrainOptions is the trainers' one option set: an options object trains exactly as the same keywords."""
    from xen_core.experts.interaction.train import train_interaction
    from xen_core.train_options import INTERACTION_DEFAULTS, TrainOptions

    torch.set_num_threads(1)
    clips = {f"c{k}": synthetic_clip(f"c{k}", n_frames=40, n_tracks=6, seed=k) for k in range(3)}
    cfg = InteractionConfig(residual="none")
    a, ha = train_interaction(clips, cfg, TrainOptions(epochs=2, max_steps=4, batch_size=16, lr=2e-3, seed=3,
                                                       progress=False, meta={"x": 1}), check=False)
    b, hb = train_interaction(clips, InteractionConfig(residual="none"), epochs=2, max_steps=4, batch_size=16,
                              lr=2e-3, seed=3, progress=False, meta={"x": 1}, check=False)
    assert ha["train_loss"] == hb["train_loss"] and len(ha["train_loss"]) == 4
    assert (a.meta["batch_size"], a.meta["lr"], a.meta["seed"], a.meta["x"]) == (16, 2e-3, 3, 1)
    # keywords win over the object; fields left None get the trainer's defaults
    opts = TrainOptions.resolve(TrainOptions(lr=1.0, seed=5), {"lr": 0.5}, INTERACTION_DEFAULTS)
    assert (opts.lr, opts.seed, opts.epochs, opts.batch_size) == (0.5, 5, 10, 64)  # Table 8's batch
    assert TrainOptions.resolve(None, {}, INTERACTION_DEFAULTS).lr == 2e-4  # Table 8
    with pytest.raises(TypeError, match=r"unknown training option\(s\) epoch \(known: epochs"):
        train_interaction(clips, cfg, epoch=1)


def test_relative_units_hand_values_and_roundtrip():
    from xen_core.experts.interaction.model import relative_units

    i, j = _pair()
    x = torch.tensor(np.concatenate([i, j], 1)[None], dtype=torch.float64)
    u, scale = relative_units(x, gain=10.0)
    lam_h = (0.08 * 3 + 0.20 + 0.20 + 0.26) / 6
    # box i moves cx by 0.02 per step: u = 0.02 k / (lam_h / 10); box j grows h by a factor 1.3 at k = 3
    np.testing.assert_allclose(u[0, :, 0].numpy(), [0.0, 0.02 / (lam_h / 10), 0.04 / (lam_h / 10)], rtol=1e-9)
    np.testing.assert_allclose(u[0, :, 7].numpy(), [0.0, 0.0, 10 * np.log(1.3)], rtol=1e-9)
    assert float(u[0, 0].abs().max()) == 0.0  # the window starts at its anchors
    # P = scale * u are the anchor parameters that give the boxes back (eq. new-box-from-anchor-box)
    anchor = x[:, :1].reshape(1, 1, 2, 4)
    back = anchor_transform(anchor, (u * scale).reshape(1, 3, 2, 4)).reshape(1, 3, 8)
    torch.testing.assert_close(back, x)


def test_config_deviations_and_legacy_checkpoints():
    cfg = InteractionConfig()
    assert cfg.latent_relu is False and cfg.input_norm == "anchor"
    assert [type(m).__name__ for m in GRUAE(cfg).phi_z] == ["Linear"]  # deviation 1: linear bottleneck
    assert InteractionConfig.from_dict(cfg.to_dict()) == cfg
    # a legacy checkpoint (none of the deviations' keys) loads with the behaviour it was trained with
    old = {k: v for k, v in cfg.to_dict().items() if k not in ("latent_relu", "input_norm", "input_gain", "residual")}
    legacy = InteractionConfig.from_dict(old)
    assert legacy.latent_relu is True and legacy.input_norm == "none" and legacy.residual == "none"
    assert [type(m).__name__ for m in GRUAE(legacy).phi_z] == ["Linear", "ReLU"]
    with pytest.raises(XenError, match="input_norm"):
        InteractionConfig(input_norm="bogus")
    with pytest.raises(XenError, match="needs input_norm='anchor'"):
        InteractionConfig(input_norm="none")  # deviation 3 works in the anchor-relative units
    assert cfg.residual == "linear_fit"


def test_reference_losses_hand_values():
    from xen_core.experts.interaction.train import reference_losses

    i, j = _pair()
    x = torch.tensor(np.concatenate([i, j], 1)[None])
    refs = reference_losses(x, tau_std=1e-6)
    # box i moves linearly (extrapolation exact); box j: h 0.20 -> 0.26 at k = 3 (extrapolation misses 0.06)
    lam_h, lam_std = (float(v) for v in loss_scales(x, 1e-6))
    d = np.sqrt(lam_h * lam_std)
    assert refs["linear_extrapolation"] == pytest.approx(0.06 / d, rel=1e-4)
    assert refs["copy_anchor"] == pytest.approx((0.02 + 0.04 + 0.06) / d, rel=1e-4)


def test_collapsed_latent_stops_training(monkeypatch):
    """A dead ReLU bottleneck (a latent that has collapsed to zero) must fail loudly, not ship."""
    from xen_core.experts.interaction import train as tr

    class DeadLatent(GRUAE):
        def __init__(self, config=None):
            super().__init__(config)
            torch.nn.init.constant_(self.phi_z[0].bias, -1e3)  # every unit negative before the ReLU

    clips = {f"c{k}": synthetic_clip(f"c{k}", n_frames=40, n_tracks=6, seed=k) for k in range(3)}
    monkeypatch.setattr(tr, "GRUAE", DeadLatent)
    with pytest.raises(XenError, match="latent collapsed"):
        tr.train_interaction(clips, InteractionConfig(latent_relu=True), epochs=3, max_steps=3, progress=False,
                             check=False)
    # the same run with the linear bottleneck passes the check, and its latent varies across windows (the
    # paper's decoder: the residual one starts from a zero last layer, so z gets no gradient in 3 steps)
    monkeypatch.setattr(tr, "GRUAE", GRUAE)
    _, hist = tr.train_interaction(clips, InteractionConfig(residual="none"), epochs=1, max_steps=3, progress=False,
                                   check=False)
    assert hist["best"]["latent_var"] > 1e-3
    with pytest.raises(XenError, match="latent collapsed"):
        tr.check_latent(0.0)


def test_trains_on_real_kitti_and_beats_copy_anchor(shared_data):
    """A short run on a few real KITTI sequences beats copying the anchor box on held-out sequences."""
    from xen_core.experts.interaction.train import evaluate, pair_samples, reference_losses, train_interaction
    from xen_core.inputs.tracks import read_tracks

    torch.set_num_threads(1)
    kitti = shared_data / "kitti_tracking" / "label_02"
    train = read_tracks([kitti / f"{n}.txt" for n in ("0000", "0004", "0006", "0008")], "kitti")
    held = read_tracks([kitti / f"{n}.txt" for n in ("0013", "0014")], "kitti")
    # 200 steps do not yet beat the window's line (the shipped model does: test_box_references.py)
    ck, hist = train_interaction(train, epochs=2, max_steps=200, lr=1e-3, seed=0, progress=False, check=False)
    model = GRUAE(InteractionConfig.from_dict(ck.config))
    model.load_state_dict(ck.state_dict)
    xh = torch.from_numpy(np.concatenate(list(pair_samples(held, model.config).values())))
    refs = reference_losses(xh, model.config.tau_std)
    got = evaluate(model, xh)
    assert got["loss"] < 0.85 * refs["copy_anchor"], (got, refs)
    assert got["latent_var"] > 1e-3


def test_describe_near_table7():
    (row,) = describe()
    assert set(row) == {"model", "profile", "params", "flops", "paper_params", "paper_flops", "note"}
    # hand count: enc MLP 288+2112, GRU 3*(64*128+128*128+2*128), phi_z 516, dec MLP 416+2112,
    # GRU again, psi 8256+520, SOS 8
    gru = 3 * (64 * 128 + 128 * 128 + 2 * 128)
    assert row["params"] == 288 + 2112 + gru + 516 + 416 + 2112 + gru + 8256 + 520 + 8
    assert 0.15e6 < row["params"] < 0.25e6 and 0.4e6 < row["flops"] < 0.6e6


def test_cli_errors_and_score(tmp_path, capsys):
    from xen_core.cli import run
    from xen_core.scores.io import read_scores_csv

    p = tmp_path / "clipA.csv"
    rows = ["frame,track_id,label,x1,y1,x2,y2,score"]
    for f in range(1, 41):
        rows += [f"{f},1,car,{100 + f},100,{140 + f},130,0.9", f"{f},2,car,{300 - f},110,{330 - f},135,0.9"]
    p.write_text("\n".join(rows) + "\n")
    assert run(["score", "interaction", "--tracks", str(p), "-o", str(tmp_path / "s.csv")]) == 2
    assert "image-size" in capsys.readouterr().err
    assert run(["score", "interaction", "--tracks", str(tmp_path / "nope.csv"), "--image-size", "640x360",
                "-o", str(tmp_path / "s.csv")]) == 2
    torch.manual_seed(0)
    ck = Checkpoint("interaction", InteractionConfig().to_dict(), GRUAE().state_dict())
    ck.save(tmp_path / "m.pt")
    assert run(["score", "interaction", "--tracks", str(p), "--image-size", "640x360", "--fps", "20",
                "--checkpoint", str(tmp_path / "m.pt"), "-o", str(tmp_path / "s.csv"), "--no-progress"]) == 0
    sc = read_scores_csv(tmp_path / "s.csv")["clipA"]
    assert list(sc.frames[:3]) == [1, 3, 5]  # 20 fps in, 10 Hz model rate, input frame numbers kept
    assert np.isnan(sc.columns["int"][:2]).all() and (sc.columns["int"][2:] > 0).all()


def test_shipped_default_checkpoint():
    from xen_core.checkpoint import default_checkpoint_path

    assert default_checkpoint_path("interaction").is_file(), "no shipped interaction checkpoint"
    s = InteractionScorer.from_checkpoint(None)
    assert s.calibration["int"].threshold > 0 and "non-commercial" in s.meta["licence"]
    assert "0013" not in s.meta["train_clips"] + s.meta["val_clips"]  # held out for the false-alarm numbers
