"""What the bench feeds the scorers and the graph: the bundled clip's frames at 640x480 and their boxes, the
``paper``-profile scene checkpoint (untrained, timing only) and the graph's parameters file."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from xen_core import MODEL_RATE_HZ

FRAME_SIZE = (480, 640)  # H, W


def demo_frames(n: int = 60) -> tuple[list[np.ndarray], list[dict[int, np.ndarray]]]:
    """``n`` frames of the bundled clip at 640x480 (10 Hz) and their normalised boxes."""
    import cv2

    from xen_core.inputs.tracks import read_tracks
    from xen_core.inputs.video import iter_frames
    from xen_core.inputs.bundled import DEMO_CLIP, DEMO_TRACKS

    tracks = next(iter(read_tracks(DEMO_TRACKS, "csv", (640, 360), 25.0).values())).boxes
    frames, boxes = [], []
    for fr in iter_frames(DEMO_CLIP, None, MODEL_RATE_HZ):
        frames.append(cv2.resize(fr.image, (FRAME_SIZE[1], FRAME_SIZE[0]), interpolation=cv2.INTER_AREA))
        boxes.append(tracks.get(fr.index, {}))
        if len(frames) == n:
            break
    return frames, boxes


def paper_scene_checkpoint(path: Path) -> Path:
    """A scene checkpoint with the ``paper`` widths and random weights (timing only), beside the edge one."""
    import torch

    from xen_core.checkpoint import Checkpoint, resolve_checkpoint
    from xen_core.experts.scene.model import SceneNets, get_profile

    edge = resolve_checkpoint(None, "scene")
    prof = get_profile("paper")
    cfg = dict(edge.config)
    cfg["profile"] = prof.to_dict()
    if isinstance(cfg.get("flow"), dict):
        cfg["flow"] = {**cfg["flow"], "preset": prof.flow_preset}
    torch.manual_seed(0)
    nets = SceneNets(prof, int(cfg.get("t_ffp", 4)))
    Checkpoint("scene", cfg, nets.state_dict(), edge.calibration,
               {"note": "UNTRAINED paper-profile widths for timing only; calibration copied from edge"}).save(path)
    return path


def params_for(profile_ckpt: Path | None, workdir: Path, periods: dict[str, int] | None = None) -> Path:
    """A copy of ``config/xen.yaml`` pointing the scene expert and fusion at ``profile_ckpt`` (``periods``:
    ``{expert: period}`` set on the expert nodes, for measuring a multi-rate schedule)."""
    import yaml

    from xen_ros.tools.bag import config_file

    cfg = yaml.safe_load(config_file("xen.yaml").read_text())
    if profile_ckpt is not None:
        cfg["scene_expert"]["ros__parameters"]["checkpoint"] = str(profile_ckpt)
    for node in ("interaction_expert", "behavior_expert"):
        cfg[node]["ros__parameters"].update(image_width=FRAME_SIZE[1], image_height=FRAME_SIZE[0])
    # Live bench: wall-clock stamps, a generous bounded wait so slow experts show as latency, not loss.
    cfg["fusion"]["ros__parameters"]["max_wait"] = 1.0
    for name, k in (periods or {}).items():
        cfg[f"{name}_expert"]["ros__parameters"]["period"] = int(k)
    out = workdir / f"params-{'paper' if profile_ckpt else 'edge'}.yaml"
    out.write_text(yaml.safe_dump(cfg))
    return out
