"""Deprecated: the baselines' old MAC counter, now a thin alias of :mod:`xen_core.complexity`.

Kept only until ``xen_core/baselines/`` calls :func:`xen_core.complexity.count_macs` directly; then
delete this file. ``macs`` is the ``"output"`` convention (Table 7), ``macs_input`` the ``"input"`` one.
"""
from __future__ import annotations

from typing import Callable

import torch
from torch import nn

from xen_core.complexity import count_macs_both, count_params

__all__ = ["count_macs", "count_params"]


def count_macs(build: Callable[[], nn.Module], inputs: Callable[[], tuple[torch.Tensor, ...]]) -> dict[str, int]:
    """``{"macs": output-convention MACs, "macs_input": input-convention MACs}`` (old interface)."""
    both = count_macs_both(build, inputs)
    return {"macs": both["output"], "macs_input": both["input"]}
