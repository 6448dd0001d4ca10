r"""The scene expert's networks (Sec. 4.1): OFP u-net, FFP and the STR autoencoder, in pure torch.

* **OFP** (optical flow prediction, Fig. 3): a u-net over the :math:`T_{ffp}-1 = 3`
  past flows :math:`f_{t-3:t-1}` (6 channels, pixels at 256x256) that predicts the
  current flow :math:`\hat f_t` (2 channels). Each level is two 3x3 convolutions with
  padding 1 (so resolutions stay fixed, no cropping), 2x2 max pooling down and a
  2x2 stride-2 up-convolution up, as in the u-net paper.
* **FFP** (future frame prediction, Fig. 4): ``[I_t, \hat f_t]`` (5 channels) ->
  conv -> 2 residual blocks -> conv -> tanh, all at 256x256; images in [-1, 1].
* **STR** (spatio-temporal reconstruction, Fig. 5): a convolutional autoencoder
  (after Conv-AE) on ``[\hat f_t, d_t]`` (3 channels). The encoder narrows to a
  bottleneck with the fewest channels at the lowest resolution; each
  deconvolution of Conv-AE is replaced by nearest-neighbour upsampling followed
  by two convolutions (against checkerboard artefacts). Padding 1 everywhere.

The figures with the channel widths are not available, so the widths are
profiles (:data:`PROFILES`); see ``docs/scene.md`` for how ``paper`` was sized
against Table 7.

**D-residual** (``residual=True``, the training default and every shipped checkpoint; a config without
the key keeps the original meaning): OFP predicts a correction of the last past flow,
:math:`\hat f_t = f_{t-1} + g(f_{t-3:t-1})`, and FFP a correction of :math:`I_t` backward-warped by
:math:`\hat f_t` (:func:`backward_warp`: the paper motivates FFP as "shifting pixels" by the flow),
:math:`\hat I_{t+1} = \mathrm{clip}_{[-1,1]}(W(I_t, \hat f_t) + h(I_t, \hat f_t))`, instead of
:math:`\tanh(h)`. Both last convolutions are zero-initialised, so an untrained scene expert predicts the
last flow and the warped last frame: trained from there it can only improve on those references.

Flow inputs are in pixels of the 256x256 grid, as the paper feeds them. The
networks divide them by a fixed ``flow_scale`` on the way in (and OFP/STR
multiply their flow outputs by it on the way out): a constant
re-parameterisation that keeps the first activations of order one without
touching the units of the losses or scores.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import torch
from torch import nn
from torch.nn import functional as F

from xen_core.complexity import count_macs_both, count_params
from xen_core.config import ModelConfig
from xen_core.errors import XenError

#: T_ffp of the paper: the number of past images used for prediction (Sec. 4.1).
T_FFP = 4
#: Resolution (H, W) of every scene-network feature map at level 0 (Sec. 4.1).
SCENE_SIZE = (256, 256)


def _conv(cin: int, cout: int, relu: bool = True) -> nn.Sequential | nn.Conv2d:
    conv = nn.Conv2d(cin, cout, 3, padding=1)
    return nn.Sequential(conv, nn.ReLU(inplace=True)) if relu else conv


class OFP(nn.Module):
    """U-net predicting :math:`\\hat f_t` from :math:`f_{t-T_{ffp}+1:t-1}`.

    Args:
        widths: Channels per level, top to bottom (``len(widths) - 1`` poolings).
        t_ffp: :math:`T_{ffp}`; the input has ``2 (t_ffp - 1)`` channels.
        flow_scale: Fixed input/output scaling of flows (pixels).
    """

    def __init__(self, widths: tuple[int, ...], t_ffp: int = T_FFP, flow_scale: float = 10.0,
                 residual: bool = False) -> None:
        super().__init__()
        self.flow_scale = float(flow_scale)
        self.residual = bool(residual)
        cin = 2 * (t_ffp - 1)
        self.down = nn.ModuleList()
        for w in widths:
            self.down.append(nn.Sequential(_conv(cin, w), _conv(w, w)))
            cin = w
        self.up = nn.ModuleList()
        self.dec = nn.ModuleList()
        for w in reversed(widths[:-1]):
            self.up.append(nn.ConvTranspose2d(cin, w, 2, stride=2))
            self.dec.append(nn.Sequential(_conv(2 * w, w), _conv(w, w)))
            cin = w
        self.out = _conv(cin, 2, relu=False)
        if self.residual:  # D-residual: an untrained OFP predicts the last past flow
            nn.init.zeros_(self.out.weight)
            nn.init.zeros_(self.out.bias)

    def forward(self, flows: torch.Tensor) -> torch.Tensor:
        """``flows`` (B, 2(T-1), H, W) in pixels, oldest first -> :math:`\\hat f_t` (B, 2, H, W) in pixels."""
        return self.unet(flows, lambda dec, skip, up: dec(torch.cat([skip, up], dim=1)))

    def unet(self, flows: torch.Tensor, decode) -> torch.Tensor:
        """:meth:`forward` with its decoder step ``decode(dec, skip, upsampled)`` given (the export runs one
        without ``Concat``: :mod:`xen_core.experts.scene.export`)."""
        x = flows / self.flow_scale
        skips = []
        for i, block in enumerate(self.down):
            if i:
                x = F.max_pool2d(x, 2)
            x = block(x)
            skips.append(x)
        for up, dec, skip in zip(self.up, self.dec, reversed(skips[:-1])):
            x = decode(dec, skip, up(x))
        out = self.out(x) * self.flow_scale
        return flows[:, -2:] + out if self.residual else out


class ResBlock(nn.Module):
    """conv-ReLU-conv plus identity, then ReLU (a residual convolution block)."""

    def __init__(self, width: int) -> None:
        super().__init__()
        self.c1 = _conv(width, width)
        self.c2 = _conv(width, width, relu=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(x + self.c2(self.c1(x)))


def backward_warp(image: torch.Tensor, flow: torch.Tensor) -> torch.Tensor:
    """``image`` (B, C, H, W) shifted by ``flow`` (B, 2, H, W), pixels, u first: ``out(p) = image(p - flow(p))``.

    With :math:`f_t` the flow from :math:`I_t` to :math:`I_{t+1}` this is the usual backward-warp estimate
    of :math:`I_{t+1}` (exact for a locally constant flow): bilinear sampling, the border replicated.
    """
    b, _, h, w = image.shape
    ys = torch.arange(h, dtype=image.dtype, device=image.device).view(1, h, 1)
    xs = torch.arange(w, dtype=image.dtype, device=image.device).view(1, 1, w)
    gx = (xs - flow[:, 0]) * (2.0 / max(w - 1, 1)) - 1.0
    gy = (ys - flow[:, 1]) * (2.0 / max(h - 1, 1)) - 1.0
    grid = torch.stack([gx, gy], dim=-1)
    return F.grid_sample(image, grid, mode="bilinear", padding_mode="border", align_corners=True)


class FFP(nn.Module):
    """Future frame prediction: ``[I_t, \\hat f_t]`` -> :math:`\\hat I_{t+1}` in [-1, 1].

    Args:
        width: Filters of the first conv and of the residual blocks.
        flow_scale: Fixed scaling of the input flow.
        residual: D-residual: the output is a correction of :math:`I_t` warped by :math:`\\hat f_t`
            (last conv zero-initialised), clipped to [-1, 1]; False: ``tanh`` of the output (the paper).
    """

    def __init__(self, width: int, flow_scale: float = 10.0, residual: bool = False) -> None:
        super().__init__()
        self.flow_scale = float(flow_scale)
        self.residual = bool(residual)
        self.inp = _conv(3 + 2, width)
        self.res = nn.Sequential(ResBlock(width), ResBlock(width))
        self.out = _conv(width, 3, relu=False)
        if self.residual:  # an untrained FFP is the warped copy of I_t
            nn.init.zeros_(self.out.weight)
            nn.init.zeros_(self.out.bias)

    def forward(self, image: torch.Tensor, flow: torch.Tensor) -> torch.Tensor:
        """``image`` (B, 3, H, W) in [-1, 1], ``flow`` (B, 2, H, W) pixels -> (B, 3, H, W) in [-1, 1]."""
        x = torch.cat([image, flow / self.flow_scale], dim=1)
        h = self.out(self.res(self.inp(x)))
        if self.residual:
            return (backward_warp(image, flow) + h).clamp(-1.0, 1.0)
        return torch.tanh(h)


class STR(nn.Module):
    """Conv autoencoder reconstructing ``[\\hat f_t, d_t]``.

    Args:
        widths: Encoder channels, one conv + 2x2 max pool per entry; the last is
            the bottleneck (fewest channels, lowest resolution). The decoder
            mirrors it with nearest-neighbour x2 upsampling + two convs per level.
        flow_scale: Fixed scaling of the flow channels.
    """

    def __init__(self, widths: tuple[int, ...], flow_scale: float = 10.0) -> None:
        super().__init__()
        self.flow_scale = float(flow_scale)
        enc = []
        cin = 3
        for w in widths:
            enc.append(_conv(cin, w))
            cin = w
        self.enc = nn.ModuleList(enc)
        dec = []
        for w in list(reversed(widths[:-1])) + [widths[0]]:
            dec.append(nn.Sequential(_conv(cin, w), _conv(w, w)))
            cin = w
        self.dec = nn.ModuleList(dec)
        self.out = _conv(cin, 3, relu=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """``x`` (B, 3, H, W) = [flow px (2), disparity (1)] -> its reconstruction, same units."""
        scale = x.new_tensor([self.flow_scale, self.flow_scale, 1.0]).view(1, 3, 1, 1)
        h = x / scale
        for conv in self.enc:
            h = F.max_pool2d(conv(h), 2)
        for dec in self.dec:
            h = dec(F.interpolate(h, scale_factor=2, mode="nearest"))
        return self.out(h) * scale


@dataclass(frozen=True)
class SceneProfile(ModelConfig):
    """Channel widths of the three scene networks (``to_dict``/``from_dict`` from :class:`ModelConfig`).

    Attributes:
        name: Profile name.
        ofp_widths: OFP u-net channels per level.
        ffp_width: FFP conv / residual-block filters.
        str_widths: STR encoder channels down to the bottleneck.
        flow_preset: Default DIS preset for this profile.
        note: Where the widths come from.
    """

    name: str
    ofp_widths: tuple[int, ...]
    ffp_width: int
    str_widths: tuple[int, ...]
    flow_preset: str = "fast"
    note: str = ""


PROFILES: dict[str, SceneProfile] = {
    # OFP = the AnoPred / Liu et al. (2018) u-net (64-128-256-512), the u-net the paper builds on;
    # with its 12-channel input and 3-channel output our counter gives that u-net 7.70M params and
    # 42.0 GMACs in thop's convention, which is AnoPred's row of Table 7 (7.7M / 42.2G): Table 7
    # counts MACs the way thop does. FFP (64 filters, as the u-net's top level) and STR fill the
    # remaining ~0.4M / ~16G; STR (64-32-16-8, bottleneck 8 x 16x16) is the closest Conv-AE-shaped
    # encoder on a width grid (see docs/scene.md).
    "paper": SceneProfile("paper", (64, 128, 256, 512), 64, (64, 32, 16, 8), "medium",
                          "widths sized to Table 7 (Figs. 3-5 unavailable)"),
    # Between edge and paper, sized to the ~100 ms/frame budget of the whole scene expert (flow, disparity,
    # OFP, FFP, STR) on this 2-core CPU: 1.05 GMACs, 2.1x edge (bench/bench_scene.py measures it).
    "mid": SceneProfile("mid", (6, 12, 24, 48), 12, (12, 6, 3), "fast",
                        "1.5x edge widths, for a ~100 ms/frame budget on a 2-core CPU"),
    # Narrow enough to run at 10 Hz on a 2-core CPU next to the other experts: 0.47 GMACs (3.6x less
    # than the first edge widths 8-16-32-64 / 16 / 16-8-4, which took ~120 ms a frame here).
    "edge": SceneProfile("edge", (4, 8, 16, 32), 8, (8, 4, 2), "ultrafast",
                         "narrow widths for real time on a 2-core CPU"),
}


def get_profile(name: str) -> SceneProfile:
    """The profile called ``name``; :class:`XenError` when unknown."""
    try:
        return PROFILES[name]
    except KeyError:
        raise XenError(f"unknown scene profile {name!r}; expected one of {','.join(PROFILES)}") from None


class SceneNets(nn.Module):
    """OFP + FFP + STR of one profile (``residual``: D-residual of OFP and FFP, see the module docstring)."""

    def __init__(self, profile: SceneProfile, t_ffp: int = T_FFP, flow_scale: float = 10.0,
                 residual: bool = False) -> None:
        super().__init__()
        self.profile = profile
        self.t_ffp = t_ffp
        self.residual = bool(residual)
        self.ofp = OFP(profile.ofp_widths, t_ffp, flow_scale, residual)
        self.ffp = FFP(profile.ffp_width, flow_scale, residual)
        self.str = STR(profile.str_widths, flow_scale)


def profile_from_config(cfg: dict[str, Any]) -> SceneProfile:
    """Rebuild a :class:`SceneProfile` from a checkpoint config's ``profile`` dict."""
    p = cfg.get("profile")
    if not isinstance(p, dict):
        raise XenError("scene checkpoint config lacks its 'profile'")
    try:
        prof = SceneProfile.from_dict(p)
        widths = (*prof.ofp_widths, prof.ffp_width, *prof.str_widths)
    except TypeError as e:  # a missing field, or widths that are not lists
        raise XenError(f"scene checkpoint profile is malformed ({e})") from None
    if not all(isinstance(w, int) and w > 0 for w in widths):
        raise XenError(f"scene checkpoint profile is malformed (widths {p.get('ofp_widths')}, {p.get('ffp_width')}, "
                       f"{p.get('str_widths')})")
    return prof


def complexity(profile: SceneProfile, size: tuple[int, int] = SCENE_SIZE) -> dict[str, dict[str, int]]:
    """Params and MACs (batch 1 at ``size``) of OFP, FFP, STR and their sum (``"scene"``).

    ``macs`` is :func:`xen_core.complexity.count_macs`'s default ``"output"`` convention (Table 7's,
    thop's); ``macs_input`` the ``"input"`` convention (true arithmetic of the OFP's up-convolutions).
    """
    with torch.device("meta"):  # shapes only: no memory, no arithmetic
        nets = SceneNets(profile)
        h, w = size
        parts = {
            "ofp": (nets.ofp, (torch.zeros(1, 2 * (T_FFP - 1), h, w),)),
            "ffp": (nets.ffp, (torch.zeros(1, 3, h, w), torch.zeros(1, 2, h, w))),
            "str": (nets.str, (torch.zeros(1, 3, h, w),)),
        }
    out = {}
    for k, (m, x) in parts.items():
        macs = count_macs_both(m, x)
        out[k] = {"params": count_params(m), "macs": macs["output"], "macs_input": macs["input"]}
    out["scene"] = {k: sum(v[k] for v in out.values()) for k in ("params", "macs", "macs_input")}
    return out
