r"""Losses and scores of the scene expert (Sec. 4.1).

The paper writes its losses as sums over pixels and channels (norms). With
``reduction="sum"`` these functions compute exactly those formulas (the unit
tests check them against hand-computed values). Training and scoring use
``reduction="mean"``, the sum divided by the number of elements: the relative
weights of the three FFP terms stay equal, as the paper chooses, and they no
longer depend on the resolution or batch size.
"""
from __future__ import annotations

import torch
from torch.nn import functional as F

from xen_core.errors import XenError

#: Sec. 6: weight of the disparity terms in eq. (str-objective).
LAMBDA_D = 100.0
#: Sec. 6: weight of the total-variation terms in eq. (str-objective).
LAMBDA_TV = 0.1


def _reduce(x: torch.Tensor, reduction: str) -> torch.Tensor:
    if reduction == "sum":
        return x.sum()
    if reduction == "mean":
        return x.mean()
    if reduction == "none":  # per sample: sum over all but the batch dim, divided by its size
        return x.flatten(1).mean(1)
    raise XenError(f"unknown reduction {reduction!r}")


def l2_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "mean") -> torch.Tensor:
    """:math:`L_2(\\hat I, I) = \\|\\hat I - I\\|_2^2`."""
    return _reduce((pred - target) ** 2, reduction)


def l1_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "mean") -> torch.Tensor:
    """:math:`L_1(\\tilde s, s) = \\|\\tilde s - s\\|_1`."""
    return _reduce((pred - target).abs(), reduction)


def gradient_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "mean") -> torch.Tensor:
    """eq. (L_grad): :math:`\\sum_{i,j,c} ||\\hat I_{i,j}-\\hat I_{i-1,j}| - |I_{i,j}-I_{i-1,j}|| + (same in j)`.

    Tensors are (B, C, H, W); ``i`` runs over H, ``j`` over W. Differences
    exist for ``i >= 1`` (``j >= 1``) only: no padding. With ``"mean"`` the
    two sums are each divided by their number of terms, then added.
    """
    di = ((pred[..., 1:, :] - pred[..., :-1, :]).abs() - (target[..., 1:, :] - target[..., :-1, :]).abs()).abs()
    dj = ((pred[..., :, 1:] - pred[..., :, :-1]).abs() - (target[..., :, 1:] - target[..., :, :-1]).abs()).abs()
    return _reduce(di, reduction) + _reduce(dj, reduction)


def tv_loss(x: torch.Tensor, reduction: str = "mean") -> torch.Tensor:
    """:math:`L_{tv}(\\tilde s) = \\sum_{i,j,c} (\\tilde s_{i,j,c}-\\tilde s_{i-1,j,c})^2 + (\\tilde s_{i,j,c}-\\tilde s_{i,j-1,c})^2`."""
    di = (x[..., 1:, :] - x[..., :-1, :]) ** 2
    dj = (x[..., :, 1:] - x[..., :, :-1]) ** 2
    return _reduce(di, reduction) + _reduce(dj, reduction)


def smooth_l1_flow_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "mean") -> torch.Tensor:
    """:math:`L_{of}(\\hat f, f) = \\mathrm{smooth}_{L_1}(\\hat f - f)` (beta 1, flows in pixels)."""
    return _reduce(F.smooth_l1_loss(pred, target, reduction="none", beta=1.0), reduction)


def ffp_loss(pred_image: torch.Tensor, image: torch.Tensor, pred_flow: torch.Tensor, flow: torch.Tensor,
             reduction: str = "mean") -> tuple[torch.Tensor, dict[str, float]]:
    """eq. (L_ffp): :math:`L_2 + L_{grad} + L_{of}` with equal weights; images in [-1, 1]."""
    parts = {
        "l2": l2_loss(pred_image, image, reduction),
        "grad": gradient_loss(pred_image, image, reduction),
        "of": smooth_l1_flow_loss(pred_flow, flow, reduction),
    }
    total = parts["l2"] + parts["grad"] + parts["of"]
    return total, {k: float(v.detach().sum()) for k, v in parts.items()}


def str_loss(recon: torch.Tensor, target: torch.Tensor, lambda_d: float = LAMBDA_D, lambda_tv: float = LAMBDA_TV,
             reduction: str = "mean") -> torch.Tensor:
    """eq. (str-objective) on (B, 3, H, W) = [flow (2 ch, px), disparity (1 ch)].

    .. math::
        L_{str} = (\\lambda_d L_1(\\tilde d, d) + L_1(\\tilde{\\hat f}, \\hat f))
                + \\lambda_{tv}(\\lambda_d L_{tv}(\\tilde d) + L_{tv}(\\tilde{\\hat f}))

    With ``reduction="none"`` it returns one value per sample: the score
    :math:`s^{str}_t`.
    """
    f_rec, d_rec = recon[:, :2], recon[:, 2:]
    f, d = target[:, :2], target[:, 2:]
    return (lambda_d * l1_loss(d_rec, d, reduction) + l1_loss(f_rec, f, reduction)
            + lambda_tv * (lambda_d * tv_loss(d_rec, reduction) + tv_loss(f_rec, reduction)))


def neg_psnr(pred01: torch.Tensor, target01: torch.Tensor) -> torch.Tensor:
    """eq. (s_ffp): :math:`-\\mathrm{PSNR} = 10\\log_{10}(\\frac1M\\|\\hat I - I\\|_2^2)` per sample.

    Images are in [0, 1], (B, C, H, W); the mean runs over all pixels and
    channels. A perfect prediction gives -inf; we floor the MSE at 1e-10
    (-100 dB) so that the score stays finite.
    """
    mse = ((pred01 - target01) ** 2).flatten(1).mean(1)
    return 10.0 * torch.log10(mse.clamp_min(1e-10))
