"""Scene-expert inference runtimes on this CPU: eager torch vs ONNX Runtime vs OpenVINO, in one run.

For each profile, thread count (1, 2) and installed backend of :mod:`xen_core.runtime`:

* the scene networks (OFP + FFP + STR as one :class:`SceneStep`, batch 1 at the scene size);
* the whole ``SceneScorer.update`` on real frames (DIS flow, disparity, networks, losses);

and the input stages of ``update()``, the shipped form (labelled "after") against a slower one (labelled
"before"): flow prepared once per frame instead of twice; divergence by ``cv2.sepFilter2D`` instead of
``scipy.ndimage``.

Backends are timed round-robin (one call of each in turn), so that the load of this shared machine
hits all of them alike: compare the ratios (speed-up vs eager torch, same run), not the absolute ms.
glibc's malloc thresholds are fixed first (``xen_ros.tools.benchmark.fix_malloc_thresholds``; ``--default-malloc``
keeps glibc's dynamic ones): otherwise eager torch pays a page fault per touched page of each fresh activation,
depending on what the process freed before (measured: 15-25 % slower here; ``docs/runtime.md``).
Writes ``bench/results/runtime-<time>.json`` and ``.md``.

    python bench/bench_runtime.py                        # edge profile, 60 frames, 1 and 2 threads
    python bench/bench_runtime.py --profiles edge paper --frames 100
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from collections import deque
from pathlib import Path

import cv2
import numpy as np
import torch

from xen_core.inputs.frame import Frame
from xen_core import quantize as qtm
from xen_core import runtime as rtm
from xen_core.checkpoint import default_checkpoint_path, load_checkpoint
from xen_core.experts.scene.model import PROFILES, SceneNets
from xen_core.experts.scene.export import SceneStepExport, step_check_inputs, step_inputs
from xen_core.experts.scene.scorer import SceneScorer, SceneStep, int8_path
from xen_core.experts.scene.train import scene_config
from xen_core.inputs.depth import EXPANSION_BOUND, ExpansionDisparity, flow_divergence_scipy
from xen_core.inputs.flow import DISFlow, resize_flow

REPO = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))
CLIP = "normal_driving/road_highway_640x360_30fps.mp4"


def load_frames(n: int) -> tuple[list[np.ndarray], str]:
    """``n + 1`` real 640x360 normal-driving frames at 10 Hz (looped), else a generated moving texture."""
    path = DATA / CLIP
    if path.is_file():
        from xen_core.inputs.video import iter_frames

        frames = [f.image for f in iter_frames(path, fps=10)]
        return (frames * (n // len(frames) + 2))[: n + 1], f"{CLIP} at 10 Hz (640x360)"
    rng = np.random.default_rng(0)
    base = (cv2.GaussianBlur(rng.random((720, 1280)).astype(np.float32), (0, 0), 3) * 255).astype(np.uint8)
    return [cv2.cvtColor(base[k: k + 360, 2 * k: 2 * k + 640], cv2.COLOR_GRAY2RGB) for k in range(n + 1)], \
        "generated texture (640x360)"


def nets_for(profile: str) -> tuple[SceneNets, dict, str, Path | None]:
    """The shipped checkpoint when it has this profile (and its INT8 IR when there is one), else seeded random
    weights."""
    path = default_checkpoint_path("scene")
    if path.is_file():
        ckpt = load_checkpoint(path, "scene")
        if ckpt.config.get("profile", {}).get("name") == profile:
            scorer = SceneScorer.from_loaded(ckpt, runtime="torch")
            q = int8_path(path)
            return scorer.nets, ckpt.config, "shipped checkpoint", (q if q.is_file() else None)
    torch.manual_seed(0)
    prof = PROFILES[profile]
    nets = SceneNets(prof, residual=True).eval()
    return nets, scene_config(prof, DISFlow(prof.flow_preset), ExpansionDisparity()), "random weights", None


def round_robin(fns: dict[str, callable], n: int, warmup: int = 3) -> dict[str, np.ndarray]:
    """Time each ``fn(i)`` for i < n, one call of each in turn; ms."""
    for i in range(warmup):
        for fn in fns.values():
            fn(i)
    out = {k: [] for k in fns}
    for i in range(n):
        for k, fn in fns.items():
            t = time.perf_counter()
            fn(i)
            out[k].append((time.perf_counter() - t) * 1000)
    return {k: np.array(v) for k, v in out.items()}


def stat(t: np.ndarray) -> dict[str, float]:
    return {"n": int(len(t)), "p50": float(np.percentile(t, 50)), "p99": float(np.percentile(t, 99)),
            "mean": float(t.mean())}


def bench_profile(name: str, frames: list[np.ndarray], n: int, threads: list[int], cache: Path) -> list[dict]:
    nets, cfg, what, int8 = nets_for(name)
    size = tuple(cfg.get("size", (256, 256)))
    runtimes = [r for r in ("torch", "onnxruntime", "openvino") if rtm.available(r)]
    if int8 is not None and rtm.available("openvino"):
        runtimes.append("openvino-int8")
    rows: list[dict] = []
    x = step_check_inputs(nets, size)
    for th in threads:
        torch.set_num_threads(th)
        cv2.setNumThreads(th)
        # networks: OFP + FFP + STR as one step
        compiled = {r: rtm.compile_module(SceneStep(nets), step_inputs(nets, size), r, th, cache,
                                          extra_key=f"scene|{name}", check=x, export=SceneStepExport(nets))
                    for r in runtimes if r != "openvino-int8"}
        if "openvino-int8" in runtimes:
            compiled["openvino-int8"] = qtm.load_int8(int8, SceneStepExport(nets), step_inputs(nets, size), th,
                                                      f"scene|{name}") or compiled["openvino"]

        def net_fn(r):
            rt = compiled[r]
            tt = th if r == "torch" else 1

            def fn(i):
                torch.set_num_threads(tt)
                return rt.run(x)
            return fn

        t = round_robin({r: net_fn(r) for r in runtimes}, n)
        for r in runtimes:
            rows.append({"profile": name, "weights": what, "threads": th, "stage": "networks (OFP+FFP+STR)",
                         "runtime": compiled[r].name, **stat(t[r])})
        # the whole update()
        scorers = {r: SceneScorer.from_loaded(_ckpt_like(nets, cfg, int8), runtime=r.split("-")[0], threads=th,
                                              cache=cache, precision="int8" if r.endswith("int8") else "f32")
                   for r in runtimes}
        for sc in scorers.values():
            for f in frames[:5]:
                sc.update(Frame(0.0, f))

        def upd_fn(r):
            sc = scorers[r]
            tt = th if r == "torch" else 1  # torch's process-wide threads as each scorer set them alone

            def fn(i):
                torch.set_num_threads(tt)
                return sc.update(Frame(0.0, frames[5 + i % (len(frames) - 5)]))
            return fn

        t = round_robin({r: upd_fn(r) for r in runtimes}, n, warmup=0)
        for r in runtimes:
            rows.append({"profile": name, "weights": what, "threads": th, "stage": "SceneScorer.update",
                         "runtime": scorers[r].runtime.name, **stat(t[r])})
        rows += bench_inputs(name, cfg, frames, n, th)
    return rows


def _ckpt_like(nets: SceneNets, cfg: dict, int8: Path | None = None):
    from xen_core.checkpoint import Checkpoint

    ck = Checkpoint("scene", cfg, nets.state_dict())
    if int8 is not None:  # the scorer finds the INT8 IR next to its checkpoint path
        ck.path = int8.with_name(int8.name.replace(".int8.xml", ".pt"))
    return ck


def bench_inputs(name: str, cfg: dict, frames: list[np.ndarray], n: int, th: int) -> list[dict]:
    """The non-network stages of update(): the slower forms ("old", labelled "before") and the shipped ones
    ("new", labelled "after")."""
    fc = cfg.get("flow") or {}
    dis = DISFlow(fc.get("preset", "fast"), tuple(fc.get("size", (384, 672))))
    size = tuple(cfg.get("size", (256, 256)))
    dep = cfg.get("depth") or {}
    sigma, bound = float(dep.get("sigma", 4.0)), float(dep.get("bound", EXPANSION_BOUND))
    depth = ExpansionDisparity(sigma, bound)
    flows = [resize_flow(dis.compute(frames[i], frames[i + 1]), size) for i in range(4)]
    prepared = deque([dis.prepare(frames[0])], maxlen=1)

    def flow_old(i):  # both frames resized + converted on every call
        return resize_flow(dis.compute(frames[i], frames[i + 1]), size)

    def flow_new(i):  # each frame prepared once: the previous one is kept
        cur = dis.prepare(frames[i + 1])
        out = resize_flow(dis.between(prepared[0], cur), size)
        prepared.append(cur)
        return out

    def disp_old(i):
        return (np.clip(0.5 * flow_divergence_scipy(flows[i % 4], sigma), 0, bound) / bound).astype(np.float32)

    def disp_new(i):
        return depth.compute(None, flows[i % 4], size)

    def image(i):  # scene image + tensor conversion
        from xen_core.experts.scene.scorer import image_tensor, scene_image

        return image_tensor(scene_image(frames[i], size)).numpy()

    t = round_robin({"flow old": flow_old, "flow new": flow_new, "disp old": disp_old, "disp new": disp_new,
                     "image": image}, n)
    labels = {"flow old": ("flow: DIS + resize (both frames prepared per call)", "before"),
              "flow new": ("flow: DIS + resize (each frame prepared once)", "after"),
              "disp old": ("disparity: expansion, scipy.ndimage", "before"),
              "disp new": ("disparity: expansion, cv2.sepFilter2D float32", "after"),
              "image": ("scene image resize + tensor", "-")}
    return [{"profile": name, "weights": "-", "threads": th, "stage": labels[k][0], "runtime": labels[k][1],
             **stat(v)} for k, v in t.items()]


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def versions() -> dict[str, str]:
    out = {"torch": torch.__version__, "opencv": cv2.__version__, "numpy": np.__version__}
    for pkg in ("onnxruntime", "openvino"):
        try:
            out[pkg] = __import__(pkg).__version__
        except ImportError:
            out[pkg] = "not installed"
    return out


def to_markdown(meta: dict, rows: list[dict]) -> str:
    lines = [f"Scene runtimes, {meta['when']}: {meta['cpu']}, {meta['cpus']} CPU(s), load average "
             f"{meta['load']}; {meta['frames']}; malloc {meta.get('malloc', 'glibc default')}; versions {meta['versions']}.", "",
             "| profile | threads | stage | runtime | p50 ms | p99 ms | speed-up (p50) vs torch / vs before |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        same = [q for q in rows if q["profile"] == r["profile"] and q["threads"] == r["threads"]]
        if r["runtime"] == "after":  # an input stage after the cut, against the same stage before it
            ref = next((q for q in same if q["runtime"] == "before" and
                        q["stage"].split(":")[0] == r["stage"].split(":")[0]), None)
        else:
            ref = next((q for q in same if q["stage"] == r["stage"] and q["runtime"] == "torch"), None)
        sp = f"{ref['p50'] / r['p50']:.2f}x" if ref is not None else ""
        lines.append(f"| {r['profile']} | {r['threads']} | {r['stage']} | {r['runtime']} | {r['p50']:.1f} | "
                     f"{r['p99']:.1f} | {sp} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profiles", nargs="+", default=["edge"], choices=list(PROFILES))
    ap.add_argument("--frames", type=int, default=60, help="timed calls per stage and backend")
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--out", type=Path, default=REPO / "bench" / "results")
    ap.add_argument("--default-malloc", action="store_true",
                    help="keep glibc's dynamic malloc thresholds (eager torch then page-faults in its activations)")
    args = ap.parse_args()
    if not args.default_malloc:
        from xen_ros.tools.benchmark import fix_malloc_thresholds

        fix_malloc_thresholds()
    torch.set_flush_denormal(True)
    frames, what = load_frames(args.frames + 5)
    rows: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="xen-bench-runtime-") as cache:  # exports are timed fresh
        for name in args.profiles:
            rows += bench_profile(name, frames, args.frames, args.threads, Path(cache))
    meta = {"when": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()), "cpu": cpu_name(), "cpus": os.cpu_count(), "load": " ".join(f"{x:.1f}" for x in os.getloadavg()),
            "frames": what, "versions": versions(), "command": "python bench/bench_runtime.py " +
            " ".join(f"--{k} {' '.join(map(str, v)) if isinstance(v, list) else v}" for k, v in
                     {"profiles": args.profiles, "frames": args.frames, "threads": args.threads}.items())
            + (" --default-malloc" if args.default_malloc else ""),
            "malloc": "glibc default (dynamic thresholds)" if args.default_malloc else "thresholds fixed"}
    md = to_markdown(meta, rows)
    print(md)
    args.out.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S", time.gmtime())
    (args.out / f"runtime-{stamp}.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1))
    (args.out / f"runtime-{stamp}.md").write_text(md)
    print(f"wrote {args.out / f'runtime-{stamp}.md'} and .json")


if __name__ == "__main__":
    main()
