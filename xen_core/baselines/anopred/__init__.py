"""AnoPred baseline (Liu et al. 2018): ``model`` (pure torch u-net), ``scorer`` (streaming), ``train``."""
from __future__ import annotations

from xen_core.baselines.anopred.model import (PAPER_FLOPS, PAPER_PARAMS, PROFILES, AnoPredConfig, UNet, anopred_loss,
                                              describe_profile, error_map, get_profile, neg_psnr_from_map)
from xen_core.baselines.anopred.scorer import AnoPredScorer
from xen_core.baselines.anopred.train import TASK, train_anopred

__all__ = ["AnoPredConfig", "AnoPredScorer", "UNet", "PROFILES", "PAPER_PARAMS", "PAPER_FLOPS", "TASK",
           "anopred_loss", "describe_profile", "error_map", "get_profile", "neg_psnr_from_map", "train_anopred"]
