"""Behavior expert (Sec. 4.3): FOL-style future object localisation and prediction consistency."""
from __future__ import annotations

from xen_core.experts.behavior.model import MODALITIES, BehaviorConfig, BehaviorModel, parse_inputs
from xen_core.experts.behavior.scorer import BehaviorScorer

__all__ = ["BehaviorConfig", "BehaviorModel", "BehaviorScorer", "MODALITIES", "parse_inputs", "describe"]

#: Table 7 of the paper.
PAPER_PARAMS = 3.5e6
PAPER_FLOPS = 10.8e6


def describe() -> list[dict]:
    """Parameter and compute counts of each Table 6 modality, next to Table 7 (for ``xen info``)."""
    from xen_core.experts.behavior.backbone import MobileNetV2Trunk
    from xen_core.experts.behavior.model import macs_by_part

    backbone = sum(p.numel() for p in MobileNetV2Trunk().parameters())
    rows = []
    for inputs in MODALITIES:
        cfg = BehaviorConfig(inputs=inputs)
        params = sum(p.numel() for p in BehaviorModel(cfg).parameters())
        macs = macs_by_part(cfg)
        per_object = sum(v for k, v in macs.items() if k != "image_head_per_frame")
        note = ("flops = multiply-accumulates per tracked object and step (encoders + fusion + delta=10 "
                "decoder steps), the convention that reproduces Table 7; x2 for add+multiply FLOPs.")
        if "image" in inputs:
            note += (f" Params exclude the frozen MobileNetV2 trunk ({backbone / 1e6:.2f}M, ImageNet weights, not "
                     f"trained, not in the checkpoint); the trainable image head (conv160, conv32, FC512 on "
                     f"{cfg.image_size[0]}x{cfg.image_size[1]} input) adds "
                     f"{macs['image_head_per_frame'] / 1e6:.1f}M MACs once per frame. Table 7's 3.5M / 10.8M "
                     f"match box+flow plus the wider fusion layer without the conv head (3.47M params, 10.7M MACs).")
        elif inputs == ("box",):
            note += " Box-only: no flow GRU, the fusion sees h_box alone (shipped default, KITTI has no frames)."
        rows.append({"model": "behavior", "profile": "+".join(inputs), "params": int(params),
                     "flops": float(per_object), "paper_params": PAPER_PARAMS, "paper_flops": PAPER_FLOPS,
                     "note": note})
    return rows
