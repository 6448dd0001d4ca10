#!/usr/bin/env python3
"""INT8 post-training quantisation of a scene checkpoint's networks with ``nncf`` (OpenVINO backend).

Streams the checkpoint's own scorer (eager torch) over its training clips (``meta["clips"]`` with role
``train``; never a validation, held-out or ``dad/`` clip), keeps the inputs of every ``--every``-th network
step (:class:`~xen_core.experts.scene.scorer.SceneStep`: past flows, image, disparity), and quantizes the
step on them (``xen_core.runtime.quantize_openvino``). Writes the IR next to the checkpoint
(``scene.pt`` -> ``scene.int8.xml`` + ``.bin``, :func:`~xen_core.experts.scene.scorer.int8_path`), which
``SceneScorer.from_checkpoint(..., precision="auto")`` then runs on OpenVINO.

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/quantize_scene.py                 # the shipped scene.pt
    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/quantize_scene.py --checkpoint run.pt --every 4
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
from xen_core.experts.scene.scorer import SceneScorer, SceneStep, int8_path, step_inputs
from xen_core.inputs.video import iter_frames, parse_source

HELD_OUT = ("solidWhiteRight", "driving_highway_640x360_24fps", "night_rural_1080p_30fps")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", default=None, help="scene checkpoint (default: the shipped one)")
    p.add_argument("--every", type=int, default=3, help="keep every k-th network step as calibration input")
    p.add_argument("--max-samples", type=int, default=300, help="at most this many calibration inputs")
    p.add_argument("--keep-f32", nargs="*", default=[], choices=["ofp", "ffp", "str"],
                   help="networks kept in f32 (not quantized)")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    ckpt = resolve_checkpoint(args.checkpoint, "scene")
    clips = {k: v for k, v in (ckpt.meta.get("clips") or {}).items() if v.get("role") == "train"}
    if not clips:
        raise XenError(f"{ckpt.path}: no training clips in meta['clips']")
    bad = [k for k in clips if k in HELD_OUT or "dad" in Path(str(clips[k]["source"])).parts]
    if bad:
        raise XenError(f"{ckpt.path}: held-out / DAD clip(s) among the training clips: {','.join(bad)}")
    scorer = SceneScorer.from_loaded(ckpt, runtime="torch")
    eager, kept, step = scorer.runtime, [], [0]

    class Recorder:
        name, threads = "torch", eager.threads

        def run(self, inputs):
            if step[0] % args.every == 0 and len(kept) < args.max_samples:
                kept.append([np.array(x, np.float32, copy=True) for x in inputs])
            step[0] += 1
            return eager.run(inputs)

    scorer.runtime = Recorder()
    t0 = time.time()
    for name, info in clips.items():
        src = parse_source(str(info["source"]))
        if not Path(src.path).exists():
            raise XenError(f"training clip {name}: {src.path} not found (run from the repository root)")
        scorer.reset()
        for fr in iter_frames(src, rate=scorer.rate):
            scorer.update(fr)
    from xen_core.runtime import quantize_openvino

    out = int8_path(ckpt.path)
    quantize_openvino(SceneStep(scorer.nets), step_inputs(scorer.nets, scorer.size), kept, out,
                      extra_key=f"scene|{scorer.nets.profile.name}",
                      ignored_patterns=[f".*/{n}/.*" for n in args.keep_f32])
    print(f"wrote {out} (+ .bin): INT8 (f32: {','.join(args.keep_f32) or 'none'}) from {len(kept)} calibration steps of {len(clips)} training clip(s), "
          f"{time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    run_script(main)
