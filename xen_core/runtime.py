"""Inference runtimes for fixed-shape torch modules: eager torch, ONNX Runtime, OpenVINO.

Training always uses eager torch. For inference, a module with fixed input
shapes (the scene networks at batch 1, 256x256) can be exported once to ONNX
and run by ONNX Runtime or OpenVINO, which are 2-5x faster on this CPU than
eager torch for these small convolutions (``docs/runtime.md``,
``bench/bench_runtime.py``). Every backend has the same interface::

    rt = compile_module(module, example_inputs, runtime="auto", threads=1)
    outputs = rt.run([x1, x2, ...])   # float32 numpy arrays in, a list of numpy arrays out

* ``runtime``: ``auto`` (the fastest installed, in the measured order
  :data:`PREFERENCE`), ``torch``, ``onnxruntime`` or ``openvino``. A requested
  backend whose package is missing falls back to torch with one log line.
* ``threads``: the intra-op thread budget, with no spinning pools, so that
  several expert processes share few cores without oversubscribing them
  (ONNX Runtime: ``intra_op_num_threads``, inter-op 1, sequential, spinning
  off; OpenVINO: ``INFERENCE_NUM_THREADS``, one stream, latency hint, no
  pinning; torch: ``torch.set_num_threads``, process-wide). With a compiled
  backend, torch (left with pre/post-processing only) is set to 1 thread.
* The ONNX export is cached in the user cache dir (``$XEN_CACHE_DIR``, else
  ``$XDG_CACHE_HOME/xen/runtime``, else ``~/.cache/xen/runtime``) under a key
  that is the SHA-256 of the module's weights, its input shapes and the
  exporter versions, so a retrained checkpoint gets a new export. Each
  compiled backend is checked against eager torch on fixed random inputs at
  load; a cache file that fails to load or to match is rebuilt, and if the
  rebuilt one fails too the module runs on eager torch (one log line).
"""
from __future__ import annotations

import hashlib
import importlib.util
import logging
import os
import tempfile
import warnings
from pathlib import Path
from typing import Any, Callable, Protocol, Sequence, runtime_checkable

import numpy as np
import torch
from torch import nn

from xen_core.errors import XenError

log = logging.getLogger("xen.runtime")

#: Backends, fastest first as measured on the 2-core CPU of this project (docs/runtime.md).
PREFERENCE: tuple[str, ...] = ("openvino", "onnxruntime", "torch")
#: Accepted values of the ``runtime`` option.
RUNTIMES: tuple[str, ...] = ("auto", "torch", "onnxruntime", "openvino")
#: ONNX opset of the export (supported by onnxruntime >= 1.14 and OpenVINO >= 2023).
OPSET = 17
#: Load-time check of a compiled backend against eager torch: max |a - b| <= RTOL * max |b| (float32 rounding:
#: the backward warp's bilinear sampling differs by ~2e-5 between OpenVINO and torch).
RTOL = 1e-4

_PACKAGES = {"onnxruntime": "onnxruntime", "openvino": "openvino"}


@runtime_checkable
class Runtime(Protocol):
    """One backend running one fixed-shape module."""

    name: str
    threads: int

    def run(self, inputs: Sequence[np.ndarray]) -> list[np.ndarray]:
        """Float32 arrays in the module's input order -> its outputs as float32 arrays (owned by the caller)."""
        ...


def available(name: str) -> bool:
    """Whether backend ``name`` can be used here (torch always; the others when their package imports)."""
    if name == "torch":
        return True
    pkg = _PACKAGES.get(name)
    if pkg is None:
        raise XenError(f"unknown runtime {name!r}; expected one of {','.join(RUNTIMES)}")
    if importlib.util.find_spec(pkg) is None:
        return False
    if name == "onnxruntime" or name == "openvino":  # both read the ONNX export, which needs the onnx package
        return importlib.util.find_spec("onnx") is not None
    return True


def resolve_runtime(runtime: str = "auto") -> str:
    """The backend that ``runtime`` means here: ``auto`` -> the first available of :data:`PREFERENCE`;
    a named backend whose package is missing -> ``torch``, with one warning line."""
    if runtime not in RUNTIMES:
        raise XenError(f"unknown runtime {runtime!r}; expected one of {','.join(RUNTIMES)}")
    if runtime == "auto":
        return next(n for n in PREFERENCE if available(n))
    if not available(runtime):
        log.warning("runtime %s requested but package %r (and onnx) is not installed: using eager torch "
                    "(pip install 'xen[fast]')", runtime, _PACKAGES[runtime])
        return "torch"
    return runtime


def _threads(threads: int | None) -> int:
    n = torch.get_num_threads() if threads is None else int(threads)
    if n < 1:
        raise XenError(f"threads must be >= 1, got {threads}")
    return n


class TorchRuntime:
    """Eager torch (the training path and the fallback).

    Args:
        module: The module; called as ``module(*inputs)`` under ``torch.inference_mode``.
        threads: ``torch.set_num_threads`` (process-wide); None keeps the current setting.
    """

    name = "torch"

    def __init__(self, module: nn.Module, threads: int | None = None) -> None:
        self.module = module.eval()
        self.threads = _threads(threads)
        if threads is not None:
            torch.set_num_threads(self.threads)

    @torch.inference_mode()
    def run(self, inputs: Sequence[np.ndarray]) -> list[np.ndarray]:
        out = self.module(*(torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32)) for x in inputs))
        out = out if isinstance(out, (tuple, list)) else (out,)
        return [o.numpy() for o in out]


class OnnxRuntime:
    """ONNX Runtime CPU session: ``threads`` intra-op, 1 inter-op, sequential, spinning disabled.

    Args:
        path: The ONNX file.
        threads: Intra-op threads.
    """

    name = "onnxruntime"

    def __init__(self, path: str | Path, threads: int | None = None) -> None:
        import onnxruntime as ort

        self.threads = _threads(threads)
        so = ort.SessionOptions()
        so.intra_op_num_threads = self.threads
        so.inter_op_num_threads = 1
        so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        so.add_session_config_entry("session.intra_op.allow_spinning", "0")  # no busy-waiting pool
        so.add_session_config_entry("session.inter_op.allow_spinning", "0")
        so.log_severity_level = 3
        self.session = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
        self._names = [i.name for i in self.session.get_inputs()]

    def run(self, inputs: Sequence[np.ndarray]) -> list[np.ndarray]:
        feeds = {n: np.ascontiguousarray(x, dtype=np.float32) for n, x in zip(self._names, inputs)}
        return list(self.session.run(None, feeds))


class OpenVINORuntime:
    """OpenVINO CPU plugin: one stream, ``INFERENCE_NUM_THREADS`` = threads, latency hint, f32, no pinning.

    Args:
        path: The ONNX file, or an OpenVINO IR (``.xml``, e.g. the INT8 model of :func:`quantize_openvino`).
        threads: Inference threads.
    """

    name = "openvino"

    def __init__(self, path: str | Path, threads: int | None = None) -> None:
        import openvino as ov

        self.threads = _threads(threads)
        core = ov.Core()
        config = {"INFERENCE_NUM_THREADS": self.threads, "NUM_STREAMS": 1, "PERFORMANCE_HINT": "LATENCY",
                  "INFERENCE_PRECISION_HINT": "f32", "ENABLE_CPU_PINNING": False}
        model = core.read_model(str(path))
        self.precision = "int8" if any(op.get_type_name() == "FakeQuantize" for op in model.get_ops()) else "f32"
        if self.precision == "int8":
            self.name = "openvino-int8"
        self.compiled = core.compile_model(model, "CPU", config)
        self.request = self.compiled.create_infer_request()
        self._outputs = list(self.compiled.outputs)

    def run(self, inputs: Sequence[np.ndarray]) -> list[np.ndarray]:
        # share_inputs: the (contiguous float32) arrays are read in place, not copied into the request's tensors
        # (synchronous infer; identical outputs, ~0.5 ms less per scene step)
        res = self.request.infer([np.ascontiguousarray(x, dtype=np.float32) for x in inputs], share_inputs=True)
        return [np.array(res[o], dtype=np.float32, copy=True) for o in self._outputs]  # request buffers are reused


#: rt_info key of an INT8 IR that holds the :func:`weights_key` of the module it was quantized from.
INT8_KEY = "xen_weights_key"


#: rt_info keys of an INT8 IR listing its convolutions by precision (names as in the ONNX export).
INT8_LAYERS_KEY, F32_LAYERS_KEY = "xen_int8_layers", "xen_f32_layers"


def conv_precisions(model) -> tuple[list[str], list[str]]:
    """``(int8, f32)``: the convolutions of an OpenVINO model whose activation input is quantized (a
    ``FakeQuantize`` feeds it: run in INT8) and the others (f32)."""
    int8, f32 = [], []
    for op in model.get_ordered_ops():
        if op.get_type_name() in ("Convolution", "ConvolutionBackpropData", "GroupConvolution"):
            src = op.input_value(0).get_node()
            (int8 if src.get_type_name() == "FakeQuantize" else f32).append(op.get_friendly_name())
    return int8, f32


def quantize_openvino(module: nn.Module, example_inputs: Sequence[np.ndarray],
                      calibration: Sequence[Sequence[np.ndarray]], path: str | Path, extra_key: str = "",
                      ignored_patterns: Sequence[str] = (), validation: Sequence[tuple[Sequence[np.ndarray], Any]] = (),
                      metric: Callable[[list[np.ndarray], Any], float] | None = None, max_drop: float = 0.0,
                      preset: str | None = None, fast_bias_correction: bool = True,
                      ranking_subset_size: int | None = None) -> Path:
    """Post-training INT8 quantisation of ``module`` with ``nncf`` (OpenVINO backend), saved as IR ``path`` (.xml).

    The module is exported to ONNX at the example shapes, read by OpenVINO and quantized by
    ``nncf.quantize`` on ``calibration`` (a list of input lists, real inputs of the model: the activation
    ranges come from them; ``ignored_patterns``: regular expressions of ONNX node names kept in f32, e.g.
    ``".*/str/.*"``). With ``validation`` and ``metric`` it is ``nncf.quantize_with_accuracy_control``
    instead: ``validation`` is a list of ``(inputs, target)`` and ``metric(outputs, target)`` the score of one
    item (higher is better); the model's metric is the **worst** item's, and nncf reverts the most sensitive
    operations to f32 until it is within ``max_drop`` (absolute) of the f32 model's. ``preset``: nncf's
    ``performance`` (default, symmetric) or ``mixed`` (asymmetric activations); ``ranking_subset_size``: the
    validation items nncf ranks the operations on (its default when None).

    The IR records :func:`weights_key` under :data:`INT8_KEY`, so that a loader can check that it belongs to
    the weights at hand, and its INT8 and f32 convolutions (:func:`conv_precisions`) under
    :data:`INT8_LAYERS_KEY` and :data:`F32_LAYERS_KEY`.
    """
    import nncf
    import openvino as ov

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="xen-int8-") as tmp:
        onnx_path = export_onnx(module, example_inputs, Path(tmp) / "model.onnx")
        model = ov.Core().read_model(str(onnx_path))
        data = [[np.ascontiguousarray(x, dtype=np.float32) for x in inp] for inp in calibration]
        kw: dict[str, Any] = {"subset_size": len(data), "fast_bias_correction": fast_bias_correction}
        if ignored_patterns:
            kw["ignored_scope"] = nncf.IgnoredScope(patterns=list(ignored_patterns), validate=False)
        if preset is not None:
            kw["preset"] = nncf.QuantizationPreset(preset)
        if validation and metric is not None:
            def validate(compiled, items):  # the worst item's metric, and every item's (nncf ranks on them)
                vals = []
                for inputs, target in items:
                    res = compiled([np.ascontiguousarray(x, dtype=np.float32) for x in inputs])
                    vals.append(float(metric([np.asarray(res[o]) for o in compiled.outputs], target)))
                return min(vals), vals

            from nncf.quantization.advanced_parameters import AdvancedAccuracyRestorerParameters

            restorer = AdvancedAccuracyRestorerParameters(ranking_subset_size=ranking_subset_size)
            q = nncf.quantize_with_accuracy_control(model, nncf.Dataset(data), nncf.Dataset(list(validation)),
                                                    validate, max_drop=max_drop,
                                                    advanced_accuracy_restorer_parameters=restorer, **kw)
        else:
            q = nncf.quantize(model, nncf.Dataset(data), **kw)
    q.set_rt_info(weights_key(module, example_inputs, extra_key), INT8_KEY)
    int8, f32 = conv_precisions(q)
    q.set_rt_info(",".join(int8), INT8_LAYERS_KEY)
    q.set_rt_info(",".join(f32), F32_LAYERS_KEY)
    ov.save_model(q, str(path), compress_to_fp16=False)
    return path


def load_int8(path: str | Path, module: nn.Module, example_inputs: Sequence[np.ndarray], threads: int | None,
              extra_key: str = "") -> Runtime | None:
    """The INT8 IR at ``path`` on OpenVINO, or None (one log line) when OpenVINO is missing, the file is missing,
    unreadable or belongs to other weights (its :data:`INT8_KEY` is not this module's :func:`weights_key`), or
    its outputs do not have the module's shapes or are not finite.

    Unlike :func:`compile_module` there is no element-wise comparison with eager torch at load: INT8 rounding
    depends on the inputs (random inputs outside the calibration ranges are clipped), so the tolerance is
    tested on the scores of real frames (``test/experts/test_scene_runtime.py``).
    """
    path = Path(path)
    if not path.is_file():
        return None
    if not available("openvino"):
        log.info("INT8 model %s needs openvino: using f32", path)
        return None
    import openvino as ov

    try:
        model = ov.Core().read_model(str(path))
        key = str(model.get_rt_info(INT8_KEY).astype(str)) if model.has_rt_info(INT8_KEY) else ""
    except Exception as e:  # a truncated or foreign file
        log.warning("INT8 model %s unreadable (%s): using f32", path, type(e).__name__)
        return None
    if key != weights_key(module, example_inputs, extra_key):
        log.warning("INT8 model %s was quantized from other weights: using f32 (re-run the quantisation)", path)
        return None
    if threads is not None:
        torch.set_num_threads(1)
    rt = OpenVINORuntime(path, threads)
    with torch.inference_mode():
        ref = TorchRuntime(module).run(example_inputs)
    for i, (a, b) in enumerate(zip(rt.run(example_inputs), ref)):
        if a.shape != b.shape or not np.all(np.isfinite(a)):
            log.warning("INT8 model %s: output %d has shape %s (want %s) or is not finite: using f32",
                        path, i, a.shape, b.shape)
            return None
    log.info("runtime openvino-int8 (%d thread(s)) from %s", rt.threads, path)
    return rt


def weights_key(module: nn.Module, example_inputs: Sequence[np.ndarray], extra: str = "") -> str:
    """SHA-256 of the module's class, state dict, input shapes, ``extra`` and the exporter versions."""
    h = hashlib.sha256()
    h.update(f"{type(module).__module__}.{type(module).__qualname__}|{extra}|torch {torch.__version__}|"
             f"opset {OPSET}|".encode())
    for x in example_inputs:
        h.update(f"{tuple(np.shape(x))}|".encode())
    for name, t in module.state_dict().items():
        h.update(name.encode())
        h.update(str(tuple(t.shape)).encode())
        h.update(t.detach().cpu().contiguous().numpy().tobytes())
    return h.hexdigest()


def cache_dir() -> Path:
    """``$XEN_CACHE_DIR``, else ``$XDG_CACHE_HOME/xen/runtime``, else ``~/.cache/xen/runtime``."""
    if os.environ.get("XEN_CACHE_DIR"):
        return Path(os.environ["XEN_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "xen" / "runtime"


def export_onnx(module: nn.Module, example_inputs: Sequence[np.ndarray], path: str | Path) -> Path:
    """Export ``module`` at the shapes of ``example_inputs`` to ONNX at ``path`` (atomically).

    Uses the TorchScript-based exporter (4x quicker than the dynamo one here and
    needing only ``onnx``); falls back to the ``torch.export`` one if it fails.
    """
    path = Path(path)
    args = tuple(torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32)) for x in example_inputs)
    names = [f"input{i}" for i in range(len(args))]
    fd, tmp = tempfile.mkstemp(suffix=".onnx.tmp", dir=path.parent)
    os.close(fd)
    try:
        with warnings.catch_warnings(), torch.inference_mode(False), torch.no_grad():
            warnings.simplefilter("ignore")
            try:
                torch.onnx.export(module.eval(), args, tmp, input_names=names, opset_version=OPSET, dynamo=False)
            except Exception as e:  # the legacy exporter may be gone in a later torch
                log.info("TorchScript ONNX export failed (%s); trying the dynamo exporter", type(e).__name__)
                torch.onnx.export(module.eval(), args, tmp, input_names=names, opset_version=OPSET, dynamo=True,
                                  external_data=False)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def _check(rt: Runtime, reference: list[np.ndarray], inputs: Sequence[np.ndarray]) -> str | None:
    """None when ``rt`` reproduces eager torch on ``inputs``, else why not."""
    out = rt.run(inputs)
    if len(out) != len(reference):
        return f"{len(out)} outputs instead of {len(reference)}"
    for i, (a, b) in enumerate(zip(out, reference)):
        if a.shape != b.shape:
            return f"output {i} has shape {a.shape} instead of {b.shape}"
        err, scale = float(np.max(np.abs(a - b))), float(np.max(np.abs(b)))
        if not err <= RTOL * max(scale, 1e-6):
            return f"output {i} differs from eager torch by {err:.3g} (scale {scale:.3g})"
    return None


def check_inputs(example_inputs: Sequence[np.ndarray], seed: int = 0) -> list[np.ndarray]:
    """Fixed random inputs of the example shapes (normal, std 2) for the load-time check."""
    rng = np.random.default_rng(seed)
    return [(2.0 * rng.standard_normal(np.shape(x))).astype(np.float32) for x in example_inputs]


def _build(name: str, path: Path, threads: int | None) -> Runtime:
    return (OnnxRuntime if name == "onnxruntime" else OpenVINORuntime)(path, threads)


def compile_module(module: nn.Module, example_inputs: Sequence[np.ndarray], runtime: str = "auto",
                   threads: int | None = None, cache: str | Path | None = None, extra_key: str = "",
                   check: Sequence[np.ndarray] | None = None, export: nn.Module | None = None) -> Runtime:
    """A :class:`Runtime` running ``module`` at the shapes of ``example_inputs``.

    Args:
        module: A torch module with float32 tensor inputs and a tensor or tuple-of-tensors output.
        example_inputs: Arrays of the (fixed) input shapes.
        runtime: ``auto``, ``torch``, ``onnxruntime`` or ``openvino`` (see the module docstring).
        threads: Intra-op thread budget; None: ``torch.get_num_threads()``.
        cache: Cache directory of the ONNX export (default :func:`cache_dir`).
        extra_key: Mixed into the cache key (e.g. the profile name).
        check: Inputs of the load-time comparison with eager torch (default :func:`check_inputs`).
        export: The module exported to ONNX for a compiled backend (default ``module``): the same inputs and
            outputs as ``module`` and the same arithmetic up to float rounding, written for the compiled
            runtimes (e.g. :class:`~xen_core.experts.scene.scorer.SceneStepExport`). Eager torch, the
            fallback and the reference of the load-time check stay ``module``; the cache key is ``export``'s.

    Returns:
        The compiled backend; :class:`TorchRuntime` when ``runtime`` resolves to torch or the export
        cannot be made to reproduce eager torch.
    """
    name = resolve_runtime(runtime)
    module = module.eval()
    if name == "torch":
        return TorchRuntime(module, threads)
    if threads is not None:
        _threads(threads)
        # torch now only runs small pre/post-processing (losses on 256x256 maps: ~1 ms): one thread, so
        # that no OpenMP pool spins next to the backend's (measured: docs/runtime.md)
        torch.set_num_threads(1)
    check = list(check) if check is not None else check_inputs(example_inputs)
    with torch.inference_mode():
        ref = [o.copy() for o in TorchRuntime(module).run(check)]
    export = (export if export is not None else module).eval()
    key = weights_key(export, example_inputs, extra_key)
    folder = Path(cache) if cache is not None else cache_dir()
    tmpdir: tempfile.TemporaryDirectory | None = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if not os.access(folder, os.W_OK):
            raise PermissionError(str(folder))
    except OSError as e:
        tmpdir = tempfile.TemporaryDirectory(prefix="xen-runtime-")
        log.warning("runtime cache %s is not writable (%s): exporting to a temporary dir", folder, e)
        folder = Path(tmpdir.name)
    path = folder / f"{key[:32]}.onnx"
    try:
        why = "no cached export"
        for attempt in range(2):
            if attempt or not path.is_file():
                if attempt:
                    log.warning("runtime cache %s unusable (%s): rebuilding it", path, why)
                try:
                    export_onnx(export, example_inputs, path)
                except Exception as e:  # an op the exporter does not know
                    why = f"ONNX export failed: {type(e).__name__}: {str(e).splitlines()[0][:160] if str(e) else ''}"
                    break
            try:
                rt = _build(name, path, threads)
                why = _check(rt, ref, check)
            except Exception as e:  # a truncated or foreign cache file
                why = f"{type(e).__name__}: {str(e).splitlines()[0][:160] if str(e) else ''}"
            if why is None:
                log.info("runtime %s (%d thread(s)) from %s", name, rt.threads, path)
                return rt
        log.warning("runtime %s does not reproduce eager torch (%s): using eager torch", name, why)
        return TorchRuntime(module, threads)
    finally:
        if tmpdir is not None:
            tmpdir.cleanup()
