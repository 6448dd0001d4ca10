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

The ensemble has no weights of its own: ``xen train fol-ensemble`` bundles a trained AnoPred and a
trained FOL checkpoint, measures the two scales and calibrates its score on the training clips.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.checkpoint import Checkpoint
from xen_core.errors import XenError

#: Table 7.
PAPER_PARAMS = 12.9e6
PAPER_FLOPS = 42.2e9
SIGMA_SCALE = 0.25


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


@dataclass
class EnsembleScales:
    """:math:`\\kappa_E` and :math:`\\kappa_M` measured on normal clips."""

    kappa_err: float
    kappa_obj: float
    n_frames: int
    n_objects: int


def measure_scales(anopred_scorer, fol_scorer, sources: Mapping[str, object],
                   tracks: Mapping[str, Mapping[int, Mapping[int, np.ndarray]] | None],
                   rate_hz: float = MODEL_RATE_HZ, progress: bool = False) -> EnsembleScales:
    """Stream the clips through AnoPred and FOL and average the frame MSE and the object terms."""
    from tqdm import tqdm

    from xen_core.inputs.video import iter_frames

    errs, objs = [], []
    for name, src in tqdm(sources.items(), desc="ensemble scales", unit="clip", disable=not progress):
        anopred_scorer.reset()
        fol_scorer.reset()
        boxes = tracks.get(name) or {}
        for fr in iter_frames(src, rate=rate_hz):
            a = anopred_scorer.update(fr.rgb)
            fol_scorer.update(fr.rgb, boxes.get(fr.number, {}))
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
                       tracks: Mapping[str, Mapping | None], rate_hz: float = MODEL_RATE_HZ,
                       sigma_scale: float = SIGMA_SCALE, progress: bool = True, meta: dict | None = None) -> Checkpoint:
    """Bundle AnoPred + FOL checkpoints, measure :math:`\\kappa_E, \\kappa_M` and calibrate ``fol_ensemble``.

    Args:
        anopred_ck, fol_ck: Trained checkpoints (``expert`` ``anopred`` / ``fol``).
        sources: ``{clip: video.Source}`` normal clips.
        tracks: ``{clip: TrackClip.boxes}`` (None for a clip without tracks).
    """
    from xen_core.baselines.scorers import AnoPredScorer, FOLEnsembleScorer, FOLScorer, score_source
    from xen_core.scores.calibration import calibrate_clips

    if anopred_ck.expert != "anopred" or fol_ck.expert != "fol":
        raise XenError(f"fol-ensemble needs an anopred and a fol checkpoint, got {anopred_ck.expert!r} and "
                       f"{fol_ck.expert!r}")
    if not sigma_scale > 0:
        raise XenError(f"sigma scale must be > 0, got {sigma_scale}")
    t0 = time.time()
    ap = AnoPredScorer.from_checkpoint_obj(anopred_ck)
    fol = FOLScorer.from_checkpoint_obj(fol_ck)
    scales = measure_scales(ap, fol, sources, tracks, rate_hz, progress)
    config = {"anopred": dict(anopred_ck.config), "fol": dict(fol_ck.config), "kappa_err": scales.kappa_err,
              "kappa_obj": scales.kappa_obj, "sigma_scale": float(sigma_scale), "rate_hz": rate_hz}
    state = {**{f"anopred.{k}": v for k, v in anopred_ck.state_dict.items()},
             **{f"fol.{k}": v for k, v in fol_ck.state_dict.items()}}
    scorer = FOLEnsembleScorer.from_parts(config, state)
    clips = {c: score_source(scorer, src, tracks.get(c), rate_hz, progress=progress) for c, src in sources.items()}
    cal = calibrate_clips(clips, fs=rate_hz, experts=["fol_ensemble"])
    m = {"anopred_checkpoint": str(anopred_ck.path) if anopred_ck.path else None,
         "fol_checkpoint": str(fol_ck.path) if fol_ck.path else None,
         "anopred_meta": anopred_ck.meta, "fol_meta": fol_ck.meta,
         "scales": {"kappa_err": scales.kappa_err, "kappa_obj": scales.kappa_obj, "frames": scales.n_frames,
                    "objects": scales.n_objects},
         "calibration_clips": sorted(clips), "build_seconds": time.time() - t0, **(meta or {})}
    return Checkpoint("fol_ensemble", config, state, cal, m)


def describe_profile(profile: str) -> dict:
    """AnoPred + FOL of the same profile: params add up; flops are AnoPred's per frame + FOL's per object."""
    from xen_core.baselines import anopred, fol

    a, f = anopred.describe_profile(profile), fol.describe_profile(profile)
    return {"model": "fol_ensemble", "profile": profile, "params": a["params"] + f["params"],
            "flops": a["flops"] + f["flops"], "paper_params": PAPER_PARAMS, "paper_flops": PAPER_FLOPS,
            "note": ("AnoPred + FOL (box+flow); flops = AnoPred's MACs per frame + FOL's per object and step "
                     "(one object); the Gaussian map and the averaging are not counted.")}
