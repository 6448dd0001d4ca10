"""Whether two nodes' work runs side by side in one Python process: serial against two threads, no ROS.

The work of one frame of the single-process graph with the tracker node, split as two executor threads
would split it: the scene expert's ``update`` on one thread, the track front-end (detect + ByteTrack) and the two
box experts on the other; each with one intra-op thread. Each setting scores the same 60 frames of the bench
clip (640x480, 10 Hz) from a reset; ``serial`` runs the two parts one after the other, ``threads`` in two threads
that start together, for a few ``sys.setswitchinterval`` values (the GIL hand-over period). The first 5 frames
are dropped. Prints one JSON line per setting (p50 ms of each part and of the frame, and the process CPU per
second) and the load average; nothing is asserted.

    OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE python bench/bench_threads.py
"""
from __future__ import annotations

import json
import os
import sys
import threading
import time

from xen_core.experts import REGISTRY
from xen_core.inputs.detect import Detector
from xen_core.inputs.frame import Frame
from xen_core.inputs.track import Tracker
from xen_ros.tools.benchmark import demo_frames, pct


def main() -> int:
    frames, boxes = demo_frames(60)
    scene = REGISTRY["scene"].build(None, threads=1)
    inter = REGISTRY["interaction"].build(None, threads=1)
    beh = REGISTRY["behavior"].build(None, threads=1)
    trk = Tracker(Detector(None, threads=1), model_rate_hz=10.0)

    def scene_work(k: int) -> None:
        scene.update(Frame(k / 10, frames[k], None, k))

    def box_work(k: int) -> None:
        trk.update(frames[k])
        inter.update(Frame(k / 10, None, boxes[k], k))
        beh.update(Frame(k / 10, None, boxes[k], k))

    def run(mode: str, switch_s: float) -> dict:
        sys.setswitchinterval(switch_s)
        for s in (scene, inter, beh, trk):
            s.reset()
        ws, wb, tot = [], [], []
        for k in range(len(frames)):
            t0 = time.perf_counter()
            res: dict[str, float] = {}

            def go(name: str, fn) -> None:
                a = time.perf_counter()
                fn(k)
                res[name] = time.perf_counter() - a

            if mode == "serial":
                go("s", scene_work)
                go("b", box_work)
            else:
                t = threading.Thread(target=go, args=("b", box_work))
                t.start()
                go("s", scene_work)
                t.join()
            ws.append(res["s"])
            wb.append(res["b"])
            tot.append(time.perf_counter() - t0)

        def ms(v: list[float], q: float) -> float:
            return round(1e3 * pct(v[5:], q), 1)

        return {"mode": mode, "switch_ms": switch_s * 1e3, "scene_p50_ms": ms(ws, 50),
                "tracker_and_box_experts_p50_ms": ms(wb, 50), "frame_p50_ms": ms(tot, 50),
                "frame_p99_ms": ms(tot, 99)}

    for mode, si in [("serial", 0.005), ("threads", 0.005), ("threads", 0.001), ("threads", 0.0002),
                     ("serial", 0.005)]:
        c0, w0 = time.process_time(), time.perf_counter()
        r = run(mode, si)
        r["process_cores"] = round((time.process_time() - c0) / (time.perf_counter() - w0), 2)
        print(json.dumps(r), flush=True)
    print(json.dumps({"load_avg": os.getloadavg()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
