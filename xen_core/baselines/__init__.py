"""The paper's baselines (Sec. 6.1, Table 2) in the toolkit: Conv-AE, AnoPred, FOL and FOL-Ensemble.

One sub-package each (``conv_ae/``, ``anopred/``, ``fol/``, ``fol_ensemble/``: ``model.py``,
``scorer.py``, ``train.py``); the shared pieces are :mod:`~xen_core.baselines.frames` (input helpers),
:mod:`~xen_core.baselines.scorer` (the scorer bases, scoring a clip), :mod:`~xen_core.baselines.profile`
(Table 7 rows) and :mod:`~xen_core.baselines.image_training` (image training). Imports flow one way:
``fol_ensemble`` -> ``anopred``, ``fol``; ``fol`` -> ``experts.behavior``; all -> the shared pieces. Each is a
streaming scorer (``reset()`` / ``update(frame) -> {column: score or None}``) with a checkpoint of its own
and a calibration of its column (:data:`xen_core.experts.BASELINE_COLUMNS`), so that ``xen evaluate`` can score them
beside Xen with the same data pipeline and the realistic protocol. See ``docs/baselines.md`` for what
each is and where it departs from the original.
"""
from __future__ import annotations

from xen_core.baselines import anopred, conv_ae, fol, fol_ensemble
from xen_core.baselines.anopred import AnoPredConfig, AnoPredScorer, UNet
from xen_core.baselines.conv_ae import ConvAE, ConvAEConfig, ConvAEScorer
from xen_core.baselines.fol import FOLScorer
from xen_core.baselines.fol_ensemble import FOLEnsembleScorer
from xen_core.baselines.scorer import score_source

__all__ = ["ConvAEScorer", "AnoPredScorer", "FOLScorer", "FOLEnsembleScorer", "score_source",
           "ConvAE", "ConvAEConfig", "UNet", "AnoPredConfig", "describe"]


def describe() -> list[dict]:
    """Parameters and MACs of each baseline in its ``paper`` and ``edge`` profiles, next to Table 7.

    The paper's "FLOPs" are multiply-accumulates; for the image models with ConvTranspose2d counted
    per output position (:func:`xen_core.baselines.profile.profile_row`), which reproduces Table 7.
    """
    rows = []
    for profile in ("paper", "edge"):
        for mod in (conv_ae, anopred, fol, fol_ensemble):
            rows.append(mod.describe_profile(profile))
    return rows
