"""DIS preset and working size of the scene expert's flow: speed against flow accuracy, in one run.

For each (preset, working size) the flow :math:`f_t` (``I_t -> I_{t+1}``, 10 Hz) is timed on real
normal-driving frames (prepare = resize + grey of the new frame, then DIS ``calc``, then the resize to
the 256x256 scene grid with the values scaled, endnote 1) and scored by two accuracy measures:

* **EPE** against the slowest, most accurate setting (DIS ``medium`` at 384x672, the paper's working
  size), in pixels of the 256x256 scene grid;
* **warp PSNR**: :math:`I_t` backward-warped by the flow (the FFP's base prediction under D-residual,
  ``xen_core.experts.scene.model.backward_warp``) against :math:`I_{t+1}`, at 256x256 on [0, 1], next to
  the PSNR of copying :math:`I_t` (what a flow that helps the FFP has to beat).

Clips: the scene expert's training clips (never a held-out clip). Writes
``bench/results/flow-<time>.json`` and ``.md`` with the load average.

    python bench/bench_flow.py --frames 40
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import cv2
import numpy as np
import torch

from xen_core.experts.scene.model import backward_warp
from xen_core.inputs.flow import DISFlow, resize_flow

REPO = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))
CLIPS = ("normal_driving/road_highway_640x360_30fps.mp4", "normal_driving/udacity_extra/test_small1_1280x720_25fps.mp4")
SCENE = (256, 256)
SETTINGS = [("medium", (384, 672)), ("fast", (384, 672)), ("ultrafast", (384, 672)), ("fast", (256, 448)),
            ("ultrafast", (256, 448)), ("fast", (256, 256)), ("ultrafast", (256, 256)), ("ultrafast", (192, 336))]


def frames_of(n: int) -> list[tuple[str, list[np.ndarray]]]:
    from xen_core.inputs.video import iter_frames

    out = []
    for c in CLIPS:
        fr = [f.image for f in iter_frames(DATA / c, model_rate_hz=10.0)][: n + 1]
        out.append((c, fr))
    return out


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    return float(-10 * np.log10(max(np.mean((a - b) ** 2), 1e-10)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=40, help="frame pairs per clip")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default=str(REPO / "bench" / "results"))
    args = ap.parse_args()
    cv2.setNumThreads(args.threads)
    torch.set_num_threads(args.threads)
    load0 = os.getloadavg()
    clips = frames_of(args.frames)
    rows, ref = [], {}
    for preset, size in SETTINGS:
        dis = DISFlow(preset, size)
        ms, epe, wp, cp = [], [], [], []
        for name, fr in clips:
            prev = dis.prepare(fr[0])
            for i in range(1, len(fr)):
                t = time.perf_counter()
                cur = dis.prepare(fr[i])
                f = resize_flow(dis.between(prev, cur), SCENE)
                ms.append((time.perf_counter() - t) * 1000)
                prev = cur
                key = (name, i)
                if (preset, size) == SETTINGS[0]:
                    ref[key] = f
                epe.append(float(np.mean(np.linalg.norm(f - ref[key], axis=-1))))
                a = cv2.resize(fr[i - 1], SCENE[::-1], interpolation=cv2.INTER_AREA).astype(np.float32) / 255
                b = cv2.resize(fr[i], SCENE[::-1], interpolation=cv2.INTER_AREA).astype(np.float32) / 255
                w = backward_warp(torch.from_numpy(a).permute(2, 0, 1)[None],
                                  torch.from_numpy(f).permute(2, 0, 1)[None])[0].permute(1, 2, 0).numpy()
                wp.append(psnr(w, b))
                cp.append(psnr(a, b))
        rows.append({"preset": preset, "size": list(size), "p50_ms": float(np.percentile(ms, 50)),
                     "p90_ms": float(np.percentile(ms, 90)), "epe_px": float(np.mean(epe)),
                     "warp_psnr_db": float(np.mean(wp)), "copy_psnr_db": float(np.mean(cp)), "n": len(ms)})
        print(rows[-1], flush=True)
    load1 = os.getloadavg()
    stamp = time.strftime("%Y%m%d-%H%M%S", time.gmtime())
    head = (f"DIS flow settings, {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}: {platform.processor() or platform.machine()}, "
            f"{os.cpu_count()} CPU(s), {args.threads} thread(s), load average before {load0[0]:.2f} {load0[1]:.2f} "
            f"{load0[2]:.2f}, after {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}; clips {', '.join(CLIPS)} at 10 Hz, "
            f"{args.frames} pairs each; opencv {cv2.__version__}.")
    md = [head, "", "| preset | working size | p50 ms (prepare + DIS + resize) | p90 ms | EPE vs medium 384x672 (px, 256 grid) "
          "| warp PSNR dB | copy PSNR dB |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['preset']} | {r['size'][0]}x{r['size'][1]} | {r['p50_ms']:.1f} | {r['p90_ms']:.1f} | "
                  f"{r['epe_px']:.3f} | {r['warp_psnr_db']:.2f} | {r['copy_psnr_db']:.2f} |")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"flow-{stamp}.md").write_text("\n".join(md) + "\n")
    (out / f"flow-{stamp}.json").write_text(json.dumps({"header": head, "load_before": load0, "load_after": load1,
                                                        "rows": rows}, indent=1))
    print("\n".join(md))


if __name__ == "__main__":
    main()
