"""Plot a clip's scene-expert scores (from ``xen score scene``) with the crash frame marked.

    xen score scene --frames ../shared/data/dad/000478 --fps 20 -o /tmp/scene_dad.csv
    python scripts/plot_scene_dad.py /tmp/scene_dad.csv -o docs/img/scene_dad_000478.png

The dashed lines are the checkpoint's calibrated thresholds (alpha = 0.95 on
its training clips); the shaded span is the part of the clip that was in the
training data of the shipped checkpoint (DAD frames 1-60).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from xen_core.checkpoint import resolve_checkpoint  # noqa: E402
from xen_core.scores.io import read_scores_csv  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scores", type=Path)
    ap.add_argument("-o", "--output", type=Path, required=True)
    ap.add_argument("--checkpoint", type=Path, default=None)
    ap.add_argument("--clip", default=None, help="clip to plot (default: the first in the CSV)")
    ap.add_argument("--crash", type=int, default=90, help="frame of the accident")
    ap.add_argument("--trained-until", type=int, default=60, help="last frame that was training data (0: none)")
    ap.add_argument("--fps", type=float, default=20.0, help="input frame rate (axis label only)")
    args = ap.parse_args()
    clips = read_scores_csv(args.scores, ["ffp", "str"])
    name = args.clip or next(iter(clips))
    if name not in clips:
        raise SystemExit(f"clip {name!r} not in {args.scores}; it has {','.join(clips)}")
    c = clips[name]
    cal = resolve_checkpoint(args.checkpoint, "scene").calibration
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 4.8), sharex=True)
    t = c.frames
    for ax, key, label in zip(axes, ("ffp", "str"), (r"$s^{ffp} = -$PSNR [dB]", r"$s^{str} = L_{str}$")):
        ax.plot(t, c.columns[key], "o-", ms=3, lw=1.2, label=key)
        if key in cal.columns:
            th = cal[key].threshold
            ax.axhline(th, color="k", ls="--", lw=0.8, label=r"threshold $\tau$ ($\alpha$=0.95)")
            v = c.columns[key][np.isfinite(c.columns[key])]
            lo, hi = min(v.min(), th), max(v.max(), th)
            ax.set_ylim(lo - 0.08 * (hi - lo), hi + 0.15 * (hi - lo))
        ax.axvline(args.crash, color="r", lw=1.2, label=f"crash (frame {args.crash})")
        if args.trained_until:
            ax.axvspan(1, args.trained_until, color="0.9", label=f"training data (frames 1-{args.trained_until})")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper left")
    axes[1].set_xlabel(f"input frame ({args.fps:g} fps, scored at the 10 Hz model rate: every 2nd frame)")
    fig.suptitle(f"Scene expert (shipped edge checkpoint) on DAD clip {name}", fontsize=10)
    fig.tight_layout()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=110)
    after = c.frames >= args.crash
    for key in ("ffp", "str"):
        v = c.columns[key]
        print(f"{name} {key}: mean frames <{args.crash} {np.nanmean(v[~after]):.3f}, >={args.crash} "
              f"{np.nanmean(v[after]):.3f}, max {np.nanmax(v):.3f} at frame {c.frames[np.nanargmax(v)]}")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
