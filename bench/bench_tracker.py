#!/usr/bin/env python3
"""Track front-end benchmark: detector + tracker speed and agreement with the reference tracks.

For every clip with reference tracks (``shared/data/dad/*/tracks.csv``, 640x360 at 20 fps, and
``shared/data/udacity/solidWhiteRight.tracks.csv``, 960x540 at 25 fps) the clip is read at the model rate
(10 Hz by stamp, as ``xen track`` and the ``tracker`` node do). The detector runs once per frame and
configuration (``tiles`` 0 and 2); every tracker of ``xen_core.inputs.track.METHODS`` then runs on the same
detections, so the trackers are compared on equal input. Reported per configuration:

* detector ms per frame (p50, p99) and tracker ms per frame (p50, p99), and their sum per frame for the
  DAD frames (640x360): the front-end latency;
* ``recall``: share of the reference boxes of the kept frames matched by an output box of the same frame
  at IoU >= 0.5 (one-to-one, Hungarian on IoU);
* ``precision``: share of the output boxes matched to a reference box;
* ``id_switches``: times a reference track's matched output ID changes from its previous matched ID
  (CLEAR-MOT, with the reference as ground truth), also per 100 frames;
* the number of output tracks vs reference tracks.

The reference tracks are themselves machine-made (CenterNet + SORT at 20 fps with 2 tiles): this measures
agreement, not accuracy. Timing on a loaded machine is noisy: compare ratios from the same run.

    OMP_NUM_THREADS=1 python bench/bench_tracker.py            # writes bench/results/tracker.{json,md}
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from xen_core import MODEL_RATE_HZ  # noqa: E402
from xen_core.inputs.detect import Detector, box_iou  # noqa: E402
from xen_core.inputs.track import METHODS, Tracker  # noqa: E402
from xen_core.inputs.video import iter_frames  # noqa: E402


def reference(path: Path) -> dict[int, list[tuple[int, np.ndarray]]]:
    """``{frame: [(track_id, xyxy)]}`` of a tracks CSV."""
    out: dict[int, list[tuple[int, np.ndarray]]] = {}
    rows = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    for r in np.atleast_1d(rows):
        out.setdefault(int(r["frame"]), []).append(
            (int(r["track_id"]), np.array([r["x1"], r["y1"], r["x2"], r["y2"]], float)))
    return out


def agreement(ref: dict, ours: dict, frames: list[int]) -> dict:
    """Recall / precision at IoU >= 0.5 and ID switches of ``ours`` against ``ref`` on ``frames``."""
    from scipy.optimize import linear_sum_assignment

    n_ref = n_out = matched = switches = 0
    last_match: dict[int, int] = {}
    for f in frames:
        r = ref.get(f, [])
        o = ours.get(f, [])
        n_ref += len(r)
        n_out += len(o)
        if not r or not o:
            continue
        iou = box_iou(np.array([b for _, b in r]), np.array([b for _, b in o]))
        rows, cols = linear_sum_assignment(-iou)
        for i, j in zip(rows, cols):
            if iou[i, j] < 0.5:
                continue
            matched += 1
            rid, oid = r[i][0], o[j][0]
            if rid in last_match and last_match[rid] != oid:
                switches += 1
            last_match[rid] = oid
    return {"ref_boxes": n_ref, "out_boxes": n_out, "matched": matched, "id_switches": switches,
            "recall": matched / max(n_ref, 1), "precision": matched / max(n_out, 1)}


def pct(v: list[float], q: float) -> float:
    return float(np.percentile(v, q)) if v else float("nan")


def speed_only(args: argparse.Namespace) -> int:
    """Front-end latency per DAD frame (640x360): wall and process CPU time of detect + track (default tracker).

    On a machine shared with other jobs the wall time includes the waits for a core; the process CPU time
    of this single-threaded loop is what the same work costs on a free core (to within cache effects).
    """
    data = Path(args.data)
    det = Detector(args.model, threads=args.threads, tiles=0)
    wall, cpu = [], []
    for d in sorted((data / "dad").iterdir()):
        tr = Tracker(det, model_rate_hz=args.model_rate_hz)
        for k, fr in enumerate(iter_frames(d, 20.0, args.model_rate_hz)):
            if k >= args.speed_only:
                break
            t0, c0 = time.perf_counter(), time.process_time()
            tr.update(fr.image)
            wall.append((time.perf_counter() - t0) * 1e3)
            cpu.append((time.process_time() - c0) * 1e3)
    res = {"frames": len(wall), "tracker": tr.method, "threads": args.threads, "load_avg": os.getloadavg(),
           "wall_ms_p50": pct(wall, 50), "wall_ms_p99": pct(wall, 99),
           "cpu_ms_p50": pct(cpu, 50), "cpu_ms_p99": pct(cpu, 99)}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "tracker_speed.json").write_text(json.dumps(res, indent=1))
    print(json.dumps(res))
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data"))
    ap.add_argument("--out", default=str(ROOT / "bench" / "results"))
    ap.add_argument("--tiles", default="0,2", help="detector configurations to run")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--model", default=None, help="detector ONNX (default: the shipped one)")
    ap.add_argument("--model-rate-hz", type=float, default=MODEL_RATE_HZ)
    ap.add_argument("--limit", type=int, default=None, help="frames per clip (quick runs)")
    ap.add_argument("--cache", default=None, help="folder caching the detections per clip and configuration "
                                                  "(re-runs of the trackers skip the detector; timings are kept)")
    ap.add_argument("--speed-only", type=int, default=0, metavar="N",
                    help="only time detect + track on the first N model-rate frames of each DAD clip "
                         "(wall and CPU ms; writes tracker_speed.json)")
    args = ap.parse_args()
    if args.speed_only:
        return speed_only(args)
    import torch

    torch.set_num_threads(1)
    data = Path(args.data)
    clips = [(d.name, d, 20.0, d / "tracks.csv") for d in sorted((data / "dad").iterdir()) if (d / "tracks.csv").is_file()]
    clips.append(("solidWhiteRight", data / "udacity" / "solidWhiteRight.mp4", None,
                  data / "udacity" / "solidWhiteRight.tracks.csv"))
    from tqdm import tqdm

    results: dict = {"model_rate_hz": args.model_rate_hz, "threads": args.threads,
                     "omp_num_threads": os.environ.get("OMP_NUM_THREADS"), "load_avg_start": os.getloadavg(),
                     "configs": {}}
    for tiles in (int(t) for t in args.tiles.split(",")):
        det = Detector(args.model, threads=args.threads, tiles=tiles)
        cfg = {"detector_ms": {}, "trackers": {m: {"clips": {}, "track_ms": []} for m in METHODS}}
        det_ms_dad: list[float] = []
        per_frame_dad: dict[str, list[float]] = {m: [] for m in METHODS}
        for name, src, fps, ref_path in clips:
            ref = reference(ref_path)
            frames, dets, rgbs = [], [], []
            cached = None
            if args.cache:
                import pickle

                cpath = Path(args.cache) / f"{name}_tiles{tiles}_{Path(det.path).stem}_{args.limit}.pkl"
                cached = pickle.loads(cpath.read_bytes()) if cpath.is_file() else None
                fresh: list = []
            for k, fr in enumerate(tqdm(iter_frames(src, fps, args.model_rate_hz), desc=f"detect tiles={tiles} {name}",
                                        leave=False)):
                if args.limit and k >= args.limit:
                    break
                if cached is not None:
                    d, dt = cached[k]
                else:
                    t0 = time.perf_counter()
                    d = det.detect(fr.image)
                    dt = (time.perf_counter() - t0) * 1e3
                    if args.cache:
                        fresh.append((d, dt))
                frames.append(fr.index)
                dets.append(d)
                rgbs.append(fr.image)
                cfg["detector_ms"].setdefault(name, []).append(dt)
                if name != "solidWhiteRight":
                    det_ms_dad.append(dt)
            if args.cache and cached is None:
                cpath.parent.mkdir(parents=True, exist_ok=True)
                cpath.write_bytes(pickle.dumps(fresh))
            for m in METHODS:
                tr = Tracker(det, method=m, model_rate_hz=args.model_rate_hz)
                ours: dict[int, list] = {}
                ids = set()
                for k, (f, d, rgb) in enumerate(zip(frames, dets, rgbs)):
                    t0 = time.perf_counter()
                    boxes = tr.update_detections(d, rgb)
                    dt = (time.perf_counter() - t0) * 1e3
                    cfg["trackers"][m]["track_ms"].append(dt)
                    if name != "solidWhiteRight":
                        per_frame_dad[m].append(cfg["detector_ms"][name][k] + dt)
                    ours[f] = [(b.track_id, np.array(b.xyxy)) for b in boxes]
                    ids.update(b.track_id for b in boxes)
                a = agreement(ref, ours, frames)
                a["frames"] = len(frames)
                a["tracks"] = len(ids)
                a["ref_tracks"] = len({t for f in frames for t, _ in ref.get(f, [])})
                a["id_switches_per_100_frames"] = 100.0 * a["id_switches"] / max(len(frames), 1)
                cfg["trackers"][m]["clips"][name] = a
        for m in METHODS:
            t = cfg["trackers"][m]
            tot = {k: sum(c[k] for c in t["clips"].values())
                   for k in ("ref_boxes", "out_boxes", "matched", "id_switches", "frames", "tracks", "ref_tracks")}
            tot["recall"] = tot["matched"] / max(tot["ref_boxes"], 1)
            tot["precision"] = tot["matched"] / max(tot["out_boxes"], 1)
            tot["id_switches_per_100_frames"] = 100.0 * tot["id_switches"] / max(tot["frames"], 1)
            t["total"] = tot
            t["track_ms_p50"], t["track_ms_p99"] = pct(t["track_ms"], 50), pct(t["track_ms"], 99)
            t["frontend_dad_ms_p50"], t["frontend_dad_ms_p99"] = pct(per_frame_dad[m], 50), pct(per_frame_dad[m], 99)
            del t["track_ms"]
        cfg["detector_dad_ms_p50"], cfg["detector_dad_ms_p99"] = pct(det_ms_dad, 50), pct(det_ms_dad, 99)
        cfg["detector_ms"] = {k: {"p50": pct(v, 50), "p99": pct(v, 99), "n": len(v)} for k, v in cfg["detector_ms"].items()}
        results["configs"][f"tiles={tiles}"] = cfg
    results["load_avg_end"] = os.getloadavg()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "tracker.json").write_text(json.dumps(results, indent=1))
    lines = [f"# Track front-end (model rate {args.model_rate_hz:g} Hz, detector threads {args.threads}, load avg "
             f"{results['load_avg_start'][0]:.1f} -> {results['load_avg_end'][0]:.1f})", "",
             "| detector | tracker | recall@0.5 | precision | ID sw. / 100 fr | tracks (ref) | det ms p50 / p99 (DAD) "
             "| track ms p50 / p99 | front-end ms p50 / p99 (DAD) |", "|---|---|---|---|---|---|---|---|---|"]
    for cname, cfg in results["configs"].items():
        for m, t in cfg["trackers"].items():
            a = t["total"]
            lines.append(f"| {cname} | {m} | {a['recall']:.3f} | {a['precision']:.3f} | "
                         f"{a['id_switches_per_100_frames']:.2f} | {a['tracks']} ({a['ref_tracks']}) | "
                         f"{cfg['detector_dad_ms_p50']:.0f} / {cfg['detector_dad_ms_p99']:.0f} | "
                         f"{t['track_ms_p50']:.1f} / {t['track_ms_p99']:.1f} | "
                         f"{t['frontend_dad_ms_p50']:.0f} / {t['frontend_dad_ms_p99']:.0f} |")
    lines += ["", "Per clip (recall / ID switches per 100 frames):", ""]
    for cname, cfg in results["configs"].items():
        for m, t in cfg["trackers"].items():
            lines.append(f"- {cname} {m}: " + ", ".join(
                f"{c} {a['recall']:.2f} / {a['id_switches_per_100_frames']:.1f}" for c, a in t["clips"].items()))
    (out / "tracker.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
