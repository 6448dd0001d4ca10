#!/usr/bin/env python3
"""Train the interaction and behavior experts on JAAD + KITTI ground truth, calibrate them on tracker boxes.

Data (``../shared/data``; never ``dad/``, never the clips reserved for the mixed evaluation set):

* **train**: JAAD ``split_ids/default/train.txt`` (pedestrians, 30 fps; three frame phases at the 10 Hz model
  rate: every video three times, starting 0, 1 and 2 input frames later) + KITTI tracking 0000-0012 (cars,
  10 fps);
* **validation** (epoch selection): JAAD ``val.txt``, phase 0;
* **held out** (the model cards' reference comparisons): JAAD ``test.txt`` + KITTI 0013-0015;
* **calibration**: the track front-end's boxes of the scene expert's training clips
  (``xen_core/data/tracks``; the experts run on tracker boxes, not on ground truth).

    OMP_NUM_THREADS=2 PYTHONPATH=. python scripts/train_box_experts.py -o runs/box --epochs-int 20 --epochs-beh 6
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
sys.path.insert(0, str(ROOT))

from xen_core.inputs.tracks import read_tracks  # noqa: E402
from xen_core.inputs.tracks.jaad import read_jaad  # noqa: E402

#: The front-end tracks of the scene expert's training clips: the box experts' calibration data.
CALIBRATION_TRACKS = (
    ("kitti_raw_2011_09_26_10fps", (1242, 375), 10.0), ("camvid_0016E5_15fps", (480, 360), 15.0),
    ("project_video_cut_1280x720_25fps", (1280, 720), 25.0), ("test_small1_1280x720_25fps", (1280, 720), 25.0),
    ("test_small2_1280x720_25fps", (1280, 720), 25.0))


def calibration_clips():
    out = {}
    for name, size, fps in CALIBRATION_TRACKS:
        c = read_tracks(ROOT / "xen_core" / "data" / "tracks" / f"{name}.tracks.csv", "csv", size, fps)
        for k, v in c.items():
            v.fps = fps
            out[k] = v
    return out


def calibration_data_meta() -> list[dict]:
    return [{"tracks": f"repo:xen_core/data/tracks/{n}.tracks.csv", "tracks_format": "csv", "image_size": list(s),
             "fps": f} for n, s, f in CALIBRATION_TRACKS]


def kitti(ids):
    return read_tracks([DATA / "kitti_tracking" / "label_02" / f"{i:04d}.txt" for i in ids], "kitti")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, required=True, help="folder for interaction.pt, behavior.pt, report")
    ap.add_argument("--only", default="interaction,behavior")
    ap.add_argument("--epochs-int", type=int, default=20)
    ap.add_argument("--epochs-beh", type=int, default=6)
    ap.add_argument("--phases", default="0,1,2", help="JAAD frame phases of the training videos")
    ap.add_argument("--limit", type=int, default=None, help="use only the first N JAAD videos of each split (smoke)")
    ap.add_argument("--no-horizon-weighting", action="store_true")
    ap.add_argument("--box-input", choices=("absolute", "velocity"), default="velocity")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    args.output.mkdir(parents=True, exist_ok=True)
    jaad = DATA / "jaad_tracks"
    phases = tuple(int(p) for p in args.phases.split(","))
    train = {**read_jaad(jaad, "train", phases, limit=args.limit), **kitti(range(13))}
    val = read_jaad(jaad, "val", limit=args.limit)
    test = {**read_jaad(jaad, "test", limit=args.limit), **kitti(range(13, 16))}
    cal = calibration_clips()
    print(f"train {len(train)} clips, validation {len(val)}, held out {len(test)}, calibration {len(cal)}", flush=True)
    report: dict = {"load_average_start": open("/proc/loadavg").read().split()[:3]}
    meta = {"data": "JAAD train (3 frame phases) + KITTI tracking 0000-0012 ground truth; validation JAAD val; "
                    "calibrated on the front-end tracks of the scene expert's training clips",
            "licence": "KITTI CC BY-NC-SA 3.0 (non-commercial); JAAD MIT",
            "calibration_data": calibration_data_meta(),
            "command": "python scripts/train_box_experts.py " + " ".join(sys.argv[1:] if argv is None else argv)}
    only = args.only.split(",")
    if "interaction" in only:
        from xen_core.experts.interaction.model import InteractionConfig
        from xen_core.experts.interaction.train import evaluate, pair_samples, reference_losses, train_interaction

        t0 = time.time()
        ck, hist = train_interaction({**train, **val}, InteractionConfig(), epochs=args.epochs_int, seed=args.seed,
                                     val_clips=list(val), calibration_clips=cal, meta=dict(meta))
        cfg = ck.config
        from xen_core.experts.interaction.scorer import model_from_checkpoint

        model = model_from_checkpoint(ck)
        xs = pair_samples(test, InteractionConfig.from_dict(cfg))
        import numpy as np

        x = torch.from_numpy(np.concatenate(list(xs.values())))
        held = {"model": evaluate(model, x)["loss"], **reference_losses(x, model.config.tau_std), "windows": len(x)}
        ck.meta = {**ck.meta, "heldout": held, "train_seconds": time.time() - t0}
        ck.save(args.output / "interaction.pt")
        report["interaction"] = {"validation": hist["best"], "heldout": held, "seconds": time.time() - t0}
        print("interaction held out:", json.dumps(held), flush=True)
    if "behavior" in only:
        from xen_core.experts.behavior.model import BehaviorConfig
        from xen_core.experts.behavior.train import horizon_errors, prepare_runs, train_behavior, windows

        t0 = time.time()
        cfg = BehaviorConfig(inputs=("box",), velocity_prior=True, box_input=args.box_input, min_predictions=10)
        ck, hist = train_behavior({**train, **val}, cfg, epochs=args.epochs_beh, seed=args.seed,
                                  val_clips=list(val), calibration_clips=cal, meta=dict(meta),
                                  horizon_weighting=not args.no_horizon_weighting)
        from xen_core.experts.behavior.scorer import model_from_checkpoint

        model = model_from_checkpoint(ck)
        runs, trunk = prepare_runs(test, model.config, model.config.model_rate_hz)
        held = horizon_errors(model, runs, windows(runs), trunk)
        ck.meta = {**ck.meta, "heldout": held, "train_seconds": time.time() - t0}
        ck.save(args.output / "behavior.pt")
        report["behavior"] = {"validation": hist["best"], "heldout": held, "seconds": time.time() - t0}
        print("behavior held out:", json.dumps(held), flush=True)
    report["load_average_end"] = open("/proc/loadavg").read().split()[:3]
    (args.output / "report.json").write_text(json.dumps(report, indent=2, default=float) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
