"""Table 7 rows of the image baselines: parameters and MACs of one profile next to the paper's numbers."""
from __future__ import annotations

from typing import Callable

import torch

from xen_core.complexity import count_macs_both, count_params


def profile_row(model: str, profile: str, build: Callable[[], torch.nn.Module],
                inputs: Callable[[], tuple[torch.Tensor, ...]], paper: tuple[int, int], note: str) -> dict:
    """Params and MACs of one profile of an image baseline, next to its row of Table 7.

    ``flops`` is :func:`xen_core.complexity.count_macs` in the ``"output"`` convention (ConvTranspose2d counted
    per output position), which reproduces Table 7; the note gives the ``"input"`` count too.

    Args:
        model: Its score column (``conv_ae``).
        profile: The profile name (``paper``, ``edge``).
        build: Builds the network of that profile.
        inputs: Its forward's inputs (batch 1).
        paper: Table 7's ``(params, flops)``.
        note: What the profile is (frames, size, widths).
    """
    macs = count_macs_both(build, inputs)
    return {"model": model, "profile": profile, "params": count_params(build()), "flops": float(macs["output"]),
            "paper_params": paper[0], "paper_flops": paper[1],
            "note": f"{note}; flops = MACs per frame with ConvTranspose2d counted per output position (the "
                    f"convention that reproduces Table 7); per input position it is {macs['input'] / 1e9:.2f}G."}
