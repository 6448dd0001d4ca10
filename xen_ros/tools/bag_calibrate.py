"""``xen calibrate --bag``: the scores of normal-driving bags, read here and handed to the ROS-free core.

The core (``xen_core.cli.calibrate``) never imports ROS: the ``xen`` entry point (:mod:`xen_ros.cli`) registers
:func:`scores_from_bags` with :func:`xen_core.cli.calibrate.register_bag_reader`.
"""
from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any, Callable, Sequence

from xen_core.errors import XenError


def _bag_clip(bag: str, tmp: Path, progress: bool):
    """A camera bag (``xen bag from-video``) as a clip folder of PNG frames + tracks.csv (an ``EvalClip``)."""
    from xen_core.eval.datasets import EvalClip
    from xen_ros.tools.bag_csv import read_camera

    out = tmp / Path(bag).name
    frames_dir = out / "frames"
    frames_dir.mkdir(parents=True)
    info = read_camera(bag, frames_dir, out / "tracks.csv", progress=progress)
    return EvalClip(info["clip"], frames_dir, info["fps"], None, out / "tracks.csv" if info["boxes_topic"] else None)


def scores_from_bags(bags: Sequence[str], score_clips: Callable[[list], dict], tmp: Path | None = None,
                     progress: bool = True) -> dict[str, Any]:
    """``{clip: ClipScores}`` of each bag: its recorded expert scores, or its camera scored by ``score_clips``.

    Args:
        bags: Bags recorded with ``xen bag record`` (the ``/xen/<expert>/scores`` topics) or made by
            ``xen bag from-video`` (camera and tracks only).
        score_clips: ``[EvalClip] -> {clip: ClipScores}`` for the camera bags (``xen calibrate --clips``'s scoring).
        tmp: A folder for the frames and CSVs (a temporary one when None, removed after).
        progress: tqdm bars.

    Raises:
        XenError: A bag that cannot be read, or two bags of the same clip.
    """
    if tmp is None:
        with tempfile.TemporaryDirectory(prefix="xen-calibrate-bag-") as t:
            return scores_from_bags(bags, score_clips, Path(t), progress)
    from xen_core.scores.io import read_scores_csv
    from xen_ros.tools.bag_csv import read_outputs, to_csv

    out: dict[str, Any] = {}
    camera = []
    for i, bag in enumerate(bags):
        scores, _, _ = read_outputs(bag)
        if not scores:
            camera.append(_bag_clip(bag, tmp / f"bag{i}", progress))
            continue
        csv = tmp / f"bag{i}.csv"
        to_csv(bag, csv)
        for k, v in read_scores_csv(csv).items():
            if k in out:
                raise XenError(f"{bag}: clip {k!r} also comes from another bag; give bags of different clips")
            out[k] = v
    if camera:
        for k, v in score_clips(camera).items():
            if k in out:
                raise XenError(f"clip {k!r} comes from two bags; give bags of different clips")
            out[k] = v
    return out
