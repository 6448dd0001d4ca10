r"""Streaming FOL-Ensemble scorer: the mean of :math:`\frac12 (E_t / \kappa_E + M_t / \kappa_M)`."""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from xen_core.baselines.anopred.model import UNet
from xen_core.baselines.anopred.scorer import AnoPredScorer
from xen_core.baselines.scorer import BaselineScorer, load_weights
from xen_core.baselines.fol.model import model_from_config
from xen_core.baselines.fol.scorer import FOLScorer
from xen_core.baselines.fol_ensemble.model import SIGMA_SCALE, FOLEnsembleConfig, fuse_maps, object_map
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.scores.calibration import Calibration


class FOLEnsembleScorer(BaselineScorer):
    """FOL-Ensemble: mean of :math:`\\frac12(E_t/\\kappa_E + M_t/\\kappa_M)` (see :mod:`~xen_core.baselines.fol_ensemble.model`).

    Ready from the 5th frame after :meth:`reset` (AnoPred's four past frames).
    """

    column = "fol_ensemble"
    inputs = ("image", "box", "flow")

    def __init__(self, anopred: AnoPredScorer, fol: FOLScorer, kappa_err: float, kappa_obj: float,
                 sigma_scale: float = SIGMA_SCALE, calibration: Calibration | None = None,
                 meta: dict | None = None) -> None:
        if not (kappa_err > 0 and kappa_obj > 0):
            raise XenError(f"fol_ensemble scales must be > 0, got {kappa_err}, {kappa_obj}")
        self.anopred, self.fol = anopred, fol
        self.kappa_err, self.kappa_obj, self.sigma_scale = float(kappa_err), float(kappa_obj), float(sigma_scale)
        self._init_common(calibration, meta)
        self.reset()

    @classmethod
    def from_parts(cls, config: Mapping, state: Mapping, calibration: Calibration | None = None,
                   meta: dict | None = None, where: str = "checkpoint") -> "FOLEnsembleScorer":
        """The scorer of a config (:class:`FOLEnsembleConfig` as a dict) and the bundled ``anopred.*``/``fol.*`` state."""
        try:
            cfg = FOLEnsembleConfig.from_dict(config)
            sub = {p: {k[len(p) + 1:]: v for k, v in state.items() if k.startswith(p + ".")} for p in ("anopred", "fol")}
        except (KeyError, TypeError, AttributeError) as e:
            raise XenError(f"{where}: not a fol_ensemble config ({type(e).__name__}: {e})") from None
        unet = load_weights(UNet(cfg.anopred), sub["anopred"], "anopred", where)
        fol = model_from_config(cfg.fol, sub["fol"], where)
        return cls(AnoPredScorer(unet), FOLScorer(fol), float(cfg.kappa_err), float(cfg.kappa_obj),
                   float(cfg.sigma_scale), calibration, meta)

    @classmethod
    def from_checkpoint_obj(cls, ck: Checkpoint) -> "FOLEnsembleScorer":
        """Rebuild both parts from the checkpoint."""
        return cls.from_parts(ck.config, ck.state_dict, ck.calibration, ck.meta, str(ck.path or "checkpoint"))

    def reset(self) -> None:
        """Start a new clip (both parts)."""
        self.anopred.reset()
        self.fol.reset()
        self.last_map: np.ndarray | None = None

    def score(self, rgb: np.ndarray, boxes: Mapping[int, Sequence[float]] | None = None,
               flow: np.ndarray | None = None) -> float | None:
        """Update AnoPred and FOL with frame t and return the fused map's mean (None until AnoPred scores)."""
        ok = self._check(rgb)
        a = self.anopred.score(rgb) if ok else None
        self.fol.score(rgb if ok else None, boxes, flow)
        if a is None:
            return None
        err = self.anopred.last_error_map
        obj = object_map(self.fol.last_objects, err.shape, self.sigma_scale)
        self.last_map = fuse_maps(err, obj, self.kappa_err, self.kappa_obj)
        return float(self.last_map.mean())
