"""FOL baseline (Yao et al. 2019): ``model`` (the behavior network, unscaled score), ``scorer``, ``train``."""
from __future__ import annotations

from xen_core.baselines.frames import restrict_tracks
from xen_core.baselines.fol.model import (PAPER_FLOPS, PAPER_PARAMS, PROFILES, describe_profile, fol_config,
                                          model_from_config)
from xen_core.baselines.fol.scorer import FOLScorer
from xen_core.baselines.fol.train import train_fol, zero_motion_mse

__all__ = ["FOLScorer", "PROFILES", "PAPER_PARAMS", "PAPER_FLOPS", "describe_profile", "fol_config",
           "model_from_config", "restrict_tracks", "train_fol", "zero_motion_mse"]
