"""FOL-Ensemble baseline (Yao et al. 2022): ``model`` (maps and config), ``scorer``, ``train`` (bundling)."""
from __future__ import annotations

from xen_core.baselines.fol_ensemble.model import (PAPER_FLOPS, PAPER_PARAMS, SIGMA_SCALE, FOLEnsembleConfig,
                                                   describe_profile, fuse_maps, object_map)
from xen_core.baselines.fol_ensemble.scorer import FOLEnsembleScorer
from xen_core.baselines.fol_ensemble.train import EnsembleScales, build_fol_ensemble, measure_scales

__all__ = ["FOLEnsembleConfig", "FOLEnsembleScorer", "EnsembleScales", "PAPER_PARAMS", "PAPER_FLOPS", "SIGMA_SCALE",
           "build_fol_ensemble", "describe_profile", "fuse_maps", "measure_scales", "object_map"]
