r"""Conv-AE baseline (Hasan et al. 2016, "Learning temporal regularity in video sequences"), pure PyTorch.

A fully convolutional autoencoder over a temporal stack of :math:`T = 10` frames (paper Sec. 6.1:
"encodes temporally stacked RGB images with convolution layers and decodes the resulting features
with deconvolution layers to reconstruct the input"). The layout is Hasan et al.'s Fig. 2, with RGB
frames as the paper says (the original stacks grayscale frames, 10 channels; here 30):

* encoder: conv1 512 x 11x11 stride 4 - pool 2x2 - conv2 256 x 5x5 - pool 2x2 - conv3 128 x 3x3;
* decoder: deconv1 128 x 3x3 - unpool - deconv2 256 x 3x3 - unpool - deconv3 512 x 5x5 -
  deconv4 3T x 11x11 stride 4 (back to the input size).

Deviations, all named in ``docs/baselines.md``:

* unpooling is a nearest-neighbour 2x upsampling to the pre-pooling size (the original's
  Caffe unpooling has no switches that fit: pool2 sees 256 channels, unpool2 128);
* ReLU after every layer but the last, a sigmoid on the last one (frames are in [0, 1]);
* no weight decay (the toolkit trains every model with Adam without weight decay, Sec. 6).

Loss: the mean squared reconstruction error of the whole stack (Hasan et al.'s Euclidean loss).
Score of frame :math:`t`: the pixel MSE of the reconstruction of frame :math:`t`, the newest frame of
the stack :math:`I_{t-T+1:t}` (so the score is causal), on [0, 1] RGB.

Profiles: ``paper`` (227x227, widths 512/256/128: 11.0M parameters; Table 7: 11.3M) and ``edge``
(128x128, widths 128/64/32: 1.4M parameters, the shipped default; trains in minutes on a CPU).
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn
from torch.nn import functional as F

from xen_core.baselines.profile import profile_row
from xen_core.config import ModelConfig
from xen_core.errors import XenError

#: Table 7.
PAPER_PARAMS = 11.3e6
PAPER_FLOPS = 114.9e9


@dataclass
class ConvAEConfig(ModelConfig):
    """Conv-AE hyperparameters.

    Attributes:
        frames: Temporal stack length T (Hasan et al.: 10).
        size: Input resolution (H, W) (Hasan et al.: 227x227).
        widths: Channels of conv1, conv2, conv3 (decoder mirrors them).
        profile: Name of the profile it came from.
    """

    frames: int = 10
    size: tuple[int, int] = (227, 227)
    widths: tuple[int, int, int] = (512, 256, 128)
    profile: str = "paper"


PROFILES = {
    "paper": ConvAEConfig(10, (227, 227), (512, 256, 128), "paper"),
    "edge": ConvAEConfig(10, (128, 128), (128, 64, 32), "edge"),
}


def get_profile(name: str) -> ConvAEConfig:
    """A copy of a named profile (``edge`` or ``paper``)."""
    if name not in PROFILES:
        raise XenError(f"unknown conv_ae profile {name!r}; expected one of {','.join(PROFILES)}")
    return ConvAEConfig.from_dict(PROFILES[name].to_dict())


class ConvAE(nn.Module):
    """The autoencoder: (B, 3T, H, W) in [0, 1] -> reconstruction (B, 3T, H, W) in [0, 1]."""

    def __init__(self, config: ConvAEConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or ConvAEConfig()
        if c.frames < 1:
            raise XenError(f"conv_ae frames must be >= 1, got {c.frames}")
        if min(c.size) < 43:
            raise XenError(f"conv_ae size {c.size} is too small: needs >= 43 px per side")
        w1, w2, w3 = c.widths
        ch = 3 * c.frames
        self.conv1 = nn.Conv2d(ch, w1, 11, stride=4)
        self.conv2 = nn.Conv2d(w1, w2, 5, padding=2)
        self.conv3 = nn.Conv2d(w2, w3, 3, padding=1)
        self.deconv1 = nn.ConvTranspose2d(w3, w3, 3, padding=1)
        self.deconv2 = nn.ConvTranspose2d(w3, w2, 3, padding=1)
        self.deconv3 = nn.ConvTranspose2d(w2, w1, 5, padding=2)
        self.deconv4 = nn.ConvTranspose2d(w1, ch, 11, stride=4)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h, w = x.shape[-2:]
        e1 = F.relu(self.conv1(x))
        e2 = F.relu(self.conv2(F.max_pool2d(e1, 2)))
        z = F.relu(self.conv3(F.max_pool2d(e2, 2)))
        d = F.relu(self.deconv1(z))
        d = F.relu(self.deconv2(F.interpolate(d, size=e2.shape[-2:], mode="nearest")))  # unpool 2
        d = F.relu(self.deconv3(F.interpolate(d, size=e1.shape[-2:], mode="nearest")))  # unpool 1
        return torch.sigmoid(self.deconv4(d, output_size=[h, w]))


def conv_ae_loss(recon: torch.Tensor, stack: torch.Tensor) -> torch.Tensor:
    """Mean squared reconstruction error of the whole stack (Hasan et al.'s Euclidean loss, averaged)."""
    return ((recon - stack) ** 2).mean()


def frame_scores(recon: torch.Tensor, stack: torch.Tensor) -> torch.Tensor:
    """Per sample: the pixel MSE of the newest frame (the last 3 channels) of the stack, on [0, 1]."""
    return ((recon[:, -3:] - stack[:, -3:]) ** 2).flatten(1).mean(1)


def describe_profile(name: str) -> dict:
    """Params and MACs of a profile, next to Table 7 (:func:`xen_core.baselines.profile.profile_row`)."""
    cfg = get_profile(name)
    return profile_row("conv_ae", name, lambda: ConvAE(cfg), lambda: (torch.zeros(1, 3 * cfg.frames, *cfg.size),),
                       (PAPER_PARAMS, PAPER_FLOPS), f"{cfg.frames} RGB frames at {cfg.size[0]}x{cfg.size[1]}, widths "
                       f"{'/'.join(map(str, cfg.widths))}")
