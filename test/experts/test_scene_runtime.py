"""Inference runtimes of the scene expert (xen_core/runtime.py): equality with eager torch, cache, threads,
fallback; and the profiled input stages (flow prepared once, divergence by cv2) against their references."""
from __future__ import annotations

import logging
from collections import deque

import numpy as np
import pytest
import torch

from xen_core.inputs.frame import Frame
from xen_core import quantize as qtm
from xen_core import runtime as rtm
from xen_core.checkpoint import default_checkpoint_path, load_checkpoint
from xen_core.errors import XenError
from xen_core.experts.scene.losses import neg_psnr, str_loss
from xen_core.experts.scene.model import SceneNets, SceneProfile
from xen_core.experts.scene.scorer import SceneScorer, build_nets, flow_tensor, image_tensor
from xen_core.inputs.depth import ExpansionDisparity, flow_divergence, flow_divergence_scipy
from xen_core.inputs.flow import DISFlow

COMPILED = [n for n in ("onnxruntime", "openvino") if rtm.available(n)]
# A small profile at a small size: any SceneProfile must work, and exports stay quick.
TINY = SceneProfile("tiny", (4, 8), 4, (4, 2), "ultrafast")
TINY_SIZE = (64, 96)


def tiny_config() -> dict:
    return {"profile": TINY.to_dict(), "size": list(TINY_SIZE), "t_ffp": 4, "model_rate_hz": 10.0,
            "flow": {"name": "dis", "preset": "ultrafast", "size": [96, 160]}, "depth": {"name": "expansion"}}


def tiny_nets(seed: int = 0) -> SceneNets:
    torch.manual_seed(seed)
    nets = build_nets(tiny_config())
    with torch.no_grad():  # non-trivial biases, so every layer matters
        for p in nets.parameters():
            p.add_(0.05 * torch.randn_like(p))
    return nets.eval()


def moving_frames(n: int, rng: np.random.Generator, h: int = 120, w: int = 200) -> list[np.ndarray]:
    import cv2

    base = cv2.GaussianBlur(rng.random((h + 3 * n, w + 3 * n)).astype(np.float32), (0, 0), 2)
    base = (255 * (base - base.min()) / (base.max() - base.min())).astype(np.uint8)
    return [np.ascontiguousarray(np.repeat(base[2 * k: 2 * k + h, 3 * k: 3 * k + w, None], 3, axis=2))
            for k in range(n)]


class EagerReference:
    """The scene step in eager torch, module by module (no runtime): the reference of the runtimes."""

    def __init__(self, nets: SceneNets, t_ffp: int, lambda_d: float, lambda_tv: float,
                 reduction: str = "none") -> None:
        self.nets, self.t_ffp, self.ld, self.ltv, self.reduction = nets, t_ffp, lambda_d, lambda_tv, reduction
        self.flows: deque = deque(maxlen=t_ffp - 1)
        self.pending = None

    @torch.inference_mode()
    def step(self, img: np.ndarray, flow: np.ndarray | None, disp: np.ndarray) -> dict:
        out = {"ffp": None, "str": None}
        image = image_tensor(img)
        if self.pending is not None:
            out["ffp"] = float(neg_psnr((self.pending + 1) / 2, (image + 1) / 2)[0])
        if flow is not None:
            self.flows.append(flow)
        self.pending = None
        if len(self.flows) == self.t_ffp - 1:
            fhat = self.nets.ofp(flow_tensor(np.stack(self.flows)))
            s = torch.cat([fhat, torch.from_numpy(np.ascontiguousarray(disp))[None, None]], dim=1)
            rec = self.nets.str(s)
            out["str"] = float(str_loss(rec, s, self.ld, self.ltv, reduction=self.reduction).reshape(-1)[0])
            self.pending = self.nets.ffp(image, fhat)
        return out


def assert_scores_close(a: list[dict], b: list[dict], rtol: float) -> None:
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x.keys() == y.keys()
        for k in x:
            assert (x[k] is None) == (y[k] is None), k
            if y[k] is not None:
                assert abs(x[k] - y[k]) <= rtol * abs(y[k]), (k, x[k], y[k])


@pytest.fixture()
def keep_threads():
    import cv2

    n, m = torch.get_num_threads(), cv2.getNumThreads()
    yield
    torch.set_num_threads(n)
    cv2.setNumThreads(m)


# --- runtime selection ------------------------------------------------------------------------------------

def test_resolve_runtime(monkeypatch, caplog):
    assert rtm.resolve_runtime("torch") == "torch"
    assert rtm.resolve_runtime("auto") == next(n for n in rtm.PREFERENCE if rtm.available(n))
    with pytest.raises(XenError, match="unknown runtime 'tensorrt'"):
        rtm.resolve_runtime("tensorrt")
    # a missing package: torch, with one log line that names it
    monkeypatch.setattr(rtm.importlib.util, "find_spec", lambda name: None)
    assert not rtm.available("openvino") and not rtm.available("onnxruntime")
    assert rtm.resolve_runtime("auto") == "torch"
    with caplog.at_level(logging.WARNING, "xen.runtime"):
        assert rtm.resolve_runtime("openvino") == "torch"
    lines = [r for r in caplog.records if r.name == "xen.runtime"]
    assert len(lines) == 1 and "openvino" in lines[0].getMessage() and "torch" in lines[0].getMessage()


def test_missing_package_scorer_runs_on_torch(monkeypatch, rng):
    monkeypatch.setattr(rtm.importlib.util, "find_spec", lambda name: None)
    sc = SceneScorer(tiny_nets(), tiny_config(), runtime="onnxruntime")
    assert sc.runtime.name == "torch"
    assert sc.update(Frame(0.0, moving_frames(1, rng)[0])) == {"ffp": None, "str": None}


# --- equality with eager torch ----------------------------------------------------------------------------

def test_torch_runtime_equals_the_pre_runtime_eager_path(rng):
    """The eager backend (SceneStep on numpy inputs) gives the scores of the module-by-module code."""
    nets, cfg = tiny_nets(), tiny_config()
    sc = SceneScorer(nets, cfg, runtime="torch")
    ref = EagerReference(nets, sc.t_ffp, sc.lambda_d, sc.lambda_tv, sc.str_reduction)  # the config's s_str scale
    frames = moving_frames(9, rng)
    got, want = [], []
    for f in frames:
        img, flow, disp = sc.features.update(f)
        got.append(sc.step(img, flow, disp))
        want.append(ref.step(img, flow, disp))
    assert_scores_close(got, want, 1e-6)
    assert want[3]["str"] is not None and want[4]["ffp"] is not None


@pytest.mark.parametrize("name", COMPILED)
def test_compiled_runtime_equals_eager_on_random_nets(name, tmp_path, rng):
    nets, cfg = tiny_nets(), tiny_config()
    frames = moving_frames(9, rng)
    eager = SceneScorer(nets, cfg, runtime="torch")
    fast = SceneScorer(nets, cfg, runtime=name, threads=1, cache=tmp_path)
    assert fast.runtime.name == name
    assert_scores_close([fast.update(Frame(0.0, f)) for f in frames], [eager.update(Frame(0.0, f)) for f in frames], 1e-4)


@pytest.mark.parametrize("name", COMPILED)
def test_compiled_runtime_equals_eager_on_real_frames(name, shared_data, tmp_path):
    """Shipped checkpoint, udacity/solidWhiteRight.mp4 at 10 Hz: every score within 1e-4 relative of eager."""
    path = default_checkpoint_path("scene")
    assert path.is_file(), f"no shipped scene checkpoint at {path}"
    from xen_core.inputs.video import iter_frames

    frames = [f.image for _, f in zip(range(12), iter_frames(shared_data / "udacity" / "solidWhiteRight.mp4", fps=10))]
    ckpt = load_checkpoint(path, "scene")
    eager = SceneScorer.from_loaded(ckpt, runtime="torch")
    fast = SceneScorer.from_loaded(ckpt, runtime=name, threads=1, cache=tmp_path, precision="f32")
    assert fast.runtime.name == name
    want = [eager.update(Frame(0.0, f)) for f in frames]
    assert sum(w["ffp"] is not None for w in want) == len(frames) - 4
    assert_scores_close([fast.update(Frame(0.0, f)) for f in frames], want, 1e-4)


@pytest.mark.parametrize("name", ["torch", *COMPILED])
def test_causality_and_reset(name, tmp_path, rng):
    """Scores on a prefix do not change when frames are appended; reset() starts the clip anew."""
    sc = SceneScorer(tiny_nets(), tiny_config(), runtime=name, threads=1, cache=tmp_path)
    frames = moving_frames(8, rng)
    full = [sc.update(Frame(0.0, f)) for f in frames]
    sc.reset()
    prefix = [sc.update(Frame(0.0, f)) for f in frames[:6]]
    assert prefix == full[:6]


# --- cache ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", COMPILED)
def test_cache_is_reused_keyed_by_weights_and_rebuilt_when_corrupt(name, tmp_path, rng, monkeypatch, caplog):
    step_a = SceneScorer(tiny_nets(0), tiny_config(), runtime=name, cache=tmp_path)
    files = list(tmp_path.glob("*.onnx"))
    assert len(files) == 1
    # same weights: the cached export is used (the exporter is not called)
    real_export = rtm.export_onnx

    def no_export(*a, **k):
        raise AssertionError("export called although the cache holds this model")

    monkeypatch.setattr(rtm, "export_onnx", no_export)
    SceneScorer(tiny_nets(0), tiny_config(), runtime=name, cache=tmp_path)
    monkeypatch.setattr(rtm, "export_onnx", real_export)
    # other weights: another key
    SceneScorer(tiny_nets(1), tiny_config(), runtime=name, cache=tmp_path)
    assert len(list(tmp_path.glob("*.onnx"))) == 2
    # a corrupt cache file is rebuilt, not fatal
    files[0].write_bytes(b"not an onnx file")
    with caplog.at_level(logging.WARNING, "xen.runtime"):
        step_b = SceneScorer(tiny_nets(0), tiny_config(), runtime=name, cache=tmp_path)
    assert step_b.runtime.name == name
    assert any("rebuilding" in r.getMessage() for r in caplog.records)
    assert files[0].read_bytes() != b"not an onnx file"
    frames = moving_frames(7, rng)
    assert [step_a.update(Frame(0.0, f)) for f in frames] == [step_b.update(Frame(0.0, f)) for f in frames]


@pytest.mark.parametrize("name", COMPILED)
def test_unusable_cache_dir_exports_to_a_temporary_dir(name, tmp_path, caplog):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with caplog.at_level(logging.WARNING, "xen.runtime"):
        sc = SceneScorer(tiny_nets(), tiny_config(), runtime=name, cache=blocker / "sub")
    assert sc.runtime.name == name
    assert any("not writable" in r.getMessage() for r in caplog.records)


@pytest.mark.parametrize("name", COMPILED)
def test_runtime_that_disagrees_with_eager_falls_back_to_torch(name, tmp_path, monkeypatch, caplog):
    monkeypatch.setattr(rtm, "_check", lambda rt, ref, inputs: "output 0 differs")
    with caplog.at_level(logging.WARNING, "xen.runtime"):
        sc = SceneScorer(tiny_nets(), tiny_config(), runtime=name, cache=tmp_path)
    assert sc.runtime.name == "torch"
    assert any("using eager torch" in r.getMessage() for r in caplog.records)


def test_check_detects_a_wrong_backend():
    class Wrong:
        name, threads = "wrong", 1

        def run(self, inputs):
            return [inputs[0] * (1 + 1e-3)]

    x = [np.full((2, 3), 2.0, np.float32)]
    assert rtm._check(Wrong(), [x[0]], x) is not None
    assert rtm._check(Wrong(), [x[0] * (1 + 1e-3)], x) is None


# --- threads ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("threads", [1, 2])
def test_thread_budget_reaches_every_backend(threads, tmp_path, keep_threads):
    import cv2

    sc = SceneScorer(tiny_nets(), tiny_config(), runtime="torch", threads=threads)
    assert sc.runtime.threads == threads and torch.get_num_threads() == threads
    assert cv2.getNumThreads() == threads
    if "onnxruntime" in COMPILED:
        rt = SceneScorer(tiny_nets(), tiny_config(), runtime="onnxruntime", threads=threads, cache=tmp_path).runtime
        opts = rt.session.get_session_options()
        assert opts.intra_op_num_threads == threads and opts.inter_op_num_threads == 1
        assert opts.get_session_config_entry("session.intra_op.allow_spinning") == "0"
        assert torch.get_num_threads() == 1  # torch keeps only the losses: no second pool
    if "openvino" in COMPILED:
        rt = SceneScorer(tiny_nets(), tiny_config(), runtime="openvino", threads=threads, cache=tmp_path).runtime
        assert int(rt.compiled.get_property("INFERENCE_NUM_THREADS")) == threads
        assert int(rt.compiled.get_property("NUM_STREAMS")) == 1
    with pytest.raises(XenError, match="threads"):
        SceneScorer(tiny_nets(), tiny_config(), runtime="torch", threads=0)


# --- profiled input stages --------------------------------------------------------------------------------

def test_flow_prepared_once_equals_compute(rng):
    dis = DISFlow("fast", (96, 160))
    a, b, c = moving_frames(3, rng)
    pa, pb, pc = dis.prepare(a), dis.prepare(b), dis.prepare(c)
    for prev, cur, pp, pcur in ((a, b, pa, pb), (b, c, pb, pc)):
        want = dis.compute(prev, cur)
        got = dis.between(pp, pcur)
        assert got.dtype == np.float32 and np.array_equal(got, want)


@pytest.mark.parametrize("sigma", [1.0, 2.5, 4.0])
def test_divergence_equals_the_scipy_reference(sigma, rng):
    import cv2

    flow = cv2.GaussianBlur((3 * rng.standard_normal((70, 90, 2))).astype(np.float32), (0, 0), 1.5)
    got, want = flow_divergence(flow, sigma), flow_divergence_scipy(flow, sigma)
    assert got.dtype == np.float32
    np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-7 * np.abs(want).max())
    # and on a linear field u = a x, v = b y it is exactly a + b away from the borders
    yy, xx = np.mgrid[0:70, 0:90].astype(np.float32)
    lin = np.stack([0.03 * xx, 0.05 * yy], axis=-1)
    r = int(np.ceil(4 * sigma))
    np.testing.assert_allclose(flow_divergence(lin, sigma)[r:-r, r:-r], 0.08, rtol=1e-5)
    assert ExpansionDisparity(sigma).compute(None, lin, (70, 90)).shape == (70, 90)


def test_export_step_equals_the_eager_step(rng):
    """SceneStepExport (no channel Concat: split convolutions, concat-free warp grid) computes SceneStep's outputs
    from the same weights, within float32 rounding; its warp equals backward_warp bit for bit."""
    from xen_core.experts.scene.model import backward_warp
    from xen_core.experts.scene.export import SceneStepExport, backward_warp_no_concat, step_check_inputs
    from xen_core.experts.scene.scorer import SceneStep

    for residual in (True, False):
        cfg = {**tiny_config(), "residual": residual}
        torch.manual_seed(1)
        nets = build_nets(cfg).eval()
        with torch.no_grad():
            for p in nets.parameters():
                p.add_(0.1 * torch.randn_like(p))  # D-residual's zero-initialised last convs: make them matter
            x = [torch.from_numpy(a) for a in step_check_inputs(nets, tuple(cfg["size"]))]
            want, got = SceneStep(nets)(*x), SceneStepExport(nets)(*x)
        assert [w.shape for w in want] == [g.shape for g in got]
        for w, g in zip(want, got):
            # float32 rounding of the split sums, amplified by the warp of a random image (load-time check: rtm.RTOL)
            assert float((w - g).abs().max()) <= rtm.RTOL * float(w.abs().max()) and not torch.equal(w, 0 * w)
        # the same parameters, under the same names
        assert sorted(SceneStepExport(nets).state_dict()) == sorted(k.removeprefix("nets.") for k in SceneStep(nets).state_dict())
    image = torch.rand(1, 3, 40, 56) * 2 - 1
    flow = 4 * torch.randn(1, 2, 40, 56)
    assert torch.equal(backward_warp_no_concat(image, flow), backward_warp(image, flow))


# --- INT8 (nncf post-training quantisation, OpenVINO) ------------------------------------------------------
HAS_NNCF = rtm.available("openvino") and __import__("importlib").util.find_spec("nncf") is not None
#: Score tolerance of the INT8 networks against f32 (docs/runtime.md): |ffp| in dB, str relative.
INT8_FFP_DB = 0.25
INT8_STR_REL = 0.05


def _step_samples(nets, cfg, rng, n=12):
    """Real step inputs of the tiny scorer on a moving clip (calibration data for the quantisation)."""
    sc = SceneScorer(nets, cfg, runtime="torch")
    kept, run = [], sc.runtime.run

    def rec(inputs):
        kept.append([np.array(x, copy=True) for x in inputs])
        return run(inputs)

    sc.runtime.run = rec
    for f in moving_frames(n, rng):
        sc.update(Frame(0.0, f))
    return kept


@pytest.mark.skipif(not HAS_NNCF, reason="needs openvino and nncf (pip install 'xen[fast]')")
def test_int8_is_used_for_its_weights_only(tmp_path, rng, caplog):
    from xen_core.experts.scene.export import SceneStepExport, step_inputs
    from xen_core.experts.scene.scorer import int8_path

    cfg = {**tiny_config(), "residual": True}  # the shipped networks' outputs (D-residual)
    torch.manual_seed(0)
    nets = build_nets(cfg).eval()
    with torch.no_grad():
        for p in nets.parameters():
            p.add_(0.05 * torch.randn_like(p))
    size = tuple(cfg["size"])
    out = int8_path(tmp_path / "scene.pt")
    assert out.name == "scene.int8.xml"
    qtm.quantize_openvino(SceneStepExport(nets), step_inputs(nets, size), _step_samples(nets, cfg, rng), out,
                          extra_key=f"scene|{nets.profile.name}")
    frames = moving_frames(9, rng)
    q = SceneScorer(nets, cfg, runtime="openvino", threads=1, cache=tmp_path, int8=out)
    assert q.runtime.name == "openvino-int8"
    f32 = SceneScorer(nets, cfg, runtime="openvino", threads=1, cache=tmp_path)
    assert f32.runtime.name == "openvino"
    a, b = [q.update(Frame(0.0, f)) for f in frames], [f32.update(Frame(0.0, f)) for f in frames]
    assert [x["ffp"] is None for x in a] == [y["ffp"] is None for y in b]
    diff = [abs(x["ffp"] - y["ffp"]) for x, y in zip(a, b) if y["ffp"] is not None]
    assert 0 < max(diff) <= INT8_FFP_DB  # quantized (not the f32 model), and close to it on frames like its data
    # other weights: the IR is not used (f32, one warning); eager torch never reads it
    with caplog.at_level(logging.WARNING, "xen.runtime"):
        other = SceneScorer(build_nets(cfg).eval(), cfg, runtime="openvino", threads=1, cache=tmp_path, int8=out)
    assert other.runtime.name == "openvino" and any("other weights" in r.getMessage() for r in caplog.records)
    assert SceneScorer(nets, cfg, runtime="torch", int8=out).runtime.name == "torch"


@pytest.mark.skipif(not HAS_NNCF, reason="needs openvino and nncf (pip install 'xen[fast]')")
def test_shipped_int8_scores_stay_within_tolerance_of_f32(shared_data, tmp_path):
    """The shipped INT8 networks on a held-out clip (solidWhiteRight, 10 Hz, 60 frames): ffp within 0.25 dB, str within
    5 %; the IR records which convolutions are INT8 and which f32."""
    from xen_core.experts.scene.scorer import int8_path
    from xen_core.inputs.video import iter_frames

    path = default_checkpoint_path("scene")
    assert int8_path(path).is_file(), f"no shipped INT8 model at {int8_path(path)}"
    frames = [f.image for _, f in zip(range(60), iter_frames(shared_data / "udacity" / "solidWhiteRight.mp4", fps=10))]
    ckpt = load_checkpoint(path, "scene")
    q = SceneScorer.from_loaded(ckpt, runtime="openvino", threads=1, cache=tmp_path, precision="auto")
    f32 = SceneScorer.from_loaded(ckpt, runtime="openvino", threads=1, cache=tmp_path, precision="f32")
    assert q.runtime.name == "openvino-int8" and f32.runtime.name == "openvino"
    import openvino as ov

    ir = ov.Core().read_model(str(int8_path(path)))
    int8, f32_layers = (str(ir.get_rt_info(k).astype(str)).split(",") for k in (qtm.INT8_LAYERS_KEY, qtm.F32_LAYERS_KEY))
    assert (int8, f32_layers) == tuple(map(list, qtm.conv_precisions(ir))) and int8 and f32_layers
    for x, y in zip([q.update(Frame(0.0, f)) for f in frames], [f32.update(Frame(0.0, f)) for f in frames]):
        if y["ffp"] is not None:
            assert abs(x["ffp"] - y["ffp"]) <= INT8_FFP_DB, (x, y)
        if y["str"] is not None:
            assert abs(x["str"] - y["str"]) <= INT8_STR_REL * abs(y["str"]), (x, y)


@pytest.mark.skipif(not HAS_NNCF, reason="needs openvino and nncf (pip install 'xen[fast]')")
def test_accuracy_control_keeps_the_worst_validation_item_within_max_drop(tmp_path, rng):
    """quantize_openvino with validation + metric runs nncf's accuracy control: plain INT8 is far outside a strict
    per-item tolerance on the prediction, the accuracy-controlled IR is within max_drop of it on every validation
    item (some operations back in f32), and the IR records its INT8 and f32 convolutions."""
    import openvino as ov

    from xen_core.experts.scene.export import SceneStepExport, step_inputs

    cfg = {**tiny_config(), "residual": True}
    torch.manual_seed(0)
    nets = build_nets(cfg).eval()
    with torch.no_grad():
        for p in nets.parameters():
            p.add_(0.05 * torch.randn_like(p))
    samples = _step_samples(nets, cfg, rng)
    step = SceneStepExport(nets).eval()
    with torch.no_grad():
        refs = [step(*[torch.from_numpy(a) for a in x])[2].numpy() for x in samples]
    tol = 2e-3  # of the prediction in [-1, 1]: plain INT8 is well outside it

    def metric(outs, ref):
        return -float(np.abs(outs[2] - ref).max()) / tol

    validation = list(zip(samples, refs))
    size = tuple(cfg["size"])

    def worst(path):
        c = ov.Core().compile_model(str(path), "CPU")
        return min(metric([np.asarray(c(x)[o]) for o in c.outputs], r) for x, r in validation)

    plain = qtm.quantize_openvino(step, step_inputs(nets, size), samples, tmp_path / "plain.xml")
    ac = qtm.quantize_openvino(step, step_inputs(nets, size), samples, tmp_path / "ac.xml", validation=validation,
                               metric=metric, max_drop=0.5, ranking_subset_size=4)
    assert worst(plain) < -1.0 and worst(ac) >= -0.5 - 1e-6
    ir = ov.Core().read_model(str(ac))
    int8, f32 = (str(ir.get_rt_info(k).astype(str)) for k in (qtm.INT8_LAYERS_KEY, qtm.F32_LAYERS_KEY))
    assert (int8.split(",") if int8 else [], f32.split(",")) == qtm.conv_precisions(ir) and f32
