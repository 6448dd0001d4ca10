"""Parameter and multiply-accumulate counts of the image baselines (for ``xen info`` and Table 7).

MACs are counted with forward hooks on a forward pass on the ``meta`` device (shapes only, no
arithmetic, so the paper-size models cost nothing to describe). Two conventions are returned:

* ``macs``: the convention that reproduces the paper's Table 7 (the one of the common ``thop``
  profiler): a ``ConvTranspose2d`` is counted per *output* position,
  ``out_numel * C_in * k_h * k_w / groups``, like a convolution;
* ``macs_input``: the arithmetic a transposed convolution really does, per *input* position,
  ``in_numel * C_out * k_h * k_w / groups``.

Both count convolutions and linear layers only (no bias adds, activations or pooling), and the
paper's "FLOPs" are these MACs (Table 7's 42.2G for AnoPred and 114.9G for Conv-AE are matched by
``macs``, not by twice it).
"""
from __future__ import annotations

from typing import Callable

import torch
from torch import nn


def count_params(model: nn.Module) -> int:
    """Number of parameters."""
    return int(sum(p.numel() for p in model.parameters()))


def count_macs(build: Callable[[], nn.Module], inputs: Callable[[], tuple[torch.Tensor, ...]]) -> dict[str, int]:
    """MACs of one forward pass of ``build()`` on ``inputs()`` (both made on the meta device).

    Args:
        build: Returns the model (called inside ``torch.device("meta")``).
        inputs: Returns the positional inputs of ``forward`` (called inside the same context).

    Returns:
        ``{"macs": ..., "macs_input": ...}`` (see the module docstring).
    """
    totals = {"macs": 0, "macs_input": 0}

    def hook(mod: nn.Module, args, out) -> None:
        x = args[0]
        if isinstance(mod, nn.Conv2d):
            k = mod.in_channels // mod.groups * mod.kernel_size[0] * mod.kernel_size[1]
            n = out.numel() * k
            totals["macs"] += n
            totals["macs_input"] += n
        elif isinstance(mod, nn.ConvTranspose2d):
            k = mod.kernel_size[0] * mod.kernel_size[1] // mod.groups
            totals["macs"] += out.numel() * mod.in_channels * k
            totals["macs_input"] += x.numel() * mod.out_channels * k
        elif isinstance(mod, nn.Linear):
            n = out.numel() * mod.in_features
            totals["macs"] += n
            totals["macs_input"] += n

    with torch.device("meta"):
        model = build()
        args = inputs()
        handles = [m.register_forward_hook(hook) for m in model.modules()
                   if isinstance(m, (nn.Conv2d, nn.ConvTranspose2d, nn.Linear))]
        try:
            with torch.no_grad():
                model(*args)
        finally:
            for h in handles:
                h.remove()
    return totals
