"""Optical-flow providers (Sec. 4.1): OpenCV DIS by default, RAFT from a local file optionally.

The paper runs RAFT at 384x672 and resizes the flow to 256x256 for the scene
networks, scaling each component by the resize ratio (endnote 1). No RAFT
weights exist offline here, so the default provider is OpenCV's DIS optical
flow (no weights), run at the same 384x672 working resolution. This is a
deviation from the paper and is named as such in the config and README.

Every provider has ``name``, ``size`` (its working resolution), ``config()``
(a JSON-able dict that :func:`make_flow_provider` turns back into the
provider) and ``compute(prev_rgb, rgb)``: the flow from ``prev_rgb`` to
``rgb`` as float32 (H, W, 2) in pixels of the working resolution, u (x) first.
The built-in providers also split ``compute`` into ``prepare(rgb)`` (resize
and convert one frame) and ``between(prev, cur)``, so that a stream prepares
each frame once instead of twice (same flow, bit for bit).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import cv2
import numpy as np

from xen_core.errors import XenError

#: Working resolution (H, W) of the flow estimator, as in the paper.
FLOW_SIZE = (384, 672)

_DIS_PRESETS = {
    "ultrafast": cv2.DISOPTICAL_FLOW_PRESET_ULTRAFAST,
    "fast": cv2.DISOPTICAL_FLOW_PRESET_FAST,
    "medium": cv2.DISOPTICAL_FLOW_PRESET_MEDIUM,
}


@runtime_checkable
class FlowProvider(Protocol):
    """What the scene expert needs from an optical-flow estimator."""

    name: str
    size: tuple[int, int]

    def compute(self, prev_rgb: np.ndarray, rgb: np.ndarray) -> np.ndarray:
        """Flow from ``prev_rgb`` to ``rgb``: float32 (H, W, 2) in pixels at ``size``."""
        ...

    def config(self) -> dict[str, Any]:
        """A JSON-able description that :func:`make_flow_provider` rebuilds the provider from."""
        ...


def resize_flow(flow: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Resize a flow field (H, W, 2) to ``size`` = (H', W'), scaling u by W'/W and v by H'/H (the same array
    when it already has that size)."""
    h, w = flow.shape[:2]
    if (h, w) == tuple(size):
        return flow
    out = cv2.resize(flow, (size[1], size[0]), interpolation=cv2.INTER_LINEAR)
    out[..., 0] *= size[1] / w
    out[..., 1] *= size[0] / h
    return out


def _check_rgb(rgb: np.ndarray, what: str = "frame") -> None:
    if not isinstance(rgb, np.ndarray) or rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        shape = getattr(rgb, "shape", None)
        dtype = getattr(rgb, "dtype", type(rgb).__name__)
        raise XenError(f"{what} must be an RGB uint8 HxWx3 array, got shape {shape} dtype {dtype}")
    if rgb.shape[0] < 8 or rgb.shape[1] < 8:
        raise XenError(f"{what} is too small ({rgb.shape[1]}x{rgb.shape[0]})")


class DISFlow:
    """OpenCV DIS optical flow between two RGB frames at :data:`FLOW_SIZE`.

    Args:
        preset: ``ultrafast``, ``fast`` or ``medium``.
        size: Working resolution (H, W).
    """

    name = "dis"

    def __init__(self, preset: str = "fast", size: tuple[int, int] = FLOW_SIZE) -> None:
        if preset not in _DIS_PRESETS:
            raise XenError(f"unknown DIS preset {preset!r}; expected one of {','.join(_DIS_PRESETS)}")
        self.preset, self.size = preset, (int(size[0]), int(size[1]))
        self._dis = cv2.DISOpticalFlow_create(_DIS_PRESETS[preset])

    def prepare(self, rgb: np.ndarray) -> np.ndarray:
        """The estimator's input for one frame (grey at the working resolution); a stream prepares
        each frame once and passes it to :meth:`between` twice (as ``cur``, then as ``prev``). A frame already
        at the working size is not resized."""
        img = rgb if rgb.shape[:2] == self.size else cv2.resize(rgb, (self.size[1], self.size[0]),
                                                                 interpolation=cv2.INTER_AREA)
        return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY) if img.ndim == 3 else img

    def between(self, prev: np.ndarray, cur: np.ndarray) -> np.ndarray:
        """Flow between two :meth:`prepare` outputs: float32 (H, W, 2) pixels of the working resolution."""
        flow = self._dis.calc(prev, cur, None)
        return flow if flow.dtype == np.float32 else flow.astype(np.float32)

    def compute(self, prev_rgb: np.ndarray, rgb: np.ndarray) -> np.ndarray:
        """Flow from ``prev_rgb`` to ``rgb``: float32 (H, W, 2) in pixels of the working resolution."""
        return self.between(self.prepare(prev_rgb), self.prepare(rgb))

    def config(self) -> dict[str, Any]:
        return {"name": "dis", "preset": self.preset, "size": list(self.size)}


class RAFTFlow:
    """RAFT (torchvision's implementation) from a local weights file, at :data:`FLOW_SIZE`.

    Nothing is downloaded: the model is built with ``weights=None`` and the
    state dict is read from ``weights`` (a torchvision-format RAFT state dict,
    e.g. ``torch.save(raft_large(weights=Raft_Large_Weights.DEFAULT).state_dict(), path)``
    done once on a machine with internet access).

    Args:
        weights: Path of the state dict.
        small: ``raft_small`` instead of ``raft_large``.
        iters: Number of flow updates (torchvision's default is 12).
        size: Working resolution (H, W), multiples of 8.
    """

    name = "raft"

    def __init__(self, weights: str | Path, small: bool = False, iters: int = 12,
                 size: tuple[int, int] = FLOW_SIZE) -> None:
        try:
            import torch
            from torchvision.models.optical_flow import raft_large, raft_small
        except ImportError:
            raise XenError("the RAFT flow provider needs torchvision (pip install torchvision); "
                           "the default DIS provider needs nothing") from None
        path = Path(weights)
        if not path.is_file():
            raise XenError(f"{path}: no such RAFT weights file")
        if size[0] % 8 or size[1] % 8:
            raise XenError(f"RAFT working size must be multiples of 8, got {size}")
        self.torch = torch
        self.weights, self.small, self.iters, self.size = str(path), bool(small), int(iters), (int(size[0]), int(size[1]))
        model = (raft_small if small else raft_large)(weights=None, progress=False)
        try:
            sd = torch.load(path, map_location="cpu", weights_only=True)
            if isinstance(sd, dict) and isinstance(sd.get("state_dict"), dict):
                sd = sd["state_dict"]
            sd = {k.removeprefix("module."): v for k, v in sd.items()}
            model.load_state_dict(sd)
        except Exception as e:  # a foreign or truncated file
            raise XenError(f"{path}: not a torchvision RAFT{'-small' if small else ''} state dict "
                           f"({type(e).__name__}: {str(e).splitlines()[0][:160]})") from None
        self.model = model.eval()

    def prepare(self, rgb: np.ndarray):
        """The network input of one frame: (1, 3, H, W) in [-1, 1] at the working resolution."""
        img = cv2.resize(rgb, (self.size[1], self.size[0]), interpolation=cv2.INTER_AREA)
        t = self.torch.from_numpy(img).permute(2, 0, 1).float().unsqueeze(0)
        return t / 127.5 - 1.0  # torchvision's RAFT expects [-1, 1]

    def between(self, prev, cur) -> np.ndarray:
        """Flow between two :meth:`prepare` outputs: float32 (H, W, 2) pixels of the working resolution."""
        with self.torch.inference_mode():
            flows = self.model(prev, cur, num_flow_updates=self.iters)
        return flows[-1][0].permute(1, 2, 0).numpy().astype(np.float32)

    def compute(self, prev_rgb: np.ndarray, rgb: np.ndarray) -> np.ndarray:
        return self.between(self.prepare(prev_rgb), self.prepare(rgb))

    def config(self) -> dict[str, Any]:
        return {"name": "raft", "weights": self.weights, "small": self.small, "iters": self.iters,
                "size": list(self.size)}


class FlowStream:
    """The one "flow from the previous frame" of xen: ``update(rgb)`` -> the flow from the last frame that had
    an image to this one (None on the first), in pixels of the provider's working resolution.

    Each frame is prepared for the provider once (``prepare`` / ``between`` when it has them). A frame
    without an image (None) gives None and leaves the previous image in place.
    """

    def __init__(self, provider: FlowProvider) -> None:
        self.provider = provider
        self._prepare = getattr(provider, "prepare", None)
        self.reset()

    def reset(self) -> None:
        """Start a new clip: forget the previous frame."""
        self._prev: Any = None

    def update(self, rgb: np.ndarray | None) -> np.ndarray | None:
        """The flow from the previous image to ``rgb``, or None (first frame, or no image)."""
        if rgb is None:
            return None
        cur = self._prepare(rgb) if self._prepare is not None else rgb
        flow = None
        if self._prev is not None:
            flow = self.provider.between(self._prev, cur) if self._prepare is not None \
                else self.provider.compute(self._prev, rgb)
        self._prev = cur
        return flow


def make_flow_provider(cfg: dict[str, Any] | None = None, weights: str | Path | None = None) -> FlowProvider:
    """Build a provider from its ``config()`` dict (default: DIS ``fast``).

    Args:
        cfg: ``{"name": "dis", "preset": ...}`` or ``{"name": "raft", "weights": ..., ...}``.
        weights: Overrides the RAFT weights path of ``cfg`` (a checkpoint trained
            with RAFT records the path it was trained with; pass the local one).
    """
    cfg = dict(cfg or {"name": "dis", "preset": "fast"})
    name = cfg.get("name", "dis")
    size = tuple(cfg.get("size", FLOW_SIZE))
    if name == "dis":
        return DISFlow(cfg.get("preset", "fast"), size)
    if name == "raft":
        w = weights or cfg.get("weights")
        if not w:
            raise XenError("the RAFT flow provider needs a local weights file (--raft-weights)")
        return RAFTFlow(w, bool(cfg.get("small", False)), int(cfg.get("iters", 12)), size)
    raise XenError(f"unknown flow provider {name!r}; expected dis or raft")
