"""Behavior expert: RoIAlign, score terms, lost-track bookkeeping, hidden states, causality, training."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from xen_core.experts.behavior import BehaviorConfig, BehaviorModel, BehaviorScorer, describe, parse_inputs
from xen_core.experts.behavior.roi_align import roi_align
from xen_core.experts.behavior.scorer import flow_features, object_score
from xen_core.errors import XenError
from xen_core.examples import synthetic_clip


def test_roi_align_linear_field_is_exact_at_bin_centres():
    h, w = 40, 60
    ii, jj = np.meshgrid(np.arange(h) + 0.5, np.arange(w) + 0.5, indexing="ij")
    field = torch.tensor(np.stack([0.3 * jj + 0.1 * ii + 2.0, -0.2 * jj + 0.5 * ii]), dtype=torch.float32)
    box = torch.tensor([[10.0, 5.0, 35.0, 30.0]])
    out = roi_align(field, box, out=5, sampling_ratio=2)[0].numpy()
    cx = 10.0 + (np.arange(5) + 0.5) * 5.0
    cy = 5.0 + (np.arange(5) + 0.5) * 5.0
    Y, X = np.meshgrid(cy, cx, indexing="ij")
    np.testing.assert_allclose(out[0], 0.3 * X + 0.1 * Y + 2.0, rtol=1e-5)
    np.testing.assert_allclose(out[1], -0.2 * X + 0.5 * Y, rtol=1e-5, atol=1e-5)
    assert roi_align(field, torch.zeros(0, 4)).shape == (0, 2, 5, 5)


def test_flow_features_normalised_units():
    flow = np.zeros((384, 672, 2), np.float32)
    flow[..., 0], flow[..., 1] = 6.72, -3.84  # uniform motion in pixels of the flow field
    f = flow_features(flow, np.array([[0.5, 0.5, 0.2, 0.2], [0.1, 0.9, 0.1, 0.1]]))
    assert f.shape == (2, 50)
    np.testing.assert_allclose(f[:, :25].numpy(), 0.01, rtol=1e-5)
    np.testing.assert_allclose(f[:, 25:].numpy(), -0.01, rtol=1e-5)


def test_object_score_terms_hand_values():
    preds = np.array([[0.50, 0.5, 0.1, 0.2], [0.52, 0.5, 0.1, 0.2], [0.54, 0.5, 0.1, 0.4]])
    std_sum = np.std([0.50, 0.52, 0.54]) + np.std([0.2, 0.2, 0.4])
    assert object_score(preds, scaled=False) == pytest.approx(std_sum / 4)
    assert object_score(preds, scaled=True) == pytest.approx(std_sum / 4 / np.mean([0.2, 0.2, 0.4]))
    # Fig. (height-scaling): same shift, small box -> higher scaled score
    small = np.array([[0.5, 0.5, 0.02, 0.04], [0.51, 0.5, 0.02, 0.04]])
    large = np.array([[0.5, 0.5, 0.2, 0.4], [0.51, 0.5, 0.2, 0.4]])
    assert object_score(small, False) == pytest.approx(object_score(large, False))
    assert object_score(small, True) > object_score(large, True)


class _ConstantVelocityDecoder(BehaviorModel):
    """Predicts cx + 0.01 k for the k-th step ahead, all else copied from the anchor."""

    def decode(self, anchor, h_box, h_flow, e_image=None):
        k = torch.arange(1, self.config.delta + 1, dtype=anchor.dtype)
        out = anchor[:, None].repeat(1, self.config.delta, 1)
        out[..., 0] += 0.01 * k
        return out


def test_lost_track_bookkeeping_follows_the_footnote():
    delta, h = 10, 0.2
    s = BehaviorScorer(_ConstantVelocityDecoder(BehaviorConfig()))
    box = [0.5, 0.5, 0.1, h]  # a static object; prediction for t made at s is 0.5 + 0.01 (t - s)
    seen = 15  # present at steps 0 .. 14
    for t in range(seen):
        v = s.score({1: box})
        if t < 2:
            assert v is None  # no object can have two predictions yet
            continue
        n = min(t, delta)  # footnote: t - 1 predictions in the first delta steps (1-based t)
        assert s.last_counts == {1: n}
        assert v == pytest.approx(0.01 * np.std(np.arange(1, n + 1)) / 4 / h, rel=1e-5)
        assert s.last_objects == 1
    for m in range(1, 13):  # lost: m steps after the last sighting, Delta t_lost = m - 1
        t = seen - 1 + m
        v = s.score({})
        n = delta - (m - 1)
        if m <= delta:
            assert s.last_counts == {1: n}  # footnote: delta - Delta t_lost predictions
        if n >= 2:
            assert v == pytest.approx(0.01 * np.std(np.arange(m, delta + 1)) / 4 / h, rel=1e-5)
            assert s.last_objects == 1
        else:
            assert v is None and s.last_objects == 0  # nothing to score: not observed
    assert 1 not in s.preds and 1 not in s.h_box  # forgotten after delta steps
    assert s.last_scores["unscaled"] is None


def test_min_predictions_counts_an_object_only_with_the_whole_horizon():
    """min_predictions = delta (the shipped model): a new track is not scored until delta predictions exist."""
    s = BehaviorScorer(_ConstantVelocityDecoder(BehaviorConfig(min_predictions=10)))
    box = [0.5, 0.5, 0.1, 0.2]
    out = [s.score({1: box}) for _ in range(13)]
    assert all(v is None for v in out[:10])  # steps 0..9: at most 9 predictions for the step
    assert s.last_counts == {1: 10} and out[10] is not None and out[10] > 0


def test_warm_up_is_not_ready_and_no_long_track_is_nothing_to_score():
    """The first min_predictions steps after reset are the warm-up (no track can be long enough yet); then a
    None means no object in view with enough predictions: nothing to score."""
    s = BehaviorScorer(_ConstantVelocityDecoder(BehaviorConfig(min_predictions=4)))
    box = [0.5, 0.5, 0.1, 0.2]
    frames = [{1: box}] * 6 + [{}] * 12 + [{2: box}] * 6
    out, nothing = [], []
    for b in frames:
        out.append(s.score(b))
        nothing.append(s.nothing_to_score)
    assert [v is None for v in out[:4]] == [True] * 4 and nothing[:4] == [False] * 4  # warm-up
    assert all(n == (v is None) for v, n in zip(out[4:], nothing[4:]))  # after it, a None is nothing to score
    # track 1 (steps 0-5) is scored while the step has 4 of its predictions (up to step 12), then nothing
    assert all(v is not None for v in out[4:13]) and all(nothing[13:18])
    # track 2 (from step 18) is scored once it has 4 predictions for the step: step 22
    assert nothing[18:22] == [True] * 4 and out[22] is not None
    s.reset()
    assert s.score({1: box}) is None and not s.nothing_to_score


def test_hidden_state_carried_since_first_appearance_and_through_gaps():
    torch.manual_seed(0)
    model = BehaviorModel(BehaviorConfig())
    s = BehaviorScorer(model)
    boxes = [np.array([0.3 + 0.01 * k, 0.5, 0.1, 0.2]) for k in range(6)]
    s.score({7: boxes[0]})
    s.score({7: boxes[1], 8: boxes[0]})
    s.score({8: boxes[1]})  # 7 missing for one step: state kept
    for b in boxes[2:]:
        s.score({7: b})
    h = torch.zeros(1, 512)
    with torch.no_grad():
        for b in boxes:
            h, _ = model.encode(torch.tensor(b[None], dtype=torch.float32), None, h, None)
    torch.testing.assert_close(s.h_box[7], h)


def test_no_objects_is_not_observed_and_bad_boxes_are_counted():
    s = BehaviorScorer(BehaviorModel(BehaviorConfig()))
    assert s.score({}) is None and s.score({}) is None
    assert s.score({}) is None  # no object: nothing to score (not 0, which would be a strongly normal value)
    assert s.score({1: [np.nan, 0.5, 0.1, 0.1], 2: [2.0, 0.5, 0.1, 0.1]}) is None
    assert s.bad_boxes == 2 and s.bad_box_reasons == {"nonfinite": 1, "out_of_image": 1}


def test_causality_prefix_scores_do_not_change():
    torch.manual_seed(0)
    frames = [b for _, b in synthetic_clip(n_frames=40, n_tracks=5, seed=4).iter_frames()]
    s = BehaviorScorer(BehaviorModel(BehaviorConfig()))
    full = [s.score(b) for b in frames]
    s.reset()
    prefix = [s.score(b) for b in frames[:25]]
    assert prefix == full[:25] and any(v for v in full if v)


def test_modalities_run_and_image_needs_weights(monkeypatch, tmp_path):
    from xen_core.experts.behavior import backbone as bb

    assert parse_inputs("box+flow") == ("box", "flow") and parse_inputs("image,box,flow") == ("box", "flow", "image")
    with pytest.raises(XenError):
        parse_inputs("box,image")  # not a Table 6 row
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    flow = rng.normal(0, 2, (384, 672, 2)).astype(np.float32)
    image = rng.integers(0, 255, (360, 640, 3), dtype=np.uint8)
    boxes = {1: [0.5, 0.5, 0.1, 0.2], 2: [0.2, 0.6, 0.05, 0.1]}
    s = BehaviorScorer(BehaviorModel(BehaviorConfig(inputs=("box", "flow"))))
    vals = [s.score(boxes, flow=flow if k else None) for k in range(4)]
    assert vals[3] > 0 and s.missing_inputs == {"flow": 1} and s.inputs == ("box", "flow")
    cfg = BehaviorConfig(inputs=("box", "flow", "image"))
    s = BehaviorScorer(BehaviorModel(cfg), backbone=bb.MobileNetV2Trunk().eval())  # random trunk: shapes only
    vals = [s.score(boxes, flow=flow, image=image) for _ in range(3)]
    assert vals[2] > 0
    monkeypatch.setattr(bb, "WEIGHTS_FILE", tmp_path / "none.pt")
    with pytest.raises(XenError, match="fetch_backbone_weights"):
        BehaviorScorer(BehaviorModel(cfg))


def test_backbone_weights_load_when_fetched():
    from xen_core.experts.behavior import backbone as bb

    if not bb.WEIGHTS_FILE.is_file():
        pytest.skip(f"MobileNetV2 weights not fetched ({bb.SETUP_COMMAND})")
    net = bb.load_backbone()
    out = net(bb.preprocess(np.zeros((360, 640, 3), np.uint8), (256, 256)))
    assert out.shape == (1, 320, 8, 8) and not any(p.requires_grad for p in net.parameters())


def test_training_loss_falls_box_only(tmp_path):
    from xen_core.experts.behavior.train import train_behavior

    torch.set_num_threads(1)
    clips = {f"c{k}": synthetic_clip(f"c{k}", n_frames=60, n_tracks=6, seed=k, noise=0.0005) for k in range(4)}
    ck, hist = train_behavior(clips, BehaviorConfig(), epochs=50, max_steps=25, lr=5e-4, seed=0, progress=False,
                              check=False)
    tl = hist["train_loss"]
    assert np.mean(tl[-5:]) < 0.5 * np.mean(tl[:3])
    assert "beh" in ck.calibration.experts and "calibration_unscaled" in ck.meta
    path = tmp_path / "beh.pt"
    ck.save(path)
    s = BehaviorScorer.from_checkpoint(path)
    su = BehaviorScorer.from_checkpoint(path, score="unscaled")
    frames = [b for _, b in clips["c1"].iter_frames()]
    a, b = [s.score(f) for f in frames], [su.score(f) for f in frames]
    assert s.score_mode == "scaled" and su.score_mode == "unscaled" and a != b
    assert su.calibration["beh"].threshold != s.calibration["beh"].threshold


def test_constant_velocity_reference_hand_values():
    from xen_core.experts.behavior.train import constant_velocity

    x_t = torch.tensor([[0.50, 0.40, 0.10, 0.20]])
    x_prev = torch.tensor([[0.48, 0.41, 0.10, 0.19]])
    cv = constant_velocity(x_t, x_prev, 3)
    np.testing.assert_allclose(cv[0, 2].numpy(), [0.56, 0.37, 0.10, 0.23], rtol=1e-6)  # X_t + 3 (X_t - X_t-1)
    np.testing.assert_allclose(constant_velocity(x_t, x_t, 2)[0].numpy(), np.tile(x_t.numpy(), (2, 1)))
    # a shrinking box keeps >= 1/4 of its size: h = max(0.20 - 10 * 0.05, 0.05)
    assert float(constant_velocity(x_t, torch.tensor([[0.5, 0.4, 0.1, 0.25]]), 10)[0, 9, 3]) == pytest.approx(0.05)


def test_velocity_prior_starts_at_constant_velocity_and_is_causal():
    """Deviation: with the prior the untrained decoder (zero last layer) predicts constant velocity exactly,
    X_t + k (X_t - X_{t-1}) in all four coordinates; older configs have no prior."""
    torch.manual_seed(0)
    m = BehaviorModel(BehaviorConfig(velocity_prior=True))
    x_t = torch.tensor([[0.50, 0.40, 0.10, 0.20]])
    x_prev = torch.tensor([[0.48, 0.41, 0.10, 0.16]])
    hb, _ = m.init_state(1)
    with torch.no_grad():
        pred = m.decode(x_t, hb, None, None, x_prev)[0]
    k = np.arange(1, 11)[:, None]
    expect = np.c_[0.50 + 0.02 * k, 0.40 - 0.01 * k, 0.10 * np.ones_like(k), 0.20 + 0.04 * k]
    np.testing.assert_allclose(pred.numpy(), expect, rtol=1e-5)
    assert BehaviorConfig.from_dict({"inputs": ["box"]}).velocity_prior is False  # older checkpoints: no prior
    # streaming: the scorer feeds X_{t-1} of tracks seen at t-1; prefix invariance
    frames = [b for _, b in synthetic_clip(n_frames=40, n_tracks=5, seed=4).iter_frames()]
    s = BehaviorScorer(m)
    full = [s.score(b) for b in frames]
    s.reset()
    assert [s.score(b) for b in frames[:25]] == full[:25]
    # a constant-velocity track is predicted exactly, so its predictions for one step agree: score 0
    s.reset()
    for t in range(14):  # from t = 11 on, the first-step (V = 0) prediction is older than delta
        v = s.score({1: [0.3 + 0.01 * t, 0.5, 0.1, 0.2]})
    assert v == pytest.approx(0.0, abs=1e-6)


def test_training_fails_loudly_when_constant_velocity_wins():
    from xen_core.experts.behavior.train import train_behavior

    torch.set_num_threads(1)
    # synthetic tracks move at constant velocity: CV is exact and a few steps of the paper's decoder lose to it
    clips = {f"c{k}": synthetic_clip(f"c{k}", n_frames=40, n_tracks=4, seed=k, noise=0.0) for k in range(3)}
    with pytest.raises(XenError, match="constant-velocity"):
        train_behavior(clips, BehaviorConfig(), epochs=1, max_steps=2, seed=0, progress=False)


def test_trains_on_real_kitti_and_stays_at_or_below_constant_velocity(shared_data):
    """A short run on a few real KITTI sequences: far better than copying the last box on held-out sequences, and
    (started at constant velocity by the prior) not worse than it. Beating constant velocity outright takes the
    full data (the trainer's check, run by the shipped model's training); 100 steps on 4 sequences do not."""
    from xen_core.experts.behavior.train import horizon_errors, prepare_runs, train_behavior, windows
    from xen_core.inputs.tracks import read_tracks

    torch.set_num_threads(1)
    kitti = shared_data / "kitti_tracking" / "label_02"
    train = read_tracks([kitti / f"{n}.txt" for n in ("0000", "0004", "0006", "0008")], "kitti")
    held = read_tracks([kitti / f"{n}.txt" for n in ("0013", "0014")], "kitti")
    cfg = BehaviorConfig(velocity_prior=True)
    ck, hist = train_behavior(train, cfg, epochs=4, max_steps=100, lr=1e-4, seed=0, progress=False, check=False)
    model = BehaviorModel(BehaviorConfig.from_dict(ck.config))
    model.load_state_dict(ck.state_dict)
    runs, _ = prepare_runs(held, model.config)
    e = horizon_errors(model, runs, windows(runs), None)
    assert e["loss"] < 0.6 * e["copy"] and e["loss"] < 1.02 * e["cv"], e
    assert len(ck.meta["validation_per_horizon"]["cv"]) == 10


def test_describe_rows():
    rows = {r["profile"]: r for r in describe()}
    assert set(rows) == {"box", "box+flow", "box+flow+image"}
    bf = rows["box+flow"]
    assert 3.0e6 < bf["params"] < 3.5e6 and 10.0e6 < bf["flops"] < 11.0e6
    assert rows["box+flow+image"]["flops"] == pytest.approx(10.74e6, rel=0.01)


def test_shipped_default_checkpoint_is_box_only():
    from xen_core.checkpoint import default_checkpoint_path

    assert default_checkpoint_path("behavior").is_file(), "no shipped behavior checkpoint"
    s = BehaviorScorer.from_checkpoint(None)
    assert s.inputs == ("box",) and s.calibration["beh"].threshold > 0
    assert "non-commercial" in s.meta["licence"] and "0013" not in s.meta["train_clips"] + s.meta["val_clips"]
    assert BehaviorScorer.from_checkpoint(None, score="unscaled").calibration["beh"].threshold > 0


def test_video_frame_source_rewinds_for_a_second_pass(tmp_path):
    """Training reads a clip twice (inputs, then calibration): a video source must rewind."""
    import cv2
    import numpy as np

    from xen_core.inputs.frames import FrameSource

    path = tmp_path / "clip.avi"
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (32, 24))
    for k in range(8):
        w.write(np.full((24, 32, 3), 30 * k, np.uint8))
    w.release()
    src = FrameSource(path)
    late = src.get(6)
    early = src.get(2)  # an earlier frame after a later one
    assert early is not None and late is not None
    assert abs(float(early.mean()) - 30.0) < 8 and abs(float(late.mean()) - 150.0) < 8
    assert src.get(9) is None
