r"""AnoPred baseline (Liu et al. 2018, "Future frame prediction for anomaly detection"), pure PyTorch.

A u-net generator predicts :math:`\hat I_t` from the four preceding RGB frames
:math:`I_{t-4:t-1}` (paper Sec. 6.1), the generator of Liu et al.'s released code:

* 4 levels with ``features_root`` :math:`\cdot (1, 2, 4, 8)` channels (64 .. 512), two 3x3
  convolutions + ReLU per level, 2x2 max pooling down;
* up: a 2x2 stride-2 transposed convolution to half the channels, concatenation with the skip,
  two 3x3 convolutions + ReLU; a last 3x3 convolution to RGB and tanh (frames in [-1, 1]).

At 256x256 with ``features_root = 64`` it has 7.70M parameters and 42.0G MACs (Table 7: 7.7M /
42.2G). The ``edge`` profile (the shipped default) is 128x128 with ``features_root = 16``.

Loss: what we keep of Liu et al.'s objective is the intensity loss :math:`L_{int} = \|\hat I - I\|_2^2`
and the gradient loss :math:`L_{gd}` (:math:`\alpha = 1`), both with weight 1 as in the original
(``xen_core.experts.scene.losses``, the same terms as FFP, averaged over elements). We drop the optical-flow
loss (:math:`\lambda_{op} = 2`: it needs a differentiable flow network, FlowNet; our flow is DIS,
not differentiable) and the adversarial loss (:math:`\lambda_{adv} = 0.05`: a discriminator to train
that the CPU budget here does not allow). Score: :math:`-\mathrm{PSNR} = 10 \log_{10}\mathrm{MSE}` of
:math:`\hat I_t` against :math:`I_t` on [0, 1] images, as ``s^ffp``; the per-pixel squared error map
(mean over the colour channels) is what FOL-Ensemble averages with FOL's object map.

**D-residual** (``residual=True`` in the shipped ``edge`` and ``paper`` profiles; ``docs/baselines.md``): the u-net
predicts a correction of the last past frame, :math:`\hat I_t = \mathrm{clip}_{[-1,1]}(I_{t-1} + g(I_{t-4:t-1}))`,
with the last convolution zero-initialised, so an untrained network *is* the copy of the last frame (the
trivial reference) and training can only move away from it where that helps. Liu et al.'s generator
outputs :math:`\tanh(g)`; trained on minutes of CPU time it never reached the copy's PSNR. A config
without the key keeps the original ``tanh`` output.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn
from torch.nn import functional as F

from xen_core.baselines.profile import profile_row
from xen_core.config import ModelConfig
from xen_core.errors import XenError
from xen_core.experts.scene.losses import gradient_loss, l2_loss

#: Table 7.
PAPER_PARAMS = 7.7e6
PAPER_FLOPS = 42.2e9
#: Liu et al.'s loss weights that we keep (lambda_int, lambda_gd).
LAMBDA_INT = 1.0
LAMBDA_GD = 1.0


@dataclass
class AnoPredConfig(ModelConfig):
    """AnoPred hyperparameters: ``past`` input frames, resolution (H, W), u-net width and depth."""

    past: int = 4
    size: tuple[int, int] = (256, 256)
    features_root: int = 64
    levels: int = 4
    profile: str = "paper"
    #: D-residual: predict I_{t-1} + correction (last conv zero-initialised); False = Liu et al.'s tanh output
    #: (and the meaning of a checkpoint config without the key).
    residual: bool = False


PROFILES = {
    "paper": AnoPredConfig(4, (256, 256), 64, 4, "paper", residual=True),
    "edge": AnoPredConfig(4, (128, 128), 16, 4, "edge", residual=True),
}


def get_profile(name: str) -> AnoPredConfig:
    """A copy of a named profile (``edge`` or ``paper``)."""
    if name not in PROFILES:
        raise XenError(f"unknown anopred profile {name!r}; expected one of {','.join(PROFILES)}")
    return AnoPredConfig.from_dict(PROFILES[name].to_dict())


def _double_conv(a: int, b: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(a, b, 3, padding=1), nn.ReLU(), nn.Conv2d(b, b, 3, padding=1), nn.ReLU())


class UNet(nn.Module):
    """(B, 3 * past, H, W) in [-1, 1] -> predicted frame (B, 3, H, W) in [-1, 1]."""

    def __init__(self, config: AnoPredConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or AnoPredConfig()
        if c.past < 1 or c.levels < 2:
            raise XenError(f"anopred needs past >= 1 and levels >= 2, got {c.past}, {c.levels}")
        div = 2 ** (c.levels - 1)
        if c.size[0] % div or c.size[1] % div:
            raise XenError(f"anopred size {c.size} must be a multiple of {div} per side")
        feats = [c.features_root * 2 ** k for k in range(c.levels)]
        self.down = nn.ModuleList()
        prev = 3 * c.past
        for f in feats:
            self.down.append(_double_conv(prev, f))
            prev = f
        self.upconv = nn.ModuleList()
        self.up = nn.ModuleList()
        for f in reversed(feats[:-1]):
            self.upconv.append(nn.ConvTranspose2d(2 * f, f, 2, stride=2))
            self.up.append(_double_conv(2 * f, f))
        self.out = nn.Conv2d(feats[0], 3, 3, padding=1)
        if c.residual:  # D-residual: an untrained network is the copy of the last past frame
            nn.init.zeros_(self.out.weight)
            nn.init.zeros_(self.out.bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        last = x[:, -3:]
        skips = []
        for k, block in enumerate(self.down):
            x = block(x)
            if k < len(self.down) - 1:
                skips.append(x)
                x = F.max_pool2d(x, 2)
        for upconv, block, skip in zip(self.upconv, self.up, reversed(skips)):
            x = block(torch.cat([skip, upconv(x)], dim=1))
        if self.config.residual:
            return (last + self.out(x)).clamp(-1.0, 1.0)
        return torch.tanh(self.out(x))


def anopred_loss(pred: torch.Tensor, target: torch.Tensor) -> tuple[torch.Tensor, dict[str, float]]:
    """:math:`\\lambda_{int} L_{int} + \\lambda_{gd} L_{gd}` on [-1, 1] frames (Liu et al. eq. 1-2, mean-reduced)."""
    parts = {"l_int": l2_loss(pred, target), "l_gd": gradient_loss(pred, target)}
    return LAMBDA_INT * parts["l_int"] + LAMBDA_GD * parts["l_gd"], {k: float(v.detach()) for k, v in parts.items()}


def error_map(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Per-pixel squared error on [0, 1], mean over RGB: (B, 3, H, W) in [-1, 1] -> (B, H, W)."""
    return (((pred - target) / 2.0) ** 2).mean(1)


def neg_psnr_from_map(err: torch.Tensor) -> torch.Tensor:
    """:math:`10\\log_{10}` of the map's mean (the frame MSE), floored at 1e-10 like ``s^ffp``."""
    return 10.0 * torch.log10(err.flatten(1).mean(1).clamp_min(1e-10))


def describe_profile(name: str) -> dict:
    """Params and MACs of a profile, next to Table 7 (:func:`xen_core.baselines.profile.profile_row`)."""
    cfg = get_profile(name)
    return profile_row("anopred", name, lambda: UNet(cfg), lambda: (torch.zeros(1, 3 * cfg.past, *cfg.size),),
                       (PAPER_PARAMS, PAPER_FLOPS), f"u-net, {cfg.past} RGB frames at {cfg.size[0]}x{cfg.size[1]}, "
                       f"features_root {cfg.features_root}")
