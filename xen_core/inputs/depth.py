r"""Disparity providers for STR (Sec. 4.1): MiDaS from a local file, or a weight-free substitute.

The paper feeds STR a MiDaS disparity map :math:`d_t` (inverse depth up to
scale) of :math:`I_t`, *without* the usual per-image min-max normalisation:
disparities are clipped at 2000 and divided by that global bound (Sec. 6).
:class:`MiDaSDisparity` does exactly that from a user-provided TorchScript
export of MiDaS.

No monocular-depth weights exist offline here, so the default is
:class:`ExpansionDisparity`, a **deviation from the paper**: the inverse
time-to-contact map computed from the measured optical flow
:math:`f_{t-1}` (from :math:`I_{t-1}` to :math:`I_t`). For a camera translating
with speed :math:`T_z` along its axis towards a surface at depth :math:`Z`,
the image flow is :math:`f(p) = (p - p_{foe})\,T_z/Z` per frame, so its
divergence is

.. math::
    \nabla\cdot f = \partial_x u + \partial_y v = 2\,T_z / Z = 2 / \tau,

with :math:`\tau` the time to contact in frames. :math:`T_z/Z` is an inverse
depth up to a *global* scale (the ego speed), i.e. a disparity in the
paper's sense, and it grows as a preceding object comes close and keeps
getting closer: the cue that Sec. 4.1 motivates STR with. It needs no focus
of expansion, and it is invariant to the anisotropic 384x672 -> 256x256
resize (each flow component is scaled with its own axis). We take the
divergence of the Gaussian-smoothed flow (derivative-of-Gaussian filters,
``sigma`` pixels of the 256x256 grid), keep the positive part (approaching
surfaces; a disparity is not negative) and, as the paper does with MiDaS,
clip at a global bound and divide by it, with no per-image normalisation.

Its limits: it is zero where nothing moves relative to the camera (a
stopped car sees no disparity), rotation and independent motion add to it,
and it inherits the noise of the flow.

Every provider has ``name``, ``config()`` and ``compute(rgb, flow) -> float32
(H, W)`` in [0, 1] at the scene size, where ``flow`` is :math:`f_{t-1}` at the
scene size in pixels (``None`` for the first frame of a clip; MiDaS ignores it).
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import cv2
import numpy as np
from scipy import ndimage

from xen_core.errors import XenError

#: Sec. 6: MiDaS disparities are clipped at 2000 and divided by it.
MIDAS_CLIP = 2000.0
#: Global bound of the inverse time-to-contact, per frame at the model rate:
#: 1/tau = 0.5 per frame is a time to contact of 2 frames (0.2 s at 10 Hz).
#: Chosen on the normal-driving data (DIS fast, 10 Hz): the per-clip 99th
#: percentiles of 1/tau are 0.01-0.33 and the 99.9th 0.10-0.80 (docs/scene.md),
#: so the bound clips about 0.1% of normal pixels and keeps the range for
#: approaching objects.
EXPANSION_BOUND = 0.5


@runtime_checkable
class DepthProvider(Protocol):
    """What STR needs from a disparity source."""

    name: str

    def compute(self, rgb: np.ndarray, flow: np.ndarray | None, size: tuple[int, int]) -> np.ndarray:
        """Normalised disparity, float32 (size) in [0, 1]."""
        ...

    def config(self) -> dict[str, Any]:
        ...


def _gaussian_kernels(sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """A unit-sum Gaussian and its derivative, truncated at 4 sigma; the derivative is
    normalised so that it returns exactly 1 on the ramp x (exact on linear fields)."""
    r = max(1, int(math.ceil(4.0 * sigma)))
    x = np.arange(-r, r + 1, dtype=np.float64)
    g = np.exp(-0.5 * (x / sigma) ** 2)
    g /= g.sum()
    dg = x * g  # correlation kernel (odd): sum_j dg[j] f(i + x_j) estimates f'(i)
    dg /= np.sum(dg * x)  # exactly 1 on the ramp f(x) = x
    return g, dg


def flow_divergence(flow: np.ndarray, sigma: float = 4.0) -> np.ndarray:
    """Divergence :math:`\\partial_x u + \\partial_y v` of a (H, W, 2) flow, smoothed at ``sigma`` pixels.

    Derivative-of-Gaussian filters (separable: derivative along one axis,
    smoothing along the other), nearest-edge extension, in float32 (measured: 5x quicker than the
    float64 filtering; they differ by float32 rounding, < 1e-6 absolute on divergences up to ~4 of
    real DIS flows; ``docs/runtime.md``). OpenCV's ``sepFilter2D`` (a correlation; ``BORDER_REPLICATE`` is scipy's
    ``mode="nearest"``) computes what :func:`flow_divergence_scipy` does.
    """
    g, dg = (k.astype(np.float32) for k in _gaussian_kernels(float(sigma)))
    u = np.ascontiguousarray(flow[..., 0], dtype=np.float32)
    v = np.ascontiguousarray(flow[..., 1], dtype=np.float32)
    du_dx = cv2.sepFilter2D(u, cv2.CV_32F, dg, g, borderType=cv2.BORDER_REPLICATE)  # kernelX = d/dx, kernelY = smooth
    dv_dy = cv2.sepFilter2D(v, cv2.CV_32F, g, dg, borderType=cv2.BORDER_REPLICATE)
    return du_dx + dv_dy


def flow_divergence_scipy(flow: np.ndarray, sigma: float = 4.0) -> np.ndarray:
    """Reference of :func:`flow_divergence` with ``scipy.ndimage.correlate1d`` (the original implementation)."""
    g, dg = _gaussian_kernels(float(sigma))
    u = flow[..., 0].astype(np.float64)
    v = flow[..., 1].astype(np.float64)
    du_dx = ndimage.correlate1d(ndimage.correlate1d(u, dg, axis=1, mode="nearest"), g, axis=0, mode="nearest")
    dv_dy = ndimage.correlate1d(ndimage.correlate1d(v, dg, axis=0, mode="nearest"), g, axis=1, mode="nearest")
    return (du_dx + dv_dy).astype(np.float32)


class ExpansionDisparity:
    """Weight-free disparity substitute: the inverse time-to-contact :math:`\\nabla\\cdot f / 2` (see module).

    Args:
        sigma: Smoothing of the flow before differentiation, pixels of the scene grid.
        bound: Global clip bound of :math:`1/\\tau` (per frame); the output is ``clip(1/tau, 0, bound) / bound``.
    """

    name = "expansion"

    def __init__(self, sigma: float = 4.0, bound: float = EXPANSION_BOUND) -> None:
        if not sigma > 0 or not bound > 0:
            raise XenError(f"expansion disparity needs sigma > 0 and bound > 0, got {sigma}, {bound}")
        self.sigma, self.bound = float(sigma), float(bound)

    def inverse_ttc(self, flow: np.ndarray) -> np.ndarray:
        """:math:`1/\\tau = \\nabla\\cdot f / 2` per frame, unclipped."""
        return 0.5 * flow_divergence(flow, self.sigma)

    def compute(self, rgb: np.ndarray, flow: np.ndarray | None, size: tuple[int, int]) -> np.ndarray:
        if flow is None:
            return np.zeros(size, np.float32)
        if flow.shape[:2] != tuple(size):
            raise XenError(f"expansion disparity: flow is {flow.shape[:2]}, expected the scene size {tuple(size)}")
        return (np.clip(self.inverse_ttc(flow), 0.0, self.bound) / self.bound).astype(np.float32)

    def config(self) -> dict[str, Any]:
        return {"name": "expansion", "sigma": self.sigma, "bound": self.bound}


class MiDaSDisparity:
    """MiDaS disparity from a local TorchScript file (``torch.jit.save`` of a traced MiDaS) or a
    ``torch.export`` archive (``.pt2``).

    The input image is resized to ``net_size``, normalised (``imagenet``
    mean/std for MiDaS v2.1, ``half`` = (x - 0.5)/0.5 for DPT models), the
    output disparity is resized to the scene size, clipped at ``clip`` (2000,
    Sec. 6) and divided by it: no per-image min-max.

    Args:
        weights: TorchScript ``.pt`` or ``torch.export`` ``.pt2`` file. (A pickled ``nn.Module``
            is refused: loading it could run code.)
        net_size: Network input (H, W), multiples of 32.
        normalize: ``imagenet`` or ``half``.
        clip: Global disparity bound.
    """

    name = "midas"
    _NORM = {"imagenet": ((0.485, 0.456, 0.406), (0.229, 0.224, 0.225)), "half": ((0.5,) * 3, (0.5,) * 3)}

    def __init__(self, weights: str | Path, net_size: tuple[int, int] = (384, 672), normalize: str = "imagenet",
                 clip: float = MIDAS_CLIP) -> None:
        import torch

        path = Path(weights)
        if not path.is_file():
            raise XenError(f"{path}: no such MiDaS weights file")
        if normalize not in self._NORM:
            raise XenError(f"unknown MiDaS normalisation {normalize!r}; expected imagenet or half")
        try:
            if path.suffix == ".pt2":  # torch.export archive
                self.model = torch.export.load(str(path)).module()
            else:
                with warnings.catch_warnings():  # torch.jit is deprecated in torch >= 2.9 but still loads
                    warnings.simplefilter("ignore", DeprecationWarning)
                    self.model = torch.jit.load(str(path), map_location="cpu").eval()
        except Exception as e:
            raise XenError(f"{path}: not a TorchScript (.pt) or torch.export (.pt2) MiDaS model "
                           f"({type(e).__name__}: {str(e).splitlines()[0][:160]})") from None
        self.torch = torch
        self.weights, self.net_size, self.normalize, self.clip = str(path), (int(net_size[0]), int(net_size[1])), normalize, float(clip)
        mean, std = self._NORM[normalize]
        self._mean = torch.tensor(mean).view(1, 3, 1, 1)
        self._std = torch.tensor(std).view(1, 3, 1, 1)

    def raw(self, rgb: np.ndarray) -> np.ndarray:
        """The network's disparity at ``net_size``, before clipping."""
        img = cv2.resize(rgb, (self.net_size[1], self.net_size[0]), interpolation=cv2.INTER_AREA)
        x = self.torch.from_numpy(img).permute(2, 0, 1).float().unsqueeze(0) / 255.0
        with self.torch.inference_mode():
            out = self.model((x - self._mean) / self._std)
        out = out.reshape(out.shape[-2], out.shape[-1])
        return out.numpy().astype(np.float32)

    def compute(self, rgb: np.ndarray, flow: np.ndarray | None, size: tuple[int, int]) -> np.ndarray:
        d = cv2.resize(self.raw(rgb), (size[1], size[0]), interpolation=cv2.INTER_LINEAR)
        return (np.clip(d, 0.0, self.clip) / self.clip).astype(np.float32)  # Sec. 6: clip at 2000, global bound

    def config(self) -> dict[str, Any]:
        return {"name": "midas", "weights": self.weights, "net_size": list(self.net_size),
                "normalize": self.normalize, "clip": self.clip}


def make_depth_provider(cfg: dict[str, Any] | None = None, weights: str | Path | None = None) -> DepthProvider:
    """Build a provider from its ``config()`` dict (default: :class:`ExpansionDisparity`).

    Args:
        cfg: ``{"name": "expansion", ...}`` or ``{"name": "midas", "weights": ...}``.
        weights: Overrides the MiDaS weights path of ``cfg``.
    """
    cfg = dict(cfg or {"name": "expansion"})
    name = cfg.get("name", "expansion")
    if name == "expansion":
        return ExpansionDisparity(float(cfg.get("sigma", 4.0)), float(cfg.get("bound", EXPANSION_BOUND)))
    if name == "midas":
        w = weights or cfg.get("weights")
        if not w:
            raise XenError("the MiDaS disparity provider needs a local TorchScript file (--midas-weights)")
        return MiDaSDisparity(w, tuple(cfg.get("net_size", (384, 672))), cfg.get("normalize", "imagenet"),
                              float(cfg.get("clip", MIDAS_CLIP)))
    raise XenError(f"unknown depth provider {name!r}; expected expansion or midas")
