r"""GRU-AE of the interaction expert (Sec. 4.2), its anchor-box transform and its loss.

Pure PyTorch, no I/O. Sizes are those of Sec. 6 ("Interaction expert"):

* :math:`T_{int} = 3`;
* :math:`\phi_{encoder}`: FC(32) - ReLU - FC(64) - ReLU on the flattened pair ``[X_k^i, X_k^j]`` (8 values);
* encoder GRU, hidden 128, eq. (im-encoder);
* :math:`\phi_z`: FC(4), the bottleneck. Sec. 6 puts a ReLU after it too (ReLU after every FC layer but the
  last of :math:`\psi_{decoder}`); with it the latent died on KITTI (all 4 units negative before the ReLU on
  every window, z = 0, one fixed template decoded). Deviation 1 (``latent_relu=False``): a linear bottleneck;
* encoder input and decoder output in anchor-relative, scaled units (deviation 2, ``input_norm="anchor"``):
  see :func:`relative_units`. The paper feeds the raw normalised boxes, whose motion over a 0.3 s window is
  ~1e-3 on top of absolute positions ~0.5;
* decoder input ``[P_{k-1}^i, P_{k-1}^j, z]`` (12 values), :math:`\phi_{decoder}` = FC(32) - ReLU - FC(64) - ReLU,
  decoder GRU 128 started from zeros (z is concatenated to the input, not used as the initial state),
  :math:`\psi_{decoder}` = FC(64) - ReLU - FC(8), eq. (im-decoder);
* a learned start-of-sequence state :math:`P_0` (8 values) generates :math:`P_1`;
* deviation 3 (``residual="linear_fit"``): the decoder's :math:`P_k` is a residual over the least-squares
  straight line through the window (per coordinate, in the anchor-relative units of deviation 2), and the
  last layer of :math:`\psi_{decoder}` starts at zero, so an untrained model reconstructs that line exactly.
  The AE then only has to encode how a pair's motion departs from uniform motion (shared ego-motion
  curvature is normal; two boxes bending toward each other is not). Without it the 4-unit bottleneck did
  not beat the line (measured: eq. im-loss 0.973 against 0.169 on held-out KITTI windows, ``docs/interaction.md``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import torch
from torch import nn

from xen_core import MODEL_RATE_HZ
from xen_core.config import ModelConfig
from xen_core.errors import XenError
from xen_core.nn import mlp

#: Lower bound tau_std of lambda_std in eq. (im-loss), in normalised image units: one pixel on a ~1000-px
#: wide image. A box whose coordinates move by less than a pixel (STD) over the window is indistinguishable
#: from a static one under detector quantisation/jitter, so a smaller lambda_std is noise, and 1/lambda_std
#: would make the loss of a parked car explode. Measured on the KITTI training windows (0000-0012) it clips
#: ~10% of the queued pairs (lambda_std median 3.9e-3), bounding their weight at ~2x that of a median pair.
#: See docs/interaction.md.
TAU_STD = 1e-3


#: ``input_norm`` values: ``"none"`` the paper's raw boxes; ``"anchor"`` see :func:`relative_units`.
INPUT_NORMS = ("none", "anchor")

#: ``residual`` values: ``"none"`` the paper's decoder; ``"linear_fit"`` deviation 3 (module docstring).
RESIDUALS = ("none", "linear_fit")

#: What a checkpoint written before deviations 1-3 meant (its config has none of the keys).
LEGACY_CONFIG = {"latent_relu": True, "input_norm": "none", "residual": "none"}


@dataclass
class InteractionConfig(ModelConfig):
    """Hyperparameters of the GRU-AE (Sec. 6) and the named deviations from the paper.

    Attributes:
        latent_relu: ReLU after phi_z, as Sec. 6 reads (True; it collapsed on KITTI) or a linear
            bottleneck (False, deviation 1).
        input_norm: ``"none"`` (paper: raw normalised boxes in, raw anchor parameters P out) or
            ``"anchor"`` (deviation 2: :func:`relative_units`).
        input_gain: Multiplies the anchor-relative units (``"anchor"`` only): positions in units of
            ``lambda_h / input_gain``.
        residual: ``"none"`` (paper) or ``"linear_fit"`` (deviation 3: a residual over the window's
            least-squares line; needs ``input_norm="anchor"``).
        model_rate_hz: The model rate the windows were cut at (T_int steps at this rate).
    """

    t_int: int = 3
    encoder_fc: tuple[int, int] = (32, 64)
    hidden: int = 128
    z_dim: int = 4
    decoder_fc: tuple[int, int] = (32, 64)
    psi_fc: tuple[int, int] = (64, 8)
    n_max: int = 20
    tau_std: float = TAU_STD
    latent_relu: bool = False
    input_norm: str = "anchor"
    input_gain: float = 10.0
    residual: str = "linear_fit"
    model_rate_hz: float = MODEL_RATE_HZ

    def __post_init__(self) -> None:
        if self.input_norm not in INPUT_NORMS:
            raise XenError(f"interaction input_norm must be one of {', '.join(INPUT_NORMS)}, got {self.input_norm!r}")
        if self.residual not in RESIDUALS:
            raise XenError(f"interaction residual must be one of {', '.join(RESIDUALS)}, got {self.residual!r}")
        if self.residual != "none" and self.input_norm != "anchor":
            raise XenError("interaction residual='linear_fit' needs input_norm='anchor'")

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "InteractionConfig":
        """As :meth:`ModelConfig.from_dict`; a config without the deviation keys (an older checkpoint) gets
        the behaviour it was trained with (:data:`LEGACY_CONFIG`)."""
        return super().from_dict({**LEGACY_CONFIG, **d})


def anchor_transform(anchor: torch.Tensor, p: torch.Tensor) -> torch.Tensor:
    """eq. (new-box-from-anchor-box): boxes from an anchor box and parameters ``P = [p^x, p^y, p^w, p^h]``.

    Args:
        anchor: ``(..., 4)`` anchor boxes ``[c^x, c^y, w, h]``, broadcast against ``p``.
        p: ``(..., 4)`` parameters.

    Returns:
        ``[c^x + p^x, c^y + p^y, w e^{p^w}, h e^{p^h}]``.
    """
    return torch.cat([anchor[..., :2] + p[..., :2], anchor[..., 2:] * torch.exp(p[..., 2:])], dim=-1)


def inverse_anchor_transform(anchor: torch.Tensor, box: torch.Tensor) -> torch.Tensor:
    """The parameters that map ``anchor`` onto ``box`` (inverse of :func:`anchor_transform`)."""
    return torch.cat([box[..., :2] - anchor[..., :2], torch.log(box[..., 2:] / anchor[..., 2:])], dim=-1)


def loss_scales(x: torch.Tensor, tau_std: float = TAU_STD) -> tuple[torch.Tensor, torch.Tensor]:
    r""":math:`\lambda_h` and :math:`\lambda_{std}` of eq. (im-loss) for pair windows ``x`` of shape (B, T, 8).

    :math:`\lambda_h = \frac{1}{2T}\sum_{id}\sum_k h_k^{id}`;
    :math:`\lambda_{std} = \max(\tau_{std}, \frac18 \sum_{id}\sum_{y} \mathrm{STD}(y^{id}_{1:T}))`, with the
    population STD (divide by T; the paper does not say, and T = 3 is too short for the unbiased estimator
    to matter much).
    """
    b = x.reshape(*x.shape[:-1], 2, 4)
    lam_h = b[..., 3].mean(dim=(-1, -2))  # mean over k and id
    lam_std = b.std(dim=-3, unbiased=False).mean(dim=(-1, -2))  # STD over k, mean over 2 ids x 4 coords
    return lam_h, torch.clamp(lam_std, min=tau_std)


def interaction_loss(x_tilde: torch.Tensor, x: torch.Tensor, tau_std: float = TAU_STD) -> torch.Tensor:
    r"""eq. (im-loss), per pair: :math:`L^{ij} = \sum_{id}\sum_k (\lambda_h^{-1}\lambda_{std}^{-1}\|\tilde X_k^{id} - X_k^{id}\|_2^2)^{1/2}`.

    Args:
        x_tilde: (B, T, 8) reconstructed pair boxes.
        x: (B, T, 8) original pair boxes.
        tau_std: Lower bound of :math:`\lambda_{std}`.

    Returns:
        (B,) the loss of each pair; also the anomaly score of the pair.
    """
    lam_h, lam_std = loss_scales(x, tau_std)
    sq = ((x_tilde - x) ** 2).reshape(*x.shape[:-1], 2, 4).sum(-1)  # (B, T, 2): ||.||^2 per box
    scale = (lam_h * lam_std)[:, None, None]
    # A tiny epsilon keeps the gradient of sqrt finite at a perfect reconstruction.
    return torch.sqrt(sq / scale + 1e-12).sum(dim=(-1, -2))




def relative_units(x: torch.Tensor, gain: float) -> tuple[torch.Tensor, torch.Tensor]:
    r"""Deviation 2: pair windows in anchor-relative, scaled units.

    Each box is expressed relative to its own anchor box :math:`A` (its box at :math:`k = 1`) by the
    inverse of eq. (new-box-from-anchor-box), :math:`(c - c_A, \log(w / w_A), \log(h / h_A))`, and the
    centre offsets are divided by :math:`\lambda_h / g` (eq. im-loss's mean height of the pair, gain
    :math:`g`), the log size ratios multiplied by :math:`g`. The window then starts at 0 and its motion
    is O(1), whatever the position of the pair in the image or its distance.

    Args:
        x: (B, T, 8) pair windows ``[X^i_k, X^j_k]``.
        gain: :math:`g`.

    Returns:
        ``(u, scale)``: u (B, T, 8) the encoder inputs; scale (B, 1, 8) with ``P = scale * u`` for
        anchor parameters P (so the decoder's outputs in these units map back by the same scale).
    """
    b = x.reshape(*x.shape[:-1], 2, 4)
    anchor = b[:, :1]
    lam_h = b[..., 3].mean(dim=(-1, -2))  # eq. (im-loss) lambda_h
    s_xy = (lam_h / gain)[:, None, None, None].expand(-1, 1, 2, 2)
    s_wh = torch.full_like(s_xy, 1.0 / gain)
    scale = torch.cat([s_xy, s_wh], dim=-1).reshape(x.shape[0], 1, 8)
    p = inverse_anchor_transform(anchor, b).reshape(x.shape)
    return p / scale, scale


def linear_fit(u: torch.Tensor) -> torch.Tensor:
    """The least-squares straight line through each coordinate of windows u (B, T, D), evaluated at k = 1..T."""
    T = u.shape[1]
    k = torch.arange(T, dtype=u.dtype, device=u.device)
    kc = k - k.mean()
    mean = u.mean(dim=1, keepdim=True)
    slope = (kc[None, :, None] * (u - mean)).sum(dim=1, keepdim=True) / (kc ** 2).sum().clamp(min=1e-12)
    return mean + slope * kc[None, :, None]


class GRUAE(nn.Module):
    """The trajectory-pair GRU autoencoder of Fig. (im)."""

    def __init__(self, config: InteractionConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or InteractionConfig()
        self.phi_encoder = mlp([8, *c.encoder_fc], last_relu=True)
        self.encoder = nn.GRUCell(c.encoder_fc[-1], c.hidden)
        self.phi_z = mlp([c.hidden, c.z_dim], last_relu=c.latent_relu)  # deviation 1 when False
        self.phi_decoder = mlp([8 + c.z_dim, *c.decoder_fc], last_relu=True)
        self.decoder = nn.GRUCell(c.decoder_fc[-1], c.hidden)
        self.psi_decoder = mlp([c.hidden, *c.psi_fc], last_relu=False)
        self.sos = nn.Parameter(torch.zeros(8))  # the SOS state P_0
        if c.residual == "linear_fit":  # deviation 3: start exactly at the window's straight line
            nn.init.zeros_(self.psi_decoder[-1].weight)
            nn.init.zeros_(self.psi_decoder[-1].bias)

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """eq. (im-encoder) over the window, then z = phi_z(h_T). x: (B, T, 8) -> z: (B, z_dim)."""
        h = x.new_zeros(x.shape[0], self.config.hidden)
        for k in range(x.shape[1]):
            h = self.encoder(self.phi_encoder(x[:, k]), h)
        return self.phi_z(h)

    def decode(self, z: torch.Tensor, steps: int) -> torch.Tensor:
        """eq. (im-decoder): P_1..P_T, autoregressive from the SOS state. Returns (B, T, 8)."""
        p = self.sos.expand(z.shape[0], 8)
        h = z.new_zeros(z.shape[0], self.config.hidden)
        out = []
        for _ in range(steps):
            h = self.decoder(self.phi_decoder(torch.cat([p, z], dim=-1)), h)
            p = self.psi_decoder(h)
            out.append(p)
        return torch.stack(out, dim=1)

    def latent(self, x: torch.Tensor) -> torch.Tensor:
        """z of pair windows x (B, T, 8), after the configured input transform."""
        if self.config.input_norm == "anchor":
            x = relative_units(x, self.config.input_gain)[0]
        return self.encode(x)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Reconstruct pair windows: x (B, T, 8) -> X~ (B, T, 8), anchors at k = 1 (eq. new-box-from-anchor-box)."""
        if self.config.input_norm == "anchor":
            u, scale = relative_units(x, self.config.input_gain)
            p = self.decode(self.encode(u), x.shape[1])  # decoder speaks the same units
            if self.config.residual == "linear_fit":
                p = p + linear_fit(u)
            p = p * scale
        else:
            p = self.decode(self.encode(x), x.shape[1])
        anchor = x[:, :1].reshape(-1, 1, 2, 4)
        return anchor_transform(anchor, p.reshape(*p.shape[:-1], 2, 4)).reshape(p.shape)

    def pair_loss(self, x: torch.Tensor) -> torch.Tensor:
        """(B,) eq. (im-loss) of each pair window: the training objective and the anomaly score."""
        return interaction_loss(self(x), x, self.config.tau_std)


def count_macs(config: InteractionConfig | None = None) -> int:
    """Multiply-accumulates of one pair-window forward pass (Linear and GRU matrix products only)."""
    c = config or InteractionConfig()

    def mlp(sizes):
        return sum(a * b for a, b in zip(sizes[:-1], sizes[1:]))

    def gru(i, h):
        return 3 * (i * h + h * h)

    enc = mlp([8, *c.encoder_fc]) + gru(c.encoder_fc[-1], c.hidden)
    dec = mlp([8 + c.z_dim, *c.decoder_fc]) + gru(c.decoder_fc[-1], c.hidden) + mlp([c.hidden, *c.psi_fc])
    return c.t_int * (enc + dec) + c.hidden * c.z_dim
