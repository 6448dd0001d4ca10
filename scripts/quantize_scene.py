#!/usr/bin/env python3
"""INT8 post-training quantisation of a scene checkpoint's networks with ``nncf`` (OpenVINO backend).

Streams the checkpoint's own scorer (eager torch) over its clips (``meta["clips"]``; never a held-out or
``dad/`` clip) and keeps the network steps (:class:`~xen_core.experts.scene.scorer.SceneStep`: past flows,
image, disparity, with the eager f32 outputs). The step as the compiled runtimes run it
(:class:`~xen_core.experts.scene.export.SceneStepExport`) is then quantized
(``xen_core.quantize.quantize_openvino``):

* calibration (activation ranges): every ``--every``-th step of the **training** clips (role ``train``);
* ``--accuracy-control`` (the default): ``nncf.quantize_with_accuracy_control`` on the steps of the
  validation clip and every ``--val-every``-th step of the training clips, with the metric the score
  tolerance of ``docs/runtime.md``: per step ``max(|ffp - ffp_f32| / 0.25 dB, |str - str_f32| / (5 % str_f32))``,
  worst step over the set; nncf reverts the most sensitive operations to f32 until that worst step is at most
  ``--max-drop`` (in tolerances: 0.5 = half the tolerance).

Writes the IR next to the checkpoint (``scene.pt`` -> ``scene.int8.xml`` + ``.bin``,
:func:`~xen_core.experts.scene.scorer.int8_path`), with its INT8 and f32 convolutions in rt_info
(``xen_int8_layers``, ``xen_f32_layers``), which ``SceneScorer.from_checkpoint(..., precision="auto")`` runs on
OpenVINO. The gate for shipping it is ``test_shipped_int8_scores_stay_within_tolerance_of_f32`` (a held-out clip).

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/quantize_scene.py                 # the shipped scene.pt
    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/quantize_scene.py --no-accuracy-control --keep-f32 ofp str
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch

from xen_core.checkpoint import resolve_checkpoint
from xen_core.cli import run_script
from xen_core.errors import XenError
from xen_core.experts.scene.losses import neg_psnr, str_loss
from xen_core.experts.scene.export import SceneStepExport, step_inputs
from xen_core.experts.scene.scorer import SceneScorer, int8_path
from xen_core.inputs.video import iter_frames, parse_source

HELD_OUT = ("solidWhiteRight", "driving_highway_640x360_24fps", "night_rural_1080p_30fps")
#: Score tolerance of INT8 against f32 (docs/runtime.md): ffp in dB, str relative.
FFP_DB, STR_REL = 0.25, 0.05


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", default=None, help="scene checkpoint (default: the shipped one)")
    p.add_argument("--every", type=int, default=3, help="keep every k-th training step as calibration input")
    p.add_argument("--max-samples", type=int, default=300, help="at most this many calibration inputs")
    p.add_argument("--keep-f32", nargs="*", default=[], choices=["ofp", "ffp", "str"],
                   help="networks kept in f32 (not quantized)")
    p.add_argument("--accuracy-control", action=argparse.BooleanOptionalAction, default=True,
                   help="nncf.quantize_with_accuracy_control on the validation steps (default on)")
    p.add_argument("--val-every", type=int, default=2, help="every k-th training step joins the validation set")
    p.add_argument("--max-drop", type=float, default=0.5, help="worst validation step, in tolerances")
    p.add_argument("--ranking-subset", type=int, default=40, help="validation steps nncf ranks operations on")
    p.add_argument("--preset", choices=["performance", "mixed"], default=None)
    p.add_argument("--out", default=None, help="IR path (default: next to the checkpoint)")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    ckpt = resolve_checkpoint(args.checkpoint, "scene")
    clips = dict(ckpt.meta.get("clips") or {})
    if not any(v.get("role") == "train" for v in clips.values()):
        raise XenError(f"{ckpt.path}: no training clips in meta['clips']")
    bad = [k for k in clips if k in HELD_OUT or "dad" in Path(str(clips[k]["source"])).parts]
    if bad:
        raise XenError(f"{ckpt.path}: held-out / DAD clip(s) among the checkpoint's clips: {','.join(bad)}")
    scorer = SceneScorer.from_loaded(ckpt, runtime="torch")
    eager, steps = scorer.runtime, []

    class Recorder:
        name, threads = "torch", eager.threads

        def run(self, inputs):
            out = eager.run(inputs)
            steps.append(([np.array(x, np.float32, copy=True) for x in inputs], [np.array(o, copy=True) for o in out]))
            return out

    scorer.runtime = Recorder()
    t0 = time.time()
    calibration, validation = [], []
    for name, info in clips.items():
        role = info.get("role")
        if role not in ("train", "validation"):
            continue
        src = parse_source(str(info["source"]))
        if not Path(src.path).exists():
            raise XenError(f"clip {name}: {src.path} not found (run from the repository root)")
        scorer.reset()
        steps.clear()
        for fr in iter_frames(src, model_rate_hz=scorer.model_rate_hz):
            scorer.update(fr)
        if role == "train":
            calibration += [x for x, _ in steps[:: args.every]]
        if role == "validation" or args.val_every > 0:
            every = 1 if role == "validation" else args.val_every
            for i in range(0, len(steps), every):
                (x, (fhat, rec, pred)) = steps[i]
                nxt = steps[i + 1][0][1] if i + 1 < len(steps) else None  # I_{t+1}: the next step's image
                s = torch.cat([torch.from_numpy(fhat), torch.from_numpy(x[2])], dim=1)
                ref_str = float(str_loss(torch.from_numpy(rec), s, scorer.lambda_d, scorer.lambda_tv,
                                         reduction=scorer.str_reduction).reshape(-1)[0])
                ref_ffp = None if nxt is None else _ffp(pred, nxt)
                validation.append((x, (x[2], nxt, ref_str, ref_ffp)))
    calibration = calibration[: args.max_samples]

    def metric(outs: list[np.ndarray], target) -> float:
        """Minus the step's score error in tolerances (0: equal to f32; -1: at the tolerance)."""
        fhat, rec, pred = outs
        disp, nxt, ref_str, ref_ffp = target
        s = torch.cat([torch.from_numpy(fhat), torch.from_numpy(disp)], dim=1)
        st = float(str_loss(torch.from_numpy(np.asarray(rec)), s, scorer.lambda_d, scorer.lambda_tv,
                            reduction=scorer.str_reduction).reshape(-1)[0])
        err = abs(st - ref_str) / (STR_REL * abs(ref_str))
        if ref_ffp is not None:
            err = max(err, abs(_ffp(pred, nxt) - ref_ffp) / FFP_DB)
        return -err

    from xen_core.quantize import quantize_openvino

    out = Path(args.out) if args.out else int8_path(ckpt.path)
    ac = args.accuracy_control
    quantize_openvino(SceneStepExport(scorer.nets), step_inputs(scorer.nets, scorer.size), calibration, out,
                      extra_key=f"scene|{scorer.nets.profile.name}",
                      ignored_patterns=[f".*/{n}/.*" for n in args.keep_f32],
                      validation=validation if ac else (), metric=metric if ac else None, max_drop=args.max_drop,
                      preset=args.preset, ranking_subset_size=args.ranking_subset)
    import openvino as ov
    from xen_core.quantize import F32_LAYERS_KEY, INT8_LAYERS_KEY

    m = ov.Core().read_model(str(out))
    n8 = len(str(m.get_rt_info(INT8_LAYERS_KEY).astype(str)).split(",")) if m.has_rt_info(INT8_LAYERS_KEY) else 0
    f32 = str(m.get_rt_info(F32_LAYERS_KEY).astype(str)) if m.has_rt_info(F32_LAYERS_KEY) else ""
    print(f"wrote {out} (+ .bin): {n8} INT8 convolutions; f32: {f32 or 'none'}; {len(calibration)} calibration steps, "
          f"{len(validation) if ac else 0} validation steps (accuracy control {'on, max drop ' + str(args.max_drop) if ac else 'off'}), "
          f"{time.time() - t0:.0f} s")
    return 0


def _ffp(pred: np.ndarray, target: np.ndarray) -> float:
    """s_ffp (eq. s_ffp) of a prediction and the next image, both (1, 3, H, W) in [-1, 1]."""
    return float(neg_psnr((torch.from_numpy(np.asarray(pred)) + 1) / 2, (torch.from_numpy(target) + 1) / 2)[0])


if __name__ == "__main__":
    run_script(main)
