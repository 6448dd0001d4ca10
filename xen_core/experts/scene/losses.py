r"""Losses and scores of the scene expert (Sec. 4.1).

The paper writes its losses as sums over pixels and channels (norms), and weights the terms of
eq. (L_ffp) equally and those of eq. (str-objective) by :math:`\lambda_d`, :math:`\lambda_{tv}`
*on those sums*. Every function takes a ``reduction``:

* ``"sum"``: exactly the paper's formula (the unit tests check it by hand).
* ``"pixel"`` (training default): the same sum divided by the number of pixels :math:`H W` of the
  image and by the batch size. The divisor is one constant for every term, so the paper's relative
  weights are kept (L_of with its 2 flow channels, L_2 and L_grad with their 3 colour channels,
  the 1-channel disparity and the 2-channel flow of L_str keep their channel sums), and the loss does
  not grow with the resolution or the batch.
* ``"none"``: the ``"pixel"`` value of each sample, shape (B,): the per-frame score
  :math:`s^{str}_t = L_{str} / (H W)`, a constant multiple of the paper's score (same ranking).
* ``"mean"``: the mean over *elements* of each term. It changes the paper's weights: in L_str flow
  gets half its weight relative to disparity; in L_ffp L_of gains x1.5 relative to L_2 and L_grad.
  :class:`~xen_core.experts.scene.scorer.SceneScorer` scores a checkpoint whose config has no
  ``loss_reduction`` with it, the scale that checkpoint was calibrated on (``docs/scene.md``).
"""
from __future__ import annotations

import torch
from torch.nn import functional as F

from xen_core.errors import XenError

#: Sec. 6: weight of the disparity terms in eq. (str-objective).
LAMBDA_D = 100.0
#: Sec. 6: weight of the total-variation terms in eq. (str-objective).
LAMBDA_TV = 0.1
#: Reductions the losses accept (see the module docstring).
REDUCTIONS = ("sum", "pixel", "none", "mean")


def _reduce(x: torch.Tensor, reduction: str, pixels: int) -> torch.Tensor:
    """Reduce the per-element terms ``x`` (B, C, H', W') of one loss term.

    Args:
        x: Per-element terms.
        reduction: One of :data:`REDUCTIONS`.
        pixels: :math:`H W` of the *image* (not of ``x``: a difference map has one row or column
            fewer), the common divisor of ``"pixel"`` and ``"none"``.
    """
    if reduction == "sum":
        return x.sum()
    if reduction == "pixel":
        return x.sum() / (x.shape[0] * pixels)
    if reduction == "none":
        return x.flatten(1).sum(1) / pixels
    if reduction == "mean":
        return x.mean()
    raise XenError(f"unknown reduction {reduction!r}; expected one of {','.join(REDUCTIONS)}")


def _pixels(x: torch.Tensor) -> int:
    return int(x.shape[-2] * x.shape[-1])


def l2_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "pixel") -> torch.Tensor:
    """:math:`L_2(\\hat I, I) = \\|\\hat I - I\\|_2^2`."""
    return _reduce((pred - target) ** 2, reduction, _pixels(pred))


def l1_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "pixel") -> torch.Tensor:
    """:math:`L_1(\\tilde s, s) = \\|\\tilde s - s\\|_1`."""
    return _reduce((pred - target).abs(), reduction, _pixels(pred))


def gradient_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "pixel") -> torch.Tensor:
    """eq. (L_grad): :math:`\\sum_{i,j,c} ||\\hat I_{i,j}-\\hat I_{i-1,j}| - |I_{i,j}-I_{i-1,j}|| + (same in j)`.

    Tensors are (B, C, H, W); ``i`` runs over H, ``j`` over W. Differences
    exist for ``i >= 1`` (``j >= 1``) only: no padding. ``"pixel"`` divides both sums by the
    image's :math:`H W`; ``"mean"`` divides each by its own number of terms.
    """
    di = ((pred[..., 1:, :] - pred[..., :-1, :]).abs() - (target[..., 1:, :] - target[..., :-1, :]).abs()).abs()
    dj = ((pred[..., :, 1:] - pred[..., :, :-1]).abs() - (target[..., :, 1:] - target[..., :, :-1]).abs()).abs()
    return _reduce(di, reduction, _pixels(pred)) + _reduce(dj, reduction, _pixels(pred))


def tv_loss(x: torch.Tensor, reduction: str = "pixel") -> torch.Tensor:
    """:math:`L_{tv}(\\tilde s) = \\sum_{i,j,c} (\\tilde s_{i,j,c}-\\tilde s_{i-1,j,c})^2 + (\\tilde s_{i,j,c}-\\tilde s_{i,j-1,c})^2`."""
    di = (x[..., 1:, :] - x[..., :-1, :]) ** 2
    dj = (x[..., :, 1:] - x[..., :, :-1]) ** 2
    return _reduce(di, reduction, _pixels(x)) + _reduce(dj, reduction, _pixels(x))


def smooth_l1_flow_loss(pred: torch.Tensor, target: torch.Tensor, reduction: str = "pixel") -> torch.Tensor:
    """:math:`L_{of}(\\hat f, f) = \\mathrm{smooth}_{L_1}(\\hat f - f)` (beta 1, flows in pixels)."""
    return _reduce(F.smooth_l1_loss(pred, target, reduction="none", beta=1.0), reduction, _pixels(pred))


def ffp_loss(pred_image: torch.Tensor, image: torch.Tensor, pred_flow: torch.Tensor, flow: torch.Tensor,
             reduction: str = "pixel") -> tuple[torch.Tensor, dict[str, float]]:
    """eq. (L_ffp): :math:`L_2 + L_{grad} + L_{of}` with equal weights on the paper's sums; images in [-1, 1].

    Returns:
        The total and its three terms as floats (``l2``, ``grad``, ``of``; summed over the batch
        for ``"none"``).
    """
    parts = {
        "l2": l2_loss(pred_image, image, reduction),
        "grad": gradient_loss(pred_image, image, reduction),
        "of": smooth_l1_flow_loss(pred_flow, flow, reduction),
    }
    total = parts["l2"] + parts["grad"] + parts["of"]
    return total, {k: float(v.detach().sum()) for k, v in parts.items()}


def str_loss(recon: torch.Tensor, target: torch.Tensor, lambda_d: float = LAMBDA_D, lambda_tv: float = LAMBDA_TV,
             reduction: str = "pixel") -> torch.Tensor:
    """eq. (str-objective) on (B, 3, H, W) = [flow (2 ch, px), disparity (1 ch)].

    .. math::
        L_{str} = (\\lambda_d L_1(\\tilde d, d) + L_1(\\tilde{\\hat f}, \\hat f))
                + \\lambda_{tv}(\\lambda_d L_{tv}(\\tilde d) + L_{tv}(\\tilde{\\hat f}))

    :math:`\\lambda_d` weighs the 1-channel disparity terms against the 2-channel flow terms on
    their channel sums, as written (``"pixel"``/``"none"`` divide all four by the same :math:`H W`).
    With ``reduction="none"`` it returns one value per sample: the score :math:`s^{str}_t`.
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
