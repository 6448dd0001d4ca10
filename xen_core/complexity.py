"""The one parameter and multiply-accumulate (MAC) counter of xen (``xen info``, Table 7).

MACs are counted with forward hooks during one forward pass. Build the model and its inputs on the
``meta`` device (pass zero-argument callables, or use :func:`torch.device` yourself) and the pass
costs neither memory nor arithmetic, so even the paper-size models are free to describe.

Counted layers: convolutions and transposed convolutions (any dimension), ``Linear``, ``GRUCell``
and single-direction ``GRU``. Bias adds, activations, normalisation, pooling and upsampling are not
counted (they are < 1% of every model here). One MAC is one multiply plus one add; Table 7's
"FLOPs" are these MACs, not twice them (its 42.2G for AnoPred and 114.9G for Conv-AE are matched
by the ``"output"`` count, not by twice it).

Two conventions, which differ on transposed convolutions only:

* ``convention="output"`` (**the default, Table 7's and the ``thop`` profiler's**): every
  convolution-like layer costs ``output elements x C_in / groups x prod(kernel)``, the formula of a
  convolution applied to its output. For a 2x2 stride-2 up-convolution that is 4x its real
  arithmetic. ``xen info``'s ``flops`` column uses this convention so that it compares with Table 7.
* ``convention="input"``: the arithmetic a transposed convolution really does, ``input elements x
  C_out / groups x prod(kernel)`` (each input element is multiplied into ``C_out x prod(kernel)``
  outputs). The notes of ``xen info`` give this count too.
"""
from __future__ import annotations

import math
from typing import Callable, Sequence, Union

import torch
from torch import nn

from xen_core.errors import XenError

#: The MAC conventions (see the module docstring).
CONVENTIONS = ("output", "input")

ModelArg = Union[nn.Module, Callable[[], nn.Module]]
InputsArg = Union[torch.Tensor, Sequence[torch.Tensor], Callable[[], Union[torch.Tensor, Sequence[torch.Tensor]]]]


def format_count(n: float | None, unit: str = "") -> str:
    """A parameter or MAC count for a table: ``1.23G``, ``4.56M``, ``7.89k``, ``12`` (``-`` for None)."""
    if n is None:
        return "-"
    for div, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(n) >= div:
            return f"{n / div:.2f}{suffix}{unit}"
    return f"{n:.0f}{unit}"


def count_params(model: nn.Module) -> int:
    """Number of parameters (trainable or not)."""
    return int(sum(p.numel() for p in model.parameters()))


def _materialise(model: ModelArg, inputs: InputsArg) -> tuple[nn.Module, InputsArg]:
    """Call the builder callables (model and/or inputs) on the meta device."""
    if isinstance(model, nn.Module) and not callable(inputs):
        return model, inputs
    with torch.device("meta"):
        if not isinstance(model, nn.Module):
            model = model()
        if callable(inputs):
            inputs = inputs()
    return model, inputs


def _layer_macs(m: nn.Module, x: torch.Tensor, out: torch.Tensor | tuple, convention: str) -> int:
    if isinstance(m, nn.modules.conv._ConvTransposeNd):
        k = math.prod(m.kernel_size)
        if convention == "input":
            return x.numel() * (m.out_channels // m.groups) * k
        return out.numel() * (m.in_channels // m.groups) * k
    if isinstance(m, nn.modules.conv._ConvNd):
        return out.numel() * (m.in_channels // m.groups) * math.prod(m.kernel_size)
    if isinstance(m, nn.Linear):
        return out.numel() * m.in_features
    if isinstance(m, nn.GRUCell):
        rows = x.numel() // m.input_size
        return rows * 3 * (m.input_size + m.hidden_size) * m.hidden_size
    if isinstance(m, nn.GRU):
        steps = x.numel() // m.input_size  # sequence length x batch
        per = 3 * (m.input_size + m.hidden_size) * m.hidden_size
        per += (m.num_layers - 1) * 3 * 2 * m.hidden_size * m.hidden_size
        return steps * per
    return 0


def count_macs(model: ModelArg, inputs: InputsArg, convention: str = "output") -> int:
    """MACs of one forward pass of ``model(*inputs)``.

    Args:
        model: The module, or a zero-argument callable that builds it (called on the meta device).
        inputs: The forward's positional input(s): a tensor, a sequence of tensors, or a
            zero-argument callable returning them (called on the meta device).
        convention: ``"output"`` (Table 7 / thop, the default) or ``"input"`` (true arithmetic of
            transposed convolutions); see the module docstring.

    Returns:
        The MAC count.

    Raises:
        XenError: On an unknown convention or a bidirectional GRU (not supported).
    """
    if convention not in CONVENTIONS:
        raise XenError(f"unknown MAC convention {convention!r}; expected one of {','.join(CONVENTIONS)}")
    model, inputs = _materialise(model, inputs)
    args = (inputs,) if isinstance(inputs, torch.Tensor) else tuple(inputs)
    total = 0

    def hook(m: nn.Module, inp: tuple, out: torch.Tensor | tuple) -> None:
        nonlocal total
        total += _layer_macs(m, inp[0], out, convention)

    layers = [m for m in model.modules() if isinstance(m, (nn.modules.conv._ConvNd, nn.Linear, nn.GRUCell, nn.GRU))]
    if any(isinstance(m, nn.GRU) and m.bidirectional for m in layers):
        raise XenError("count_macs: bidirectional GRUs are not supported")
    handles = [m.register_forward_hook(hook) for m in layers]
    try:
        with torch.no_grad():
            model(*args)
    finally:
        for h in handles:
            h.remove()
    return total


def count_macs_both(model: ModelArg, inputs: InputsArg) -> dict[str, int]:
    """``{"output": ..., "input": ...}``: both conventions, from one forward pass each."""
    model, inputs = _materialise(model, inputs)
    return {c: count_macs(model, inputs, c) for c in CONVENTIONS}
