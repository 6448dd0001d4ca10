"""A small generated example for trying the CLI without any data set.

``python -m xen_core.examples OUT_DIR`` writes

* ``normal_scores.csv``: expert scores on normal driving (for ``xen calibrate``);
* ``test_scores.csv`` and ``labels.csv``: clips with an anomaly window, with
  DoTA-style categories (ego ``VO``, non-ego ``ST-N`` ...), for ``xen fuse``,
  ``xen metrics`` and ``xen classify``.

The scores imitate the experts' ranges (ffp is -PSNR in dB, the others are
positive), their start-up rules (str from frame 4, ffp from frame 5, int from
frame 3) and a few dropped messages. Ego anomalies raise the scene scores,
non-ego ones the interaction and behavior scores.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from xen_core.scores.io import ClipLabels, ClipScores, write_labels_csv, write_scores_csv

T_READY = {"ffp": 5, "str": 4, "int": 3, "beh": 2}


def _clip(rng: np.random.Generator, T: int, window: tuple[int, int] | None, ego: bool | None) -> ClipScores:
    cols = {
        "ffp": rng.normal(-25.0, 1.0, T),
        "str": rng.lognormal(0.0, 0.2, T),
        "int": rng.gamma(2.0, 0.05, T) * (rng.random(T) > 0.2),
        "beh": rng.gamma(2.0, 0.01, T),
    }
    if window is not None:
        a, b = window
        ramp = np.zeros(T)
        ramp[a:b] = np.linspace(1.0, 2.0, b - a)
        if ego:
            cols["ffp"] += 4.0 * ramp
            cols["str"] *= 1 + 1.5 * ramp
        else:
            cols["int"] += 0.3 * ramp
            cols["beh"] += 0.06 * ramp
    for name, ready in T_READY.items():
        cols[name][: ready - 1] = np.nan
        drop = rng.random(T) < 0.02
        drop[: ready + 1] = False
        cols[name][drop] = np.nan
    return ClipScores(np.arange(1, T + 1), cols)


def make_example(out: str | Path, seed: int = 0) -> dict[str, Path]:
    """Write the example CSVs into ``out`` and return their paths."""
    out = Path(out)
    rng = np.random.default_rng(seed)
    normal = {f"normal_{i:02d}": _clip(rng, 120, None, None) for i in range(8)}
    test, labels = {}, {}
    for i, cat in enumerate(["VO", "OO", "ST", "ST-N", "TC-N", "OO-N"]):
        T = 100
        a, b = 60 + i, 85
        ego = not cat.endswith("-N")
        test[f"test_{i:02d}"] = _clip(rng, T, (a, b), ego)
        y = np.zeros(T, dtype=np.int64)
        y[a:b] = 1
        labels[f"test_{i:02d}"] = ClipLabels(np.arange(1, T + 1), y, cat, int(ego))
    paths = {"normal": out / "normal_scores.csv", "test": out / "test_scores.csv", "labels": out / "labels.csv"}
    write_scores_csv(paths["normal"], normal)
    write_scores_csv(paths["test"], test)
    write_labels_csv(paths["labels"], labels)
    return paths


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: python -m xen_core.examples OUT_DIR", file=sys.stderr)
        sys.exit(2)
    for k, p in make_example(sys.argv[1]).items():
        print(f"{k}: {p}")
