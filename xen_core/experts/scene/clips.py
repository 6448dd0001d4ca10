"""One clip's scene inputs at the model rate: computed once (:func:`extract_clip`), cached (:func:`cached_clip`).

The inputs are what :class:`~xen_core.experts.scene.scorer.SceneFeatures` computes online: the scene image,
the DIS flow resized with scaling and the disparity. Training reads every clip through here, and so do
the scripts that score stored clips.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

import numpy as np
from tqdm import tqdm

from xen_core.errors import XenError
from xen_core.experts.scene.scorer import SceneFeatures
from xen_core.inputs.frame import Frame


@dataclass
class ClipData:
    """One clip's precomputed inputs at the model rate.

    ``flows[j]`` is the flow from frame ``j`` to ``j + 1``; ``disps[j]`` is
    :math:`d_j`; ``numbers[j]`` the input frame number of frame ``j``.
    """

    name: str
    numbers: np.ndarray
    images: np.ndarray  # (N, H, W, 3) uint8
    flows: np.ndarray  # (N-1, H, W, 2) float32, pixels
    disps: np.ndarray  # (N, H, W) float32 in [0, 1]

    def __len__(self) -> int:
        return len(self.numbers)


def extract_clip(name: str, frames: Iterable[Frame], features: SceneFeatures, progress: bool = False) -> ClipData:
    """Run :class:`SceneFeatures` over a clip once and keep its outputs."""
    features.reset()
    numbers, images, flows, disps = [], [], [], []
    for fr in tqdm(frames, desc=f"flow {name}", unit="frame", disable=not progress, leave=False):
        img, flow, disp = features.update(fr.image)
        numbers.append(fr.index)
        images.append(img)
        disps.append(disp)
        if flow is not None:
            flows.append(flow)
    if not images:
        raise XenError(f"clip {name}: no frames")
    h, w = features.size
    return ClipData(name, np.array(numbers, np.int64), np.stack(images),
                    np.stack(flows) if flows else np.zeros((0, h, w, 2), np.float32), np.stack(disps))


def _cache_key(source: Any, features: SceneFeatures, model_rate_hz: float) -> str:
    """A key that changes with the source (path, size, mtime, fps, range), the providers, size and model rate."""
    path = Path(source.path)
    stat = path.stat()
    files = sorted(path.iterdir()) if path.is_dir() else [path]
    desc = {"source": str(source), "path": str(path.resolve()), "n": len(files),
            "size": sum(f.stat().st_size for f in files), "mtime": stat.st_mtime_ns,
            "flow": features.flow.config(), "depth": features.depth.config(), "scene_size": list(features.size),
            # the model rate is hashed as "rate": the name is part of the key of the caches already written
            "rate": float(model_rate_hz), "version": 1}
    return hashlib.sha1(json.dumps(desc, sort_keys=True, default=str).encode()).hexdigest()[:16]


def cached_clip(source: Any, features: SceneFeatures, model_rate_hz: float, cache_dir: str | Path | None = None,
              progress: bool = False) -> ClipData:
    """:func:`extract_clip` of ``source`` at ``model_rate_hz``, read from / written to ``cache_dir`` when given.

    The cache file ``<clip>-<key>.npz`` is keyed by the source (path, file sizes, mtime, frame rate and
    range), the flow and disparity providers' configs, the scene size and the model rate, so a changed input
    or provider never reuses a stale cache.
    """
    from xen_core.inputs.video import iter_frames

    if cache_dir is None:
        return extract_clip(source.clip, iter_frames(source, model_rate_hz=model_rate_hz), features, progress)
    cache = Path(cache_dir) / f"{source.clip}-{_cache_key(source, features, model_rate_hz)}.npz"
    if cache.is_file():
        try:
            with np.load(cache) as z:
                return ClipData(source.clip, z["numbers"], z["images"], z["flows"], z["disps"])
        except (OSError, ValueError, KeyError) as e:
            raise XenError(f"{cache}: unreadable feature cache ({e}); delete it") from None
    clip = extract_clip(source.clip, iter_frames(source, model_rate_hz=model_rate_hz), features, progress)
    cache.parent.mkdir(parents=True, exist_ok=True)
    tmp = cache.with_suffix(".tmp.npz")
    np.savez(tmp, numbers=clip.numbers, images=clip.images, flows=clip.flows, disps=clip.disps)
    tmp.replace(cache)
    return clip
