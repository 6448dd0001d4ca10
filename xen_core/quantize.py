"""INT8 post-training quantisation of a fixed-shape torch module for OpenVINO (nncf), and loading the result.

:func:`quantize_openvino` exports the module to ONNX (:func:`xen_core.runtime.export_onnx`), quantizes it with
``nncf`` on real calibration inputs and saves an OpenVINO IR that records the weights it belongs to
(:func:`xen_core.runtime.weights_key`) and its convolutions by precision; :func:`load_int8` runs such an IR on
:class:`~xen_core.runtime.OpenVINORuntime` when it belongs to the module at hand, else returns None (f32 is
then used). ``scripts/quantize_scene.py`` makes the scene expert's IR; ``docs/runtime.md`` has the measurements.
"""
from __future__ import annotations

import logging
import tempfile
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import torch
from torch import nn

from xen_core.runtime import OpenVINORuntime, Runtime, TorchRuntime, available, export_onnx, weights_key

log = logging.getLogger("xen.runtime")


#: rt_info key of an INT8 IR that holds the :func:`~xen_core.runtime.weights_key` of the module it was quantized
#: from.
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

    The IR records :func:`~xen_core.runtime.weights_key` under :data:`INT8_KEY`, so that a loader can check that
    it belongs to the weights at hand, and its INT8 and f32 convolutions (:func:`conv_precisions`) under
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
    unreadable or belongs to other weights (its :data:`INT8_KEY` is not this module's
    :func:`~xen_core.runtime.weights_key`), or its outputs do not have the module's shapes or are not finite.

    Unlike :func:`~xen_core.runtime.compile_module` there is no element-wise comparison with eager torch at load:
    INT8 rounding depends on the inputs (random inputs outside the calibration ranges are clipped), so the
    tolerance is tested on the scores of real frames (``test/experts/test_scene_runtime.py``).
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
