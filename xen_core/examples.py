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

from xen_core.inputs.tracks import TrackClip
from xen_core.scores.io import ClipLabels, ClipScores, write_labels_csv, write_scores_csv

T_READY = {"ffp": 5, "str": 4, "int": 3, "beh": 2}



def synthetic_clip(name: str = "synthetic", n_frames: int = 60, n_tracks: int = 6, seed: int = 0,
                   noise: float = 0.001, fps: float = 10.0) -> TrackClip:
    """Generated normal-looking traffic for tests and demos: boxes with smooth constant-velocity motion.

    Each track appears at a random frame, lives 20-60 frames, moves with a small constant velocity in
    normalised units per frame, slowly grows (approaching) and has Gaussian jitter ``noise``.
    """
    rng = np.random.default_rng(seed)
    boxes: dict[int, dict[int, np.ndarray]] = {f: {} for f in range(n_frames)}
    for tid in range(n_tracks):
        start = int(rng.integers(0, max(1, n_frames // 3)))
        life = int(rng.integers(20, 61))
        c = np.array([rng.uniform(0.2, 0.8), rng.uniform(0.45, 0.65)])
        v = np.array([rng.normal(0, 0.004), rng.normal(0, 0.001)])
        size = np.array([rng.uniform(0.04, 0.12), 0.0])
        size[1] = size[0] * rng.uniform(0.6, 1.0) * 1242 / 375 / 2
        grow = rng.uniform(0.995, 1.01)
        for f in range(start, min(n_frames, start + life)):
            k = f - start
            box = np.array([*(c + v * k), *(size * grow**k)]) + rng.normal(0, noise, 4) * np.array([1, 1, 0.5, 0.5])
            if 0 < box[0] < 1 and 0 < box[1] < 1:
                boxes[f][tid] = box
    return TrackClip(name, boxes, (1242, 375), fps)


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
