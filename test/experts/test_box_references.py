"""The box experts' residual designs start at their trivial references and are measured against them.

* interaction (deviation 3): an untrained GRU-AE reconstructs the least-squares line through the window;
* behavior (velocity prior + velocity input): an untrained model predicts constant velocity exactly, and its
  box features carry the last step in box units;
* a short training run on a small fixture (braking objects: constant velocity overshoots) beats constant
  velocity at every horizon on held-out fixture clips;
* the shipped checkpoints beat their references on held-out KITTI 0013-0015 (real data).
"""
import numpy as np
import pytest
import torch

from xen_core.experts.behavior.model import VELOCITY_GAIN, BehaviorConfig, BehaviorModel, constant_velocity_boxes
from xen_core.experts.interaction.model import GRUAE, InteractionConfig, interaction_loss, linear_fit
from xen_core.experts.interaction.train import reference_losses
from xen_core.inputs.tracks import TrackClip


def test_linear_fit_by_hand():
    u = torch.tensor([[[0.0], [1.0], [5.0]]])  # least squares through (0,0), (1,1), (2,5): slope 2.5, mean 2
    np.testing.assert_allclose(linear_fit(u)[0, :, 0].numpy(), [2 - 2.5, 2.0, 2 + 2.5], atol=1e-6)
    line = torch.tensor([[[1.0, -2.0], [3.0, -2.5], [5.0, -3.0]]])
    np.testing.assert_allclose(linear_fit(line).numpy(), line.numpy(), atol=1e-6)


def test_untrained_interaction_reconstructs_the_window_line(rng):
    model = GRUAE(InteractionConfig()).eval()
    x = np.zeros((16, 3, 8), np.float32)
    for b in range(16):
        for j in range(2):
            c = rng.uniform(0.2, 0.8, 2)
            v = rng.normal(0, 0.01, 2)
            size = rng.uniform(0.05, 0.2, 2)
            for k in range(3):
                x[b, k, 4 * j:4 * j + 4] = [*(c + k * v), *size]  # uniform motion, constant size
    x = torch.from_numpy(x)
    with torch.no_grad():
        np.testing.assert_allclose(model(x).numpy(), x.numpy(), atol=1e-5)  # a line is reconstructed exactly
        bent = x.clone()
        bent[:, 2, 0] += 0.02
        loss = model.pair_loss(bent).numpy()
    refs = reference_losses(bent, model.config.tau_std)
    assert refs["linear_fit"] < refs["linear_extrapolation"]
    # at init the model is the line in anchor-relative units: the same centres, so the same loss as the fit
    assert loss.mean() == pytest.approx(refs["linear_fit"], rel=1e-3)


def test_legacy_interaction_config_keeps_the_paper_decoder():
    assert InteractionConfig.from_dict({}).residual == "none"


def test_behavior_box_features_by_hand():
    model = BehaviorModel(BehaviorConfig(box_input="velocity"))
    x = torch.tensor([[0.5, 0.5, 0.1, 0.2]])
    prev = torch.tensor([[0.48, 0.51, 0.1, 0.18]])
    f = model.box_features(x, prev)[0].numpy()
    np.testing.assert_allclose(f[:4], x[0].numpy())
    np.testing.assert_allclose(f[4:], VELOCITY_GAIN * np.array([0.02 / 0.2, -0.01 / 0.2, 0.0, 0.02 / 0.2]),
                               rtol=1e-5)
    assert BehaviorModel(BehaviorConfig()).box_features(x, prev) is x  # the paper's input: X_t


def test_untrained_behavior_predicts_constant_velocity():
    model = BehaviorModel(BehaviorConfig(velocity_prior=True, box_input="velocity")).eval()
    x = torch.tensor([[0.5, 0.5, 0.1, 0.2]])
    prev = torch.tensor([[0.48, 0.5, 0.1, 0.2]])
    hb, hf = model.init_state(1)
    with torch.no_grad():
        hb, hf = model.encode(model.box_features(x, prev), None, hb, hf)
        pred = model.decode(x, hb, hf, None, prev)
    np.testing.assert_allclose(pred.numpy(), constant_velocity_boxes(x, prev, 10).numpy(), atol=1e-7)


def _fixture_clips(rng, n_clips=6, steps=60):
    """Normal tracks at 10 fps that the trivial references get wrong in a learnable way: boxes of one size
    brake (speed x 0.8 per step after a push every 15 steps) and the camera sways sideways (a shared
    sinusoid, so both boxes of a pair bend together)."""
    clips = {}
    for c in range(n_clips):
        boxes = {}
        phase = rng.uniform(0, 2 * np.pi)
        for tid in range(4):
            pos = rng.uniform(0.3, 0.7, 2)
            vel = np.zeros(2)
            for f in range(steps):
                if f % 15 == 0:
                    vel = rng.normal(0, 0.01, 2)
                vel = 0.8 * vel
                pos = pos + vel
                sway = np.array([0.03 * np.sin(0.6 * f + phase), 0.0])
                boxes.setdefault(f, {})[tid] = np.array([*(pos + sway), 0.08, 0.2])
        clips[f"c{c}"] = TrackClip(f"c{c}", boxes, (1000, 1000), 10.0, first_image=0)
    return clips


def test_behavior_training_beats_constant_velocity_at_every_horizon(rng):
    from xen_core.experts.behavior.scorer import model_from_checkpoint
    from xen_core.experts.behavior.train import horizon_errors, prepare_runs, train_behavior, windows

    torch.set_num_threads(1)
    torch.manual_seed(0)
    clips = _fixture_clips(rng, n_clips=16)
    cfg = BehaviorConfig(velocity_prior=True, box_input="velocity", hidden=64, box_fc=(64, 32), fusion_fc=(64, 64),
                         psi_fc=(32, 4))
    # train_behavior itself raises unless the kept model beats constant velocity at every validation horizon
    ck, hist = train_behavior(clips, cfg, epochs=8, lr=2e-3, batch_size=8, val_clips=["c0", "c1"], progress=False,
                              seed=0, horizon_weighting=True)
    m = model_from_checkpoint(ck)
    val = {k: v for k, v in clips.items() if k in ("c0", "c1")}  # never trained on
    runs, trunk = prepare_runs(val, m.config, 10.0)
    e = horizon_errors(m, runs, windows(runs), trunk)
    assert e["loss"] < min(e["cv"], e["copy"])  # braking: copying the last box beats constant velocity here
    assert all(a < b for a, b in zip(e["per_horizon"]["model"], e["per_horizon"]["cv"]))


def test_interaction_training_fails_loudly_unless_it_beats_every_reference():
    from xen_core.errors import XenError
    from xen_core.experts.interaction.train import check_beats_references

    refs = {"copy_anchor": 2.0, "linear_extrapolation": 0.5, "linear_fit": 0.3}
    check_beats_references(0.2, refs)
    with pytest.raises(XenError, match="does not beat linear_fit"):
        check_beats_references(0.3, refs)  # equal to the line is not better than the line


def test_shipped_box_experts_beat_their_references_on_held_out_kitti(shared_data):
    """The shipped interaction.pt and behavior.pt on KITTI 0013-0015 (held out of their training)."""
    from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint
    from xen_core.experts.behavior.scorer import model_from_checkpoint as beh_model
    from xen_core.experts.behavior.train import horizon_errors, prepare_runs, windows
    from xen_core.experts.interaction.scorer import model_from_checkpoint as int_model
    from xen_core.experts.interaction.train import evaluate, pair_samples
    from xen_core.inputs.tracks import read_tracks

    torch.set_num_threads(1)
    held = read_tracks([shared_data / "kitti_tracking" / "label_02" / f"{n:04d}.txt" for n in (13, 14, 15)], "kitti")
    model = int_model(load_checkpoint(WEIGHTS_DIR / "interaction.pt", "interaction"))
    x = torch.from_numpy(np.concatenate(list(pair_samples(held, model.config).values())))
    got, refs = evaluate(model, x)["loss"], reference_losses(x, model.config.tau_std)
    assert got < min(refs.values()), (got, refs)
    m = beh_model(load_checkpoint(WEIGHTS_DIR / "behavior.pt", "behavior"))
    runs, trunk = prepare_runs(held, m.config, 10.0)
    e = horizon_errors(m, runs, windows(runs), trunk)
    assert e["loss"] < e["cv"], e
    assert all(a < b for a, b in zip(e["per_horizon"]["model"], e["per_horizon"]["cv"])), e["per_horizon"]
