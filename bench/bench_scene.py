"""Per-frame latency of the scene expert on this CPU: flow, disparity, OFP, FFP, STR and the whole update.

One run per profile, batch 1 at 256x256, after a warm-up; prints p50/p99 in ms
per frame. The frames are real dashcam frames from ``../shared/data`` when
present (DIS time depends on the content), else a generated moving texture.

    python bench/bench_scene.py                     # all profiles, 2 threads
    python bench/bench_scene.py --profiles edge --frames 200 --threads 1
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import cv2
import numpy as np
import torch

from xen_core.inputs.frame import Frame
from xen_core.inputs.depth import ExpansionDisparity
from xen_core.inputs.flow import DISFlow, resize_flow
from xen_core.experts.scene.model import PROFILES, SCENE_SIZE, SceneNets, complexity
from xen_core.experts.scene.scorer import SceneScorer, flow_tensor, image_tensor
from xen_core.experts.scene.train import scene_config

REPO = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))


def load_frames(n: int) -> tuple[list[np.ndarray], str]:
    clip = DATA / "dad" / "000478"
    if clip.is_dir():
        files = sorted(clip.glob("*.jpg"))
        frames = [cv2.cvtColor(cv2.imread(str(p)), cv2.COLOR_BGR2RGB) for p in files[::2]]
        frames = (frames * (n // len(frames) + 2))[: n + 1]
        return frames, "dad/000478 (640x360, every 2nd frame = 10 Hz)"
    rng = np.random.default_rng(0)
    base = (cv2.GaussianBlur(rng.random((720, 1280)).astype(np.float32), (0, 0), 3) * 255).astype(np.uint8)
    frames = [cv2.cvtColor(base[k: k + 360, 2 * k: 2 * k + 640], cv2.COLOR_GRAY2RGB) for k in range(n + 1)]
    return frames, "generated texture (640x360)"


def timed(fn, n: int, warmup: int = 3) -> np.ndarray:
    for _ in range(warmup):
        fn(0)
    out = []
    for i in range(n):
        t = time.perf_counter()
        fn(i)
        out.append((time.perf_counter() - t) * 1000)
    return np.array(out)


def bench_profile(name: str, frames: list[np.ndarray], n: int) -> list[tuple[str, np.ndarray]]:
    prof = PROFILES[name]
    torch.manual_seed(0)
    nets = SceneNets(prof, residual=True).eval()
    dis = DISFlow(prof.flow_preset)
    depth = ExpansionDisparity()
    flows = [resize_flow(dis.compute(frames[i], frames[i + 1]), SCENE_SIZE) for i in range(4)]
    past = flow_tensor(np.stack(flows[:3]))
    img = image_tensor(cv2.resize(frames[0], SCENE_SIZE[::-1], interpolation=cv2.INTER_AREA))
    rows = []
    rows.append((f"flow (DIS {prof.flow_preset} 384x672 + resize)",
                 timed(lambda i: resize_flow(dis.compute(frames[i], frames[i + 1]), SCENE_SIZE), n)))
    rows.append(("disparity (expansion)", timed(lambda i: depth.compute(None, flows[i % 4], SCENE_SIZE), n)))
    with torch.inference_mode():
        fhat = nets.ofp(past)
        s = torch.cat([fhat, torch.zeros(1, 1, *SCENE_SIZE)], 1)
        rows.append(("OFP", timed(lambda i: nets.ofp(past), n)))
        rows.append(("FFP", timed(lambda i: nets.ffp(img, fhat), n)))
        rows.append(("STR", timed(lambda i: nets.str(s), n)))
    scorer = SceneScorer(nets, scene_config(prof, dis, depth), None, dis, depth)
    for f in frames[:5]:
        scorer.update(Frame(0.0, f))
    rows.append(("SceneScorer.update (all)", timed(lambda i: scorer.update(Frame(0.0, frames[i])), n, warmup=0)))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profiles", nargs="+", default=["edge", "mid", "paper"], choices=list(PROFILES))
    ap.add_argument("--frames", type=int, default=100, help="timed frames per stage (edge, mid)")
    ap.add_argument("--paper-frames", type=int, default=20, help="timed frames per stage (paper: ~1 s each)")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    cv2.setNumThreads(args.threads)
    torch.set_flush_denormal(True)
    frames, what = load_frames(max(args.frames, args.paper_frames))
    print(f"scene expert latency, batch 1 at {SCENE_SIZE[0]}x{SCENE_SIZE[1]}, torch {torch.__version__}, "
          f"{args.threads} thread(s), {os.cpu_count()} CPU(s), frames: {what}")
    print(f"{'profile':8} {'stage':40} {'n':>4} {'p50 ms':>8} {'p99 ms':>8}")
    for name in args.profiles:
        n = args.paper_frames if name == "paper" else args.frames
        c = complexity(PROFILES[name])["scene"]
        for stage, t in bench_profile(name, frames, n):
            print(f"{name:8} {stage:40} {len(t):4d} {np.percentile(t, 50):8.1f} {np.percentile(t, 99):8.1f}")
        print(f"{name:8} {'(params %.3fM, MACs %.2fG, Table 7 conv.)' % (c['params'] / 1e6, c['macs'] / 1e9):40}")


if __name__ == "__main__":
    main()
