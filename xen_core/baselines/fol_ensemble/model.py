r"""FOL-Ensemble baseline (Yao et al. 2022, DoTA): FOL's object scores and AnoPred's error map, fused per pixel.

Per frame :math:`t` (paper Sec. 6.1):

1. AnoPred predicts :math:`\hat I_t`; its error map is :math:`E_t(x, y) = \frac13\sum_c (\hat I_t - I_t)^2`
   on [0, 1] images at AnoPred's resolution (H, W);
2. every object :math:`i` that FOL scores at :math:`t` (at least two predictions for :math:`t`) has its
   unscaled STD term :math:`s^i_t` of eq. (fol-anomaly-score); the pseudo anomaly map puts a Gaussian
   at the box centre, :math:`M_t(x, y) = \max_i s^i_t \exp(-\frac12[(x - c^x_i)^2/\sigma_{x,i}^2 +
   (y - c^y_i)^2/\sigma_{y,i}^2])` with :math:`\sigma = ` ``sigma_scale`` :math:`\times` the box size
   (0.25: the box spans :math:`\pm 2\sigma`), in map pixels;
3. fused map :math:`F_t = \frac12 (E_t / \kappa_E + M_t / \kappa_M)`, score :math:`s_t = \mathrm{mean}_{x,y} F_t`.

Choices where the description is silent (named in ``docs/baselines.md``): the Gaussian width;
overlapping objects combine by their maximum (not a sum, so a crowd is not an anomaly by itself);
the box is the observed :math:`X_t` when the object is present, else the mean of its predictions for
:math:`t` (a lost object still scored by FOL). The two maps live on different scales, and the original
min-max normalises each per video, which the realistic protocol forbids (it is not causal). We divide
each by a fixed scale measured on the normal training clips: :math:`\kappa_E` the mean frame MSE of
AnoPred, :math:`\kappa_M` the mean object term :math:`s^i` of FOL; so both maps are ~1 where normal.

The ensemble has no network of its own (this module holds its maps and its config): ``xen train
fol-ensemble`` (:mod:`xen_core.baselines.fol_ensemble.train`) bundles a trained AnoPred and a trained FOL
checkpoint, measures the two scales and calibrates its score on the training clips.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.anopred.model import AnoPredConfig
from xen_core.baselines.anopred.model import describe_profile as anopred_profile
from xen_core.baselines.fol.model import describe_profile as fol_profile
from xen_core.config import ModelConfig

#: Table 7.
PAPER_PARAMS = 12.9e6
PAPER_FLOPS = 42.2e9
SIGMA_SCALE = 0.25


@dataclass
class FOLEnsembleConfig(ModelConfig):
    """What a ``fol_ensemble`` checkpoint's config holds.

    Attributes:
        anopred: The bundled AnoPred's config.
        fol: The bundled FOL's config (a behavior-model config dict, see :func:`~xen_core.baselines.fol.model.fol_config`).
        kappa_err: :math:`\\kappa_E`, AnoPred's mean frame MSE on the normal clips.
        kappa_obj: :math:`\\kappa_M`, FOL's mean positive object term on the normal clips.
        sigma_scale: Gaussian sigma as a fraction of the box size.
        model_rate_hz: Model rate.
    """

    anopred: AnoPredConfig
    fol: dict[str, Any]
    kappa_err: float
    kappa_obj: float
    sigma_scale: float = SIGMA_SCALE
    model_rate_hz: float = MODEL_RATE_HZ


def object_map(objects: Sequence[tuple[np.ndarray, float]], size: tuple[int, int],
               sigma_scale: float = SIGMA_SCALE) -> np.ndarray:
    """The pseudo anomaly map :math:`M_t` (H, W) of ``objects`` = [(box [cx, cy, w, h] normalised, score)].

    Each object is a separable Gaussian of amplitude ``score`` at the box centre with
    :math:`\\sigma_x = ` ``sigma_scale`` :math:`\\cdot w \\cdot W`, :math:`\\sigma_y = ` ``sigma_scale``
    :math:`\\cdot h \\cdot H` (at least half a pixel); objects combine by the maximum.
    """
    h, w = size
    out = np.zeros((h, w), np.float64)
    if not objects:
        return out
    xs = np.arange(w) + 0.5
    ys = np.arange(h) + 0.5
    for box, s in objects:
        cx, cy, bw, bh = (float(v) for v in box)
        sx = max(0.5, sigma_scale * bw * w)
        sy = max(0.5, sigma_scale * bh * h)
        gx = np.exp(-0.5 * ((xs - cx * w) / sx) ** 2)
        gy = np.exp(-0.5 * ((ys - cy * h) / sy) ** 2)
        np.maximum(out, float(s) * np.outer(gy, gx), out=out)
    return out


def fuse_maps(err: np.ndarray, obj: np.ndarray, kappa_err: float, kappa_obj: float) -> np.ndarray:
    """:math:`F = \\frac12(E/\\kappa_E + M/\\kappa_M)`."""
    return 0.5 * (err / kappa_err + obj / kappa_obj)


def describe_profile(profile: str) -> dict:
    """AnoPred + FOL of the same profile: params add up; flops are AnoPred's per frame + FOL's per object."""
    a, f = anopred_profile(profile), fol_profile(profile)
    return {"model": "fol_ensemble", "profile": profile, "params": a["params"] + f["params"],
            "flops": a["flops"] + f["flops"], "paper_params": PAPER_PARAMS, "paper_flops": PAPER_FLOPS,
            "note": ("AnoPred + FOL (box+flow); flops = AnoPred's MACs per frame + FOL's per object and step "
                     "(one object); the Gaussian map and the averaging are not counted.")}
