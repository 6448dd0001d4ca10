"""The paper's baselines (Conv-AE, AnoPred, FOL, FOL-Ensemble): few-step training, scoring, causality, CLI."""
from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

from xen_core.inputs.frame import Frame
from xen_core.experts import BASELINE_COLUMNS as BASELINES
from xen_core.baselines import AnoPredScorer, ConvAEScorer, FOLEnsembleScorer, FOLScorer, describe
from xen_core.baselines.anopred import AnoPredConfig, UNet
from xen_core.baselines.conv_ae import ConvAE, ConvAEConfig
from xen_core.baselines.image_training import ClipFrames, sample_indices
from xen_core.baselines.fol import model_from_config, train_fol
from xen_core.baselines.fol_ensemble import build_fol_ensemble, fuse_maps, object_map
from xen_core.baselines.train import train_image_baseline, train_steps
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.train_options import TrainOptions

torch.set_num_threads(1)

H, W, N = 48, 64, 26
CAE = ConvAEConfig(frames=10, size=(48, 48), widths=(8, 8, 8), profile="test")
AP = AnoPredConfig(past=4, size=(32, 32), features_root=4, levels=3, profile="test")


def scene(n: int = N, seed: int = 0, speed: float = 1.5) -> tuple[list[np.ndarray], dict]:
    """A gradient background, a bright square moving right and a dark one moving down; their boxes."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:H, 0:W]
    base = np.stack([40 + 2 * xx, 60 + 2 * yy, 90 + xx + yy], -1).clip(0, 255)
    frames, boxes = [], {}
    for i in range(n):
        img = base + rng.normal(0, 2, base.shape)
        x0 = int(4 + speed * i) % (W - 12)
        y0 = int(6 + 0.8 * i) % (H - 10)
        img[10:20, x0:x0 + 10] = (230, 220, 40)
        img[y0:y0 + 8, 40:48] = (20, 20, 30)
        frames.append(img.clip(0, 255).astype(np.uint8))
        boxes[i + 1] = {1: np.array([(x0 + 5) / W, 15 / H, 10 / W, 10 / H]),
                        2: np.array([44 / W, (y0 + 4) / H, 8 / W, 8 / H])}
    return frames, boxes


def clipframes(frames, name="c") -> ClipFrames:
    return ClipFrames(name, np.arange(1, len(frames) + 1), np.stack(frames))


def write_folder(path, frames) -> None:
    path.mkdir(parents=True, exist_ok=True)
    for i, f in enumerate(frames, start=1):
        cv2.imwrite(str(path / f"{i:03d}.png"), cv2.cvtColor(f, cv2.COLOR_RGB2BGR))


def write_tracks_csv(path, boxes) -> None:
    lines = ["frame,track_id,label,x1,y1,x2,y2,score"]
    for f, objs in boxes.items():
        for tid, (cx, cy, w, h) in objs.items():
            lines.append(f"{f},{tid},car,{(cx - w / 2) * W:.3f},{(cy - h / 2) * H:.3f},"
                         f"{(cx + w / 2) * W:.3f},{(cy + h / 2) * H:.3f},0.9")
    path.write_text("\n".join(lines) + "\n")


def run_scorer(scorer, frames, boxes=None) -> list:
    scorer.reset()
    return [scorer.update(Frame(i / 10, f, (boxes or {}).get(i + 1, {}), i + 1))[scorer.column]
            for i, f in enumerate(frames)]


def same(a: list, b: list) -> bool:
    return all((x is None and y is None) or (x is not None and y is not None and math.isclose(x, y, rel_tol=1e-9,
                                                                                             abs_tol=1e-12))
               for x, y in zip(a, b, strict=True))


def falling(losses: list[float], k: int = 3) -> bool:
    return float(np.mean(losses[-k:])) < 0.8 * float(np.mean(losses[:k]))


@pytest.fixture(scope="module")
def fol_ck(tmp_path_factory):
    """A FOL (box+flow, edge widths) trained a few steps on a generated clip with its frames."""
    from xen_core.inputs.tracks import TrackClip
    from xen_core.inputs.video import parse_source

    d = tmp_path_factory.mktemp("fol")
    frames, boxes = scene(30)
    write_folder(d / "clip", frames)
    tracks = {"clip": TrackClip("clip", boxes, (W, H), 10.0)}
    ck, hist = train_fol(tracks, "edge", inputs=("box", "flow"), frames={"clip": d / "clip"}, epochs=12, max_steps=12,
                         val_fraction=0.0, sources={"clip": parse_source(d / "clip", 10.0)}, progress=False)
    return ck, hist, d


@pytest.fixture(scope="module")
def anopred_ck():
    frames, _ = scene(20)
    torch.manual_seed(0)
    ck, hist = train_image_baseline("anopred", [], AP, epochs=1, max_steps=2, clips=[clipframes(frames)],
                                    require_reference=False, progress=False)
    return ck


# ------------------------------------------------------------------------------------------ training
def test_conv_ae_few_steps_loss_falls():
    torch.manual_seed(0)
    frames, _ = scene()
    clips = [clipframes(frames)]
    model = ConvAE(CAE)
    losses = train_steps("conv_ae", model, CAE, clips, sample_indices(clips, CAE.frames - 1), steps=15,
                         batch=2, lr=3e-3, hflip=False)
    assert all(math.isfinite(v) for v in losses)
    assert falling(losses), losses


def test_anopred_few_steps_loss_falls():
    torch.manual_seed(0)
    frames, _ = scene()
    clips = [clipframes(frames)]
    model = UNet(AP)
    losses = train_steps("anopred", model, AP, clips, sample_indices(clips, AP.past), steps=15, batch=2, lr=3e-3,
                         hflip=False)
    assert falling(losses), losses


def test_fol_few_steps_loss_falls_and_calibrates(fol_ck):
    ck, hist, _ = fol_ck
    assert ck.expert == "fol" and ck.config["score"] == "unscaled" and ck.config["inputs"] == ["box", "flow"]
    assert falling(hist["train_loss"]), hist["train_loss"]
    cal = ck.calibration["fol"]
    assert cal.support == "positive" and cal.threshold > cal.mean > 0


def test_train_image_baseline_keeps_best_and_calibrates():
    frames, _ = scene(30)
    clips = [clipframes(frames[:18], "a"), clipframes(frames[18:], "b")]
    ck, hist = train_image_baseline("conv_ae", [], CAE, TrainOptions(epochs=2, batch_size=2, lr=1e-3, max_steps=4,
                                                                     progress=False), clips=clips,
                                    require_reference=False)
    assert hist["train_clips"] == ["a"] and hist["val_clips"] == ["b"]  # default: the last clip validates
    assert ck.meta["validation_loss"] == pytest.approx(min(hist["val_loss"]))
    cal = ck.calibration["conv_ae"]
    assert cal.support == "positive" and cal.n == 18 - 9  # scores from the 10th frame of the training clip


# ------------------------------------------------------------------------------------------ scoring
def test_conv_ae_scorer_is_the_pixel_mse_of_the_newest_frame():
    torch.manual_seed(0)
    frames, _ = scene(14)
    scorer = ConvAEScorer(ConvAE(CAE))
    out = run_scorer(scorer, frames)
    assert out[:9] == [None] * 9 and all(isinstance(v, float) for v in out[9:])
    # by hand for the last frame: stack frames 5..14 resized, reconstruct, MSE of the last 3 channels
    stack = np.concatenate([cv2.resize(f, (48, 48), interpolation=cv2.INTER_AREA) for f in frames[-10:]], -1)
    x = torch.from_numpy(stack).float().permute(2, 0, 1)[None] / 255.0
    with torch.no_grad():
        rec = scorer.model(x)
    want = float(((rec[0, -3:] - x[0, -3:]) ** 2).mean())
    assert out[-1] == pytest.approx(want, rel=1e-6)


def test_anopred_scorer_is_neg_psnr_of_the_prediction():
    torch.manual_seed(0)
    frames, _ = scene(8)
    scorer = AnoPredScorer(UNet(AP))
    out = run_scorer(scorer, frames)
    assert out[:4] == [None] * 4 and all(isinstance(v, float) for v in out[4:])
    small = [cv2.resize(f, (32, 32), interpolation=cv2.INTER_AREA).astype(np.float64) / 255.0 for f in frames]
    x = torch.from_numpy(np.concatenate(small[3:7], -1)).float().permute(2, 0, 1)[None] * 2 - 1
    with torch.no_grad():
        pred01 = (scorer.model(x)[0].permute(1, 2, 0).double().numpy() + 1) / 2
    mse = np.mean((pred01 - small[7]) ** 2)
    assert out[7] == pytest.approx(10 * math.log10(mse), abs=1e-4)
    assert scorer.last_error_map.shape == (32, 32)
    assert scorer.last_error_map.mean() == pytest.approx(mse, rel=1e-4)


def test_fol_scorer_is_the_behavior_scorer_unscaled(fol_ck):
    from xen_core.experts.behavior.scorer import BehaviorScorer
    from xen_core.inputs.flow import DISFlow

    ck, _, _ = fol_ck
    frames, boxes = scene(20, seed=3)
    fol = FOLScorer.from_checkpoint_obj(ck)
    out = run_scorer(fol, frames, boxes)
    ref = BehaviorScorer(model_from_config(ck.config, ck.state_dict), score="unscaled")
    dis, want = DISFlow(), []
    for i, f in enumerate(frames):
        want.append(ref.score(boxes[i + 1], flow=None if i == 0 else dis.compute(frames[i - 1], f)))
    assert out[:2] == [None, None] and same(out, want)
    # the per-object terms FOL-Ensemble maps are the ones the score averages
    fol.reset()
    for i, f in enumerate(frames):
        s = fol.score(f, boxes[i + 1])
        if s is not None and fol.last_objects:
            assert s == pytest.approx(np.mean([v for _, v in fol.last_objects]), rel=1e-9)
            for b, _ in fol.last_objects:  # present objects are placed at their observed box
                assert any(np.allclose(b, bb) for bb in boxes[i + 1].values())


def test_object_map_by_hand():
    # one object centred on pixel (x=10, y=5) of a 20x40 map, sigma = 0.25 * box size
    box = np.array([10.5 / 40, 5.5 / 20, 8 / 40, 4 / 20])
    m = object_map([(box, 2.0)], (20, 40))
    assert m[5, 10] == pytest.approx(2.0)
    assert m[5, 12] == pytest.approx(2.0 * math.exp(-0.5 * (2 / 2.0) ** 2))  # sigma_x = 0.25 * 8 = 2 px
    assert m[6, 10] == pytest.approx(2.0 * math.exp(-0.5 * (1 / 1.0) ** 2))  # sigma_y = 0.25 * 4 = 1 px
    # two overlapping objects combine by the maximum, not the sum
    m2 = object_map([(box, 2.0), (box, 1.0)], (20, 40))
    assert np.array_equal(m2, m)
    assert np.all(object_map([], (3, 4)) == 0)
    f = fuse_maps(np.full((20, 40), 0.02), m, 0.01, 2.0)
    assert f[5, 10] == pytest.approx(0.5 * (2.0 + 1.0)) and f[0, 39] == pytest.approx(1.0, abs=1e-6)


def test_fol_ensemble_builds_and_scores_the_fused_map(fol_ck, anopred_ck):
    from xen_core.inputs.video import parse_source

    fck, _, d = fol_ck
    _, boxes = scene(30)
    ens = build_fol_ensemble(anopred_ck, fck, {"clip": parse_source(d / "clip", 10.0)}, {"clip": boxes},
                             progress=False)
    assert ens.expert == "fol_ensemble" and ens.config["kappa_err"] > 0 and ens.config["kappa_obj"] > 0
    assert "fol_ensemble" in ens.calibration.experts
    scorer = FOLEnsembleScorer.from_checkpoint_obj(ens)
    ap, fol = AnoPredScorer.from_checkpoint_obj(anopred_ck), FOLScorer.from_checkpoint_obj(fck)
    frames, bx = scene(16, seed=5)
    scorer.reset(), ap.reset(), fol.reset()
    for i, f in enumerate(frames):
        s = scorer.score(f, bx[i + 1])
        a = ap.score(f)
        fol.score(f, bx[i + 1])
        if a is None:
            assert s is None
            continue
        m = object_map(fol.last_objects, ap.last_error_map.shape, 0.25)
        want = np.mean(0.5 * (ap.last_error_map / ens.config["kappa_err"] + m / ens.config["kappa_obj"]))
        assert s == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("kind", list(BASELINES))
def test_causality_prefix_scores_do_not_change(kind, fol_ck, anopred_ck):
    fck, _, d = fol_ck
    if kind == "conv_ae":
        torch.manual_seed(0)
        scorer = ConvAEScorer(ConvAE(CAE))
    elif kind == "anopred":
        scorer = AnoPredScorer.from_checkpoint_obj(anopred_ck)
    elif kind == "fol":
        scorer = FOLScorer.from_checkpoint_obj(fck)
    else:
        from xen_core.inputs.video import parse_source

        _, boxes = scene(30)
        ens = build_fol_ensemble(anopred_ck, fck, {"clip": parse_source(d / "clip", 10.0)}, {"clip": boxes},
                                 progress=False)
        scorer = FOLEnsembleScorer.from_checkpoint_obj(ens)
    frames, boxes = scene(22, seed=7)
    short = run_scorer(scorer, frames[:14], boxes)
    full = run_scorer(scorer, frames, boxes)
    assert any(v is not None for v in short)
    assert same(short, full[:14])


# ------------------------------------------------------------------------------------------ interface
def test_registry_and_interface():
    from xen_core.experts import baselines

    assert [s.name for s in baselines()] == list(BASELINES)
    for spec in baselines():  # each baseline's registry entry names its scorer class, whose column is its own
        cls = spec.scorer_class()
        assert spec.columns == (cls.column,) == (spec.name,)
        assert callable(cls.from_checkpoint)
    assert ConvAEScorer.inputs == ("image",) and AnoPredScorer.inputs == ("image",)
    assert FOLEnsembleScorer.inputs == ("image", "box", "flow")


def test_bad_frame_is_counted_and_the_stream_goes_on():
    torch.manual_seed(0)
    frames, _ = scene(12)
    s = AnoPredScorer(UNet(AP))
    ref = run_scorer(s, frames)
    s.reset()
    out = []
    for i, f in enumerate(frames):
        out.append(s.score(f))
        if i == 6:
            assert s.score(np.zeros((4, 4), np.float32)) is None
    assert s.bad_frames == 1 and same(out, ref)


def test_checkpoint_roundtrip_and_wrong_expert(tmp_path):
    torch.manual_seed(0)
    frames, _ = scene(12)
    model = ConvAE(CAE)
    path = tmp_path / "cae.pt"
    Checkpoint("conv_ae", CAE.to_dict(), model.state_dict()).save(path)
    a = run_scorer(ConvAEScorer(model), frames)
    b = run_scorer(ConvAEScorer.from_checkpoint(path), frames)
    assert same(a, b)
    with pytest.raises(XenError, match="not 'anopred'"):
        AnoPredScorer.from_checkpoint(path)
    Checkpoint("anopred", CAE.to_dict(), model.state_dict()).save(tmp_path / "bad.pt")
    with pytest.raises(XenError, match="anopred"):
        AnoPredScorer.from_checkpoint(tmp_path / "bad.pt")


def test_describe_matches_table7_where_the_architecture_does():
    rows = {(r["model"], r["profile"]): r for r in describe()}
    assert {m for m, _ in rows} == set(BASELINES)
    # AnoPred by hand: 4-level u-net, root 64, 12 input channels, 3x3 convs, 2x2 up-convs, 3x3 output conv
    f = [64, 128, 256, 512]
    conv = lambda a, b, k: a * b * k * k + b  # noqa: E731
    want = sum(conv(a, b, 3) + conv(b, b, 3) for a, b in zip([12] + f[:-1], f))
    want += sum(conv(2 * b, b, 2) + conv(2 * b, b, 3) + conv(b, b, 3) for b in f[:-1]) + conv(64, 3, 3)
    assert rows[("anopred", "paper")]["params"] == want
    for m in ("conv_ae", "anopred"):
        r = rows[(m, "paper")]
        assert r["params"] == pytest.approx(r["paper_params"], rel=0.03)
        assert r["flops"] == pytest.approx(r["paper_flops"], rel=0.01)
    assert rows[("fol", "paper")]["params"] < rows[("fol", "paper")]["paper_params"]  # no ego-motion branch
    for m in BASELINES:  # the shipped edge profiles fit a < 10 MB float32 checkpoint
        assert rows[(m, "edge")]["params"] * 4 < 10e6


# ------------------------------------------------------------------------------------------ CLI
def test_cli_train_and_score(tmp_path, capsys):
    from xen_core.cli import run
    from xen_core.scores.io import read_scores_csv

    frames, boxes = scene(24)
    write_folder(tmp_path / "a", frames[:14])
    write_folder(tmp_path / "b", frames[14:])
    ck = tmp_path / "cae.pt"
    assert run(["train", "conv-ae", "--frames", str(tmp_path / "a"), str(tmp_path / "b"), "--fps", "10",
                "--size", "48", "48", "--max-steps", "2", "--epochs", "1", "--threads", "1", "--quiet",
                "-o", str(ck)]) == 0
    out = tmp_path / "s.csv"
    assert run(["score", "conv-ae", "--frames", str(tmp_path / "a"), "--fps", "10", "--checkpoint", str(ck),
                "--quiet", "-o", str(out)]) == 0
    sc = read_scores_csv(out, ["conv_ae"])["a"]
    assert list(sc.frames) == list(range(1, 15))
    v = sc.columns["conv_ae"]
    assert np.isnan(v[:9]).all() and np.isfinite(v[9:]).all()
    capsys.readouterr()
    # bad input: a one-line reason and status 2
    assert run(["score", "fol", "--frames", str(tmp_path / "a"), "--fps", "10", "--checkpoint", str(ck),
                "-o", str(out)]) == 2
    assert "give --tracks" in capsys.readouterr().err
    write_tracks_csv(tmp_path / "t.csv", boxes)
    assert run(["score", "fol-ensemble", "--frames", str(tmp_path / "a"), str(tmp_path / "b"), "--fps", "10",
                "--tracks", str(tmp_path / "t.csv"), "-o", str(out)]) == 2
    assert "one file per --frames source" in capsys.readouterr().err
    assert run(["score", "anopred", "--frames", str(tmp_path / "nope"), "--fps", "10", "-o", str(out)]) == 2
    assert "no such file" in capsys.readouterr().err



def test_cli_train_fol_on_box_tracks_without_frames(tmp_path, capsys):
    """Box-only FOL from tracks files without frames (KITTI labels) beside a csv clip with its frames."""
    from xen_core.checkpoint import load_checkpoint
    from xen_core.cli import run

    frames, boxes = scene(24)
    write_folder(tmp_path / "a", frames)
    write_tracks_csv(tmp_path / "a.csv", boxes)
    lines = []
    for f, objs in boxes.items():  # KITTI: 0-based frames, pixels of 1242x375
        for tid, (cx, cy, w, h) in objs.items():
            x1, y1, x2, y2 = (cx - w / 2) * 1242, (cy - h / 2) * 375, (cx + w / 2) * 1242, (cy + h / 2) * 375
            lines.append(f"{f - 1} {tid} Car 0 0 0 {x1:.2f} {y1:.2f} {x2:.2f} {y2:.2f} 1 1 1 0 0 0 0")
    (tmp_path / "0000.txt").write_text("\n".join(lines) + "\n")
    ck = tmp_path / "fol.pt"
    base = ["train", "fol", "--frames", str(tmp_path / "a"), "--fps", "10", "--tracks", str(tmp_path / "a.csv"),
            "--box-tracks", str(tmp_path / "0000.txt"), "--max-steps", "2", "--epochs", "1", "--threads", "1",
            "--quiet", "-o", str(ck)]
    assert run(base) == 2  # box+flow cannot use tracks without frames
    assert "--inputs box" in capsys.readouterr().err
    assert run(base + ["--inputs", "box"]) == 0
    c = load_checkpoint(ck, "fol")
    assert c.config["inputs"] == ["box"] and sorted(c.meta["calibration_clips"]) == ["0000", "a"]
    assert "fol" in c.calibration.experts

# ------------------------------------------------------------------------------------------ shipped weights
@pytest.mark.parametrize("kind", list(BASELINES))
def test_shipped_checkpoint_scores_a_dad_clip(kind, shared_data):
    from xen_core.baselines import score_source
    from xen_core.checkpoint import default_checkpoint_path
    from xen_core.inputs.tracks import read_tracks

    assert default_checkpoint_path(kind).is_file(), f"no shipped {kind} checkpoint"
    clip = shared_data / "dad" / "000478"
    from xen_core.experts import get

    scorer = get(kind).scorer_class().from_checkpoint(None)
    assert kind in scorer.calibration.experts
    tracks = next(iter(read_tracks(clip / "tracks.csv", "csv", (640, 360), 20.0).values())).boxes
    sc = score_source(scorer, f"{clip}@20:1-40", tracks)
    v = sc.columns[kind]
    assert len(v) == 20 and np.isfinite(v[10:]).all()


# ------------------------------------------------------------------------------------------ layout
def _project_imports(path):
    """(module-level, function-local) names of the ``xen_core`` modules that ``path`` imports."""
    import ast

    tree = ast.parse(path.read_text())
    top, local = [], []

    def names(node):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("xen_core"):
            return [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        if isinstance(node, ast.Import):
            return [a.name for a in node.names if a.name.startswith("xen_core")]
        return []

    for node in tree.body:
        top += names(node)
    for fn in ast.walk(tree):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for node in ast.walk(fn):
                local += names(node)
    return top, local


def test_baseline_imports_flow_one_way_without_local_imports():
    from pathlib import Path

    import xen_core

    root = Path(xen_core.__file__).parent / "baselines"
    shared = {"frames", "scorer", "profile"}
    parts = (*sorted(shared), "image_training", "conv_ae", "anopred", "fol", "fol_ensemble")
    allowed = {"frames": set(), "profile": set(), "scorer": {"frames"}, "image_training": {"frames"},
               "conv_ae": shared | {"image_training"}, "anopred": shared | {"image_training"}, "fol": shared,
               "fol_ensemble": shared | {"anopred", "fol"}}
    seen = set()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).with_suffix("")
        part = rel.parts[0]
        top, local = _project_imports(path)
        assert not local, f"{rel}: function-local imports of project modules {local}"
        if part not in parts:  # the package __init__ and the train.py dispatcher sit above the sub-packages
            continue
        seen.add(part)
        used = {n.split(".")[2] for n in top if n.startswith("xen_core.baselines.")} - {part}
        assert used <= allowed[part], f"{rel} imports {sorted(used - allowed[part])}"
    assert seen == set(parts)
    for path in (root.parent / "experts").rglob("*.py"):  # no circle through the behavior expert
        top, local = _project_imports(path)
        assert not any(n.startswith("xen_core.baselines") for n in top + local), path


# ------------------------------------------------------------------------------ D-residual
APR = AnoPredConfig(past=4, size=(32, 32), features_root=4, levels=3, profile="test", residual=True)


def test_untrained_residual_anopred_is_the_copy_of_the_last_frame():
    torch.manual_seed(0)
    x = torch.rand(2, 12, 32, 32) * 2 - 1
    with torch.no_grad():
        assert torch.equal(UNet(APR)(x), x[:, -3:])
        assert not torch.allclose(UNet(AP)(x), x[:, -3:])  # Liu et al.'s tanh output
    assert AnoPredConfig.from_dict({k: v for k, v in APR.to_dict().items() if k != "residual"}).residual is False


def test_residual_anopred_beats_copying_the_last_frame_on_a_fixture():
    """The trivial-reference comparison on a small fixture: held-out clip, -PSNR of AnoPred vs the copy."""
    frames, _ = scene(40, seed=1)
    val, _ = scene(20, seed=2, speed=2.0)
    torch.manual_seed(0)
    ck, hist = train_image_baseline("anopred", [], APR, epochs=4, batch_size=4, lr=3e-3, clips=[
        clipframes(frames[:20], "a"), clipframes(frames[20:], "b"), clipframes(val, "v")], progress=False)
    m = ck.meta  # train_image raises when the validation loss does not beat the copy
    assert m["validation_loss"] < m["validation_reference_loss"]
    assert m["validation_score"] < m["validation_reference_score"]  # -PSNR, dB
    assert ck.config["residual"] and ck.config["deviations"][0].startswith("D-residual")


def test_image_training_fails_loudly_when_it_does_not_beat_its_reference():
    frames, _ = scene(30)
    with pytest.raises(XenError, match="did not learn"):  # tanh output after one tiny step: far from the copy
        train_image_baseline("anopred", [], AP, epochs=1, max_steps=1, lr=1e-6, require_reference=True,
                             clips=[clipframes(frames[:18], "a"), clipframes(frames[18:], "b")], progress=False)


@pytest.mark.parametrize("clip", ["udacity/solidWhiteRight.mp4", "normal_driving/driving_highway_640x360_24fps.mp4",
                                  "normal_driving/udacity_extra/night_rural_1080p_30fps.mp4"])
def test_shipped_anopred_beats_copying_the_last_frame_on_held_out_data(shared_data, clip):
    """Streamed -PSNR of the shipped AnoPred against copying the last frame (same size, same frames), on a
    normal clip that no shipped checkpoint trained, validated or calibrated on."""
    from xen_core.baselines.frames import resize_rgb
    from xen_core.checkpoint import default_checkpoint_path, load_checkpoint
    from xen_core.inputs.video import iter_frames

    path = default_checkpoint_path("anopred")
    assert path.is_file(), f"no shipped anopred checkpoint at {path}"
    if not (shared_data / clip).exists():
        pytest.skip(f"no {clip} in the shared data")
    ck = load_checkpoint(path, "anopred")
    assert Path(clip).stem not in ck.meta["train_clips"] + ck.meta["val_clips"]
    assert Path(clip).stem not in str(ck.meta.get("calibration_data"))
    sc = AnoPredScorer.from_checkpoint(None)
    model, copy, prev = [], [], None
    for fr in iter_frames(shared_data / clip):
        s = sc.score(fr.image)
        small = resize_rgb(fr.image, sc.config.size).astype(np.float64) / 255
        if s is not None:
            model.append(s)
            copy.append(10 * math.log10(np.mean((prev - small) ** 2)))
        prev = small
    assert len(model) > 40 and np.mean(model) < np.mean(copy)
