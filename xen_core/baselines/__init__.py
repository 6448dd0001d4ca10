"""The paper's baselines (Sec. 6.1, Table 2) in the toolkit: Conv-AE, AnoPred, FOL and FOL-Ensemble.

Each is a streaming scorer (``reset()`` / ``update(rgb, boxes=None, flow=None)``) with a checkpoint of
its own and a calibration of its column (:data:`xen_core.BASELINES`), so that ``xen evaluate`` can
score them beside Xen with the same data pipeline and the realistic protocol. See
``docs/baselines.md`` for what each is and where it departs from the original.
"""
from __future__ import annotations

from xen_core.baselines.anopred import AnoPredConfig, UNet
from xen_core.baselines.conv_ae import ConvAE, ConvAEConfig
from xen_core.baselines.scorers import (SCORERS, AnoPredScorer, ConvAEScorer, FOLEnsembleScorer, FOLScorer,
                                        score_source)

__all__ = ["SCORERS", "ConvAEScorer", "AnoPredScorer", "FOLScorer", "FOLEnsembleScorer", "score_source",
           "ConvAE", "ConvAEConfig", "UNet", "AnoPredConfig", "describe"]


def describe() -> list[dict]:
    """Parameters and MACs of each baseline in its ``paper`` and ``edge`` profiles, next to Table 7.

    The paper's "FLOPs" are multiply-accumulates; for the image models with ConvTranspose2d counted
    per output position (see :mod:`xen_core.baselines.complexity`), which reproduces Table 7.
    """
    from xen_core.baselines import anopred, conv_ae, fol, fol_ensemble

    rows = []
    for profile in ("paper", "edge"):
        rows.append(conv_ae.describe_profile(profile))
        rows.append(anopred.describe_profile(profile))
        rows.append(fol.describe_profile(profile))
        rows.append(fol_ensemble.describe_profile(profile))
    return rows
