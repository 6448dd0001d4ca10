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

INT8 post-training quantisation for OpenVINO, and loading its IR, is :mod:`xen_core.quantize`.
"""
from __future__ import annotations

import hashlib
import importlib.util
import logging
import os
import tempfile
import warnings
from pathlib import Path
from typing import Protocol, Sequence, runtime_checkable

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
        path: The ONNX file, or an OpenVINO IR (``.xml``, e.g. the INT8 model of
            :func:`~xen_core.quantize.quantize_openvino`).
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


def weights_key(module: nn.Module, example_inputs: Sequence[np.ndarray], extra: str = "") -> str:
    """SHA-256 of the module's class, state dict, input shapes, ``extra`` and the exporter versions.

    The class enters as its dotted name, or as the module's ``weights_key_class`` attribute when it has one (a
    class whose keys must not depend on the module it is defined in).
    """
    h = hashlib.sha256()
    cls = getattr(module, "weights_key_class", None) or f"{type(module).__module__}.{type(module).__qualname__}"
    h.update(f"{cls}|{extra}|torch {torch.__version__}|opset {OPSET}|".encode())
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
            runtimes (e.g. :class:`~xen_core.experts.scene.export.SceneStepExport`). Eager torch, the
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
        # with a compiled backend torch only runs small pre/post-processing (losses on 256x256 maps: ~1 ms):
        # one thread, so that no OpenMP pool spins next to the backend's (measured: docs/runtime.md)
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
