"""Conv-AE baseline (Hasan et al. 2016): ``model`` (pure torch), ``scorer`` (streaming), ``train``."""
from __future__ import annotations

from xen_core.baselines.conv_ae.model import (PAPER_FLOPS, PAPER_PARAMS, PROFILES, ConvAE, ConvAEConfig,
                                              conv_ae_loss, describe_profile, frame_scores, get_profile)
from xen_core.baselines.conv_ae.scorer import ConvAEScorer
from xen_core.baselines.conv_ae.train import TASK, train_conv_ae

__all__ = ["ConvAE", "ConvAEConfig", "ConvAEScorer", "PROFILES", "PAPER_PARAMS", "PAPER_FLOPS", "TASK",
           "conv_ae_loss", "describe_profile", "frame_scores", "get_profile", "train_conv_ae"]
