"""Interaction expert (Sec. 4.2): GRU-AE reconstruction of trajectory pairs."""
from __future__ import annotations

from xen_core.experts.interaction.model import GRUAE, TAU_STD, InteractionConfig, anchor_transform, interaction_loss
from xen_core.experts.interaction.scorer import InteractionScorer, select_pairs

__all__ = ["GRUAE", "InteractionConfig", "InteractionScorer", "TAU_STD", "anchor_transform", "interaction_loss",
           "select_pairs", "describe"]

#: Table 7 of the paper.
PAPER_PARAMS = 0.2e6
PAPER_FLOPS = 0.5e6


def describe() -> list[dict]:
    """Parameter and compute counts of the interaction expert, next to Table 7 (for ``xen info``)."""
    import torch

    from xen_core.complexity import count_macs

    cfg = InteractionConfig()
    params = sum(p.numel() for p in GRUAE(cfg).parameters())
    return [{
        "model": "interaction",
        "profile": f"GRU-AE, T_int={cfg.t_int}, one pair",
        "params": int(params),
        "flops": float(count_macs(lambda: GRUAE(cfg), lambda: torch.zeros(1, cfg.t_int, 8))),
        "paper_params": PAPER_PARAMS,
        "paper_flops": PAPER_FLOPS,
        "note": ("flops = multiply-accumulates of one pair-window forward pass (Linear + GRU products), the "
                 "convention that reproduces Table 7; x2 for FLOPs in the add+multiply sense; a frame costs "
                 f"up to N_max={cfg.n_max} pairs. Params include the 8-value learned SOS state."),
    }]
