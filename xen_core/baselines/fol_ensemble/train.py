r"""Building FOL-Ensemble: bundle AnoPred + FOL, measure :math:`\kappa_E, \kappa_M` and calibrate (no training)."""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Mapping

import numpy as np
from tqdm import tqdm

from xen_core.experts import DEFAULT_SUPPORT

from xen_core import MODEL_RATE_HZ
from xen_core.baselines.anopred.scorer import AnoPredScorer
from xen_core.baselines.scorer import score_source
from xen_core.baselines.fol.scorer import FOLScorer
from xen_core.baselines.fol_ensemble.model import SIGMA_SCALE, FOLEnsembleConfig
from xen_core.baselines.fol_ensemble.scorer import FOLEnsembleScorer
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError
from xen_core.inputs.video import iter_frames
from xen_core.scores.calibration import calibrate_clips


@dataclass
class EnsembleScales:
    """:math:`\\kappa_E` and :math:`\\kappa_M` measured on normal clips."""

    kappa_err: float
    kappa_obj: float
    n_frames: int
    n_objects: int


def measure_scales(anopred_scorer: AnoPredScorer, fol_scorer: FOLScorer, sources: Mapping[str, object],
                   tracks: Mapping[str, Mapping[int, Mapping[int, np.ndarray]] | None],
                   model_rate_hz: float = MODEL_RATE_HZ, progress: bool = False) -> EnsembleScales:
    """Stream the clips through AnoPred and FOL and average the frame MSE and the positive object terms."""
    errs, objs = [], []
    for name, src in tqdm(sources.items(), desc="ensemble scales", unit="clip", disable=not progress):
        anopred_scorer.reset()
        fol_scorer.reset()
        boxes = tracks.get(name) or {}
        for fr in iter_frames(src, model_rate_hz=model_rate_hz):
            a = anopred_scorer.score(fr.image)
            fol_scorer.score(fr.image, boxes.get(fr.index, {}))
            if a is not None:
                errs.append(float(anopred_scorer.last_error_map.mean()))
            objs += [s for _, s in fol_scorer.last_objects]
    if not errs:
        raise XenError("no frame was scored by AnoPred (clips shorter than 5 frames at the model rate?)")
    pos = [s for s in objs if s > 0]
    if not pos:
        raise XenError("FOL scored no object on the training clips: cannot measure the object-map scale")
    return EnsembleScales(float(np.mean(errs)), float(np.mean(pos)), len(errs), len(pos))


def build_fol_ensemble(anopred_ck: Checkpoint, fol_ck: Checkpoint, sources: Mapping[str, object],
                       tracks: Mapping[str, Mapping | None], model_rate_hz: float = MODEL_RATE_HZ,
                       sigma_scale: float = SIGMA_SCALE, progress: bool = True, meta: dict | None = None) -> Checkpoint:
    """Bundle AnoPred + FOL checkpoints, measure :math:`\\kappa_E, \\kappa_M` and calibrate ``fol_ensemble``.

    Args:
        anopred_ck, fol_ck: Trained checkpoints (``expert`` ``anopred`` / ``fol``).
        sources: ``{clip: video.Source}`` normal clips.
        tracks: ``{clip: TrackClip.boxes}`` (None for a clip without tracks).
        model_rate_hz: Model rate.
        sigma_scale: Gaussian sigma as a fraction of the box size.
        progress: tqdm bars.
        meta: Extra checkpoint meta (command, data, licence).
    """
    if anopred_ck.expert != "anopred" or fol_ck.expert != "fol":
        raise XenError(f"fol-ensemble needs an anopred and a fol checkpoint, got {anopred_ck.expert!r} and "
                       f"{fol_ck.expert!r}")
    if not sigma_scale > 0:
        raise XenError(f"sigma scale must be > 0, got {sigma_scale}")
    t0 = time.time()
    ap = AnoPredScorer.from_checkpoint_obj(anopred_ck)
    fol = FOLScorer.from_checkpoint_obj(fol_ck)
    scales = measure_scales(ap, fol, sources, tracks, model_rate_hz, progress)
    config = FOLEnsembleConfig(ap.config, dict(fol_ck.config), scales.kappa_err, scales.kappa_obj,
                               float(sigma_scale), model_rate_hz).to_dict()
    state = {**{f"anopred.{k}": v for k, v in anopred_ck.state_dict.items()},
             **{f"fol.{k}": v for k, v in fol_ck.state_dict.items()}}
    scorer = FOLEnsembleScorer.from_parts(config, state)
    clips = {c: score_source(scorer, src, tracks.get(c), model_rate_hz, progress=progress)
             for c, src in sources.items()}
    cal = calibrate_clips(clips, support=DEFAULT_SUPPORT, model_rate_hz=model_rate_hz, columns=["fol_ensemble"])
    m = {"anopred_checkpoint": str(anopred_ck.path) if anopred_ck.path else None,
         "fol_checkpoint": str(fol_ck.path) if fol_ck.path else None,
         "anopred_meta": anopred_ck.meta, "fol_meta": fol_ck.meta,
         "scales": {"kappa_err": scales.kappa_err, "kappa_obj": scales.kappa_obj, "frames": scales.n_frames,
                    "objects": scales.n_objects},
         "calibration_clips": sorted(clips), "build_seconds": time.time() - t0, **(meta or {})}
    return Checkpoint("fol_ensemble", config, state, cal, m)
