#!/usr/bin/env python3
"""The generalisation benchmark in one command: build the camera set, score it, cross-validate by camera.

1. ``OUT/set``: every real crash clip of ``../shared/data`` and 5 s normal clips of every normal video no
   shipped checkpoint trained on, each tagged with its camera (:mod:`xen_core.eval.camera_set`; made once).
2. ``xen evaluate --cross-validate camera``: every expert, baseline, cue and reference scored on every clip
   (the project's own tracks, ``--tracks auto``), then leave-one-camera-out: normalisation, cut-off and every
   row's τ (a false-alarm budget) fitted on the other cameras. ``OUT/crossval.md`` is the headline table;
   ``OUT/report.md`` the same scores under the shipped calibration (not cross-validated).

    python scripts/camera_benchmark.py -o out/camera [--workers 2] [--novelty int,beh] [--budget 10]

Arguments after ``-o OUT`` other than ``--data`` go to ``xen evaluate`` (``--resume`` reuses scored clips).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
ROWS = "S,SI,SIB,conv_ae,anopred,fol,fol_ensemble,looming,egomotion"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, required=True, help="benchmark folder")
    ap.add_argument("--data", type=Path, default=DATA, help="the shared data folder (default: ../shared/data)")
    args, rest = ap.parse_known_args(argv)
    sys.path.insert(0, str(ROOT))
    from xen_core.cli import main as xen
    from xen_core.errors import XenError
    from xen_core.eval.camera_set import build

    target = args.output / "set"
    if not (target / "cameras.csv").is_file():
        try:
            build(args.data, target)
        except XenError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    cmd = ["evaluate", "--dataset", str(target), "--format", "clips", "--tracks", "auto", "--variants", ROWS,
           "--start", "immediate", "--cross-validate", "camera", "-o", str(args.output)]
    return xen(cmd + rest)


if __name__ == "__main__":
    sys.exit(main())
