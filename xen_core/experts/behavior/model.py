r"""FOL-style future-object-localisation network of the behavior expert (Sec. 4.3), pure PyTorch.

Sizes from Sec. 6 ("Behavior expert"), :math:`\delta = 10`:

* :math:`\phi^{box}_{encoder}`, :math:`\phi^{flow}_{encoder}`: FC(512) - ReLU - FC(64) - ReLU, on
  :math:`X_t` (4 values) and on the flattened 2x5x5 RoIAlign flow features :math:`f^{obj}_t` (50 values);
* box GRU and flow GRU, hidden 512, carried per track since its first appearance;
* image pipeline :math:`\phi^{image}_{encoder}` on the frozen MobileNetV2 trunk (320 channels):
  conv(160, 3x3) - maxpool 2x2 - ReLU - conv(32, 3x3) - maxpool 2x2 - ReLU - flatten - FC(512) - ReLU;
* :math:`h^{decoder}_{0|t} = \phi^{fusion}_{encoder}([\mathrm{AvgPool}(h^{box}_t, h^{flow}_t), e^{image}_t])`,
  FC(512) - ReLU - FC(512) (no ReLU on its last layer);
* decoder GRU (512) fed with :math:`P_{t+k-1|t}`, :math:`P_{t|t} = 0`, and
  :math:`\psi^{box}_{decoder}` = FC(32) - ReLU - FC(4); boxes by eq. (new-box-from-anchor-box) with the
  anchor :math:`X_t`.

Modalities (Table 6 rows) switch the optional parts off: ``box`` (no flow GRU, no image; the
fusion input is :math:`h^{box}`), ``box+flow`` (fusion input AvgPool of the two), ``box+flow+image``.
The frozen backbone is not part of this module (nor of the checkpoint): see
:mod:`xen_core.experts.behavior.backbone`.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from xen_core import MODEL_RATE_HZ
from xen_core.config import ModelConfig
from xen_core.nn import mlp

from xen_core.experts.behavior.backbone import OUT_CHANNELS, STRIDE
from xen_core.errors import XenError
from xen_core.experts.interaction.model import anchor_transform

MODALITIES = (("box",), ("box", "flow"), ("box", "flow", "image"))
#: ``BehaviorConfig.box_input`` values (see :meth:`BehaviorModel.box_features`).
BOX_INPUTS = ("absolute", "velocity")
VELOCITY_GAIN = 10.0


def parse_inputs(text: str | tuple | list) -> tuple[str, ...]:
    """``"box,flow"`` or ``"box+flow"`` -> ``("box", "flow")``; must be one of the Table 6 rows."""
    parts = text.replace("+", ",").split(",") if isinstance(text, str) else list(text)
    parts = tuple(p.strip() for p in parts if p.strip())
    order = ("box", "flow", "image")
    inputs = tuple(m for m in order if m in parts)
    if set(parts) - set(order) or inputs not in MODALITIES:
        raise XenError(f"inputs must be one of box | box,flow | box,flow,image (Table 6), got {text!r}")
    return inputs


@dataclass
class BehaviorConfig(ModelConfig):
    """Hyperparameters of the behavior expert (Sec. 6); ``model_rate_hz`` is the rate of the delta steps."""

    inputs: tuple[str, ...] = ("box",)
    delta: int = 10
    hidden: int = 512
    box_fc: tuple[int, int] = (512, 64)
    flow_fc: tuple[int, int] = (512, 64)
    roi: int = 5
    image_size: tuple[int, int] = (256, 256)  # (H, W) fed to MobileNetV2; the paper does not give it
    image_conv: tuple[int, int] = (160, 32)
    image_fc: int = 512
    fusion_fc: tuple[int, int] = (512, 512)
    psi_fc: tuple[int, int] = (32, 4)
    score: str = "scaled"  # "scaled" (eq. s^beh) or "unscaled" (FOL, eq. fol-anomaly-score)
    velocity_prior: bool = False  # deviation: decode a residual over constant velocity (see BehaviorModel.decode)
    box_input: str = "absolute"  # "absolute" (paper: X_t) | "velocity" (deviation: X_t and its last step, box_features)
    # An object counts in s^beh once it has this many predictions for the step (paper's footnote: 2). With
    # delta (deviation, docs/behavior.md) only objects tracked for the whole horizon count: with fewer, only the
    # near-horizon predictions exist, they agree more, and every new track (all of them at a clip start)
    # would score low, a warm-up ramp of about delta steps.
    min_predictions: int = 2
    model_rate_hz: float = MODEL_RATE_HZ

    @property
    def flow_dim(self) -> int:
        return 2 * self.roi * self.roi

    @property
    def image_grid(self) -> tuple[int, int]:
        """Spatial size after the trunk (stride 32) and the two 2x2 max-pools."""
        h, w = (s // STRIDE for s in self.image_size)
        return h // 4, w // 4




class BehaviorModel(nn.Module):
    """Encoders, fusion and autoregressive decoder of Fig. (bm)."""

    def __init__(self, config: BehaviorConfig | None = None) -> None:
        super().__init__()
        c = self.config = config or BehaviorConfig()
        c.inputs = parse_inputs(c.inputs)
        if c.box_input not in BOX_INPUTS:
            raise XenError(f"behavior box_input must be one of {', '.join(BOX_INPUTS)}, got {c.box_input!r}")
        self.phi_box = mlp([4 if c.box_input == "absolute" else 8, *c.box_fc], last_relu=True)
        self.gru_box = nn.GRUCell(c.box_fc[-1], c.hidden)
        self.use_flow = "flow" in c.inputs
        self.use_image = "image" in c.inputs
        if self.use_flow:
            self.phi_flow = mlp([c.flow_dim, *c.flow_fc], last_relu=True)
            self.gru_flow = nn.GRUCell(c.flow_fc[-1], c.hidden)
        if self.use_image:
            gh, gw = c.image_grid
            if gh < 1 or gw < 1:
                raise XenError(f"image_size {c.image_size} is too small: needs >= 128 px per side")
            self.phi_image = nn.Sequential(
                nn.Conv2d(OUT_CHANNELS, c.image_conv[0], 3, padding=1), nn.MaxPool2d(2), nn.ReLU(),
                nn.Conv2d(c.image_conv[0], c.image_conv[1], 3, padding=1), nn.MaxPool2d(2), nn.ReLU(),
                nn.Flatten(), nn.Linear(c.image_conv[1] * gh * gw, c.image_fc), nn.ReLU())
        fusion_in = c.hidden + (c.image_fc if self.use_image else 0)
        self.phi_fusion = mlp([fusion_in, *c.fusion_fc], last_relu=False)
        self.decoder = nn.GRUCell(4, c.fusion_fc[-1])
        self.psi_box = mlp([c.fusion_fc[-1], *c.psi_fc], last_relu=False)
        if c.velocity_prior:  # start exactly at constant velocity: the residual of the untrained model is 0
            nn.init.zeros_(self.psi_box[-1].weight)
            nn.init.zeros_(self.psi_box[-1].bias)

    def init_state(self, n: int) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Zero hidden states of the encoder GRUs for n new tracks (Fig. bm: initialised to zeros)."""
        z = torch.zeros(n, self.config.hidden)
        return z, (z.clone() if self.use_flow else None)

    def box_features(self, box: torch.Tensor, previous: torch.Tensor) -> torch.Tensor:
        r"""The box encoder's input for :math:`X_t` (N, 4), given :math:`X_{t-1}` (X_t at a track's first step).

        ``absolute`` (paper): :math:`X_t`. ``velocity`` (deviation): :math:`X_t` and its last step in box units,
        :math:`g\,[\Delta c^x / h_t, \Delta c^y / h_t, \Delta w / w_t, \Delta h / h_t]` with gain
        :math:`g = 10` (``VELOCITY_GAIN``): motions of ~1e-3 image units on top of positions ~0.5 are otherwise
        near invisible to :math:`\phi^{box}`, so the GRU could not tell how fast a box moves.
        """
        if self.config.box_input == "absolute":
            return box
        d = box - previous
        size = torch.cat([box[:, 3:4], box[:, 3:4], box[:, 2:3], box[:, 3:4]], dim=1).clamp(min=1e-6)
        return torch.cat([box, VELOCITY_GAIN * d / size], dim=1)

    def encode(self, box: torch.Tensor, flow: torch.Tensor | None, h_box: torch.Tensor,
               h_flow: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor | None]:
        """One encoder step: :math:`h^{box}_t = GRU(h^{box}_{t-1}, \\phi^{box}(X_t))`, same for the flow."""
        h_box = self.gru_box(self.phi_box(box), h_box)
        if self.use_flow:
            h_flow = self.gru_flow(self.phi_flow(flow), h_flow)
        return h_box, h_flow

    def embed_image(self, trunk_features: torch.Tensor) -> torch.Tensor:
        """:math:`e^{image}_t` from the MobileNetV2 trunk output (F, 320, h, w) -> (F, 512)."""
        return self.phi_image(trunk_features)

    def decode(self, anchor: torch.Tensor, h_box: torch.Tensor, h_flow: torch.Tensor | None,
               e_image: torch.Tensor | None = None, previous: torch.Tensor | None = None) -> torch.Tensor:
        """Predict :math:`\\hat X_{t+1|t} .. \\hat X_{t+\\delta|t}` from the anchor :math:`X_t`. Returns (N, delta, 4).

        With ``config.velocity_prior`` (a deviation from the paper, off for the paper's and FOL's model) the
        decoder's outputs are a residual over constant velocity: eq. (new-box-from-anchor-box) is applied
        with the constant-velocity box :math:`X_t + k (X_t - X_{t-1})` of step k as its anchor instead of
        :math:`X_t` (:func:`constant_velocity_boxes`; ``previous`` is :math:`X_{t-1}`, X_t itself at a
        track's first step), so an untrained decoder (zero last layer) predicts constant velocity exactly.
        Linear, not log-space, in the size: :math:`(h_t/h_{t-1})^k` explodes on jittery boxes at the image
        border. The autoregressive input stays the network's own :math:`P_{t+k-1|t}`, from :math:`P_{t|t} = 0`.
        """
        h = (h_box + h_flow) / 2 if self.use_flow else h_box  # AvgPool(h_box, h_flow)
        if self.use_image:
            if e_image is None:
                e_image = h.new_zeros(h.shape[0], self.config.image_fc)
            h = torch.cat([h, e_image.expand(h.shape[0], -1)], dim=-1)
        hd = self.phi_fusion(h)
        p = anchor.new_zeros(anchor.shape[0], 4)  # P_{t|t} = 0
        out = []
        for _ in range(self.config.delta):
            hd = self.decoder(p, hd)
            p = self.psi_box(hd)
            out.append(p)
        params = torch.stack(out, dim=1)
        if self.config.velocity_prior and previous is not None:
            return anchor_transform(constant_velocity_boxes(anchor, previous, self.config.delta), params)
        return anchor_transform(anchor[:, None], params)


def constant_velocity_boxes(anchor: torch.Tensor, previous: torch.Tensor, delta: int) -> torch.Tensor:
    r"""Constant velocity of all four coordinates, :math:`X_t + k (X_t - X_{t-1})`, k = 1..delta, with the
    sizes kept >= ``MIN_SIZE_RATIO`` of :math:`X_t`'s (a shrinking box must not reach 0). (N, 4) -> (N, delta, 4)."""
    k = torch.arange(1, delta + 1, dtype=anchor.dtype)[None, :, None]
    cv = anchor[:, None] + k * (anchor - previous)[:, None]
    return torch.cat([cv[..., :2], torch.maximum(cv[..., 2:], MIN_SIZE_RATIO * anchor[:, None, 2:])], dim=-1)


#: Lower bound of the constant-velocity sizes, as a fraction of the anchor's.
MIN_SIZE_RATIO = 0.25


def count_macs(config: BehaviorConfig) -> dict[str, int]:
    """Multiply-accumulates per object and step (Linear, GRU and conv products), by part."""
    c = config

    def mlp(sizes):
        return sum(a * b for a, b in zip(sizes[:-1], sizes[1:]))

    def gru(i, h):
        return 3 * (i * h + h * h)

    out = {"box_encoder": mlp([4 if c.box_input == "absolute" else 8, *c.box_fc]) + gru(c.box_fc[-1], c.hidden)}
    if "flow" in c.inputs:
        out["flow_encoder"] = mlp([c.flow_dim, *c.flow_fc]) + gru(c.flow_fc[-1], c.hidden)
    fusion_in = c.hidden + (c.image_fc if "image" in c.inputs else 0)
    out["fusion"] = mlp([fusion_in, *c.fusion_fc])
    out["decoder"] = c.delta * (gru(4, c.fusion_fc[-1]) + mlp([c.fusion_fc[-1], *c.psi_fc]))
    if "image" in c.inputs:  # once per frame, not per object
        h, w = (s // STRIDE for s in c.image_size)
        conv1 = h * w * OUT_CHANNELS * c.image_conv[0] * 9
        conv2 = (h // 2) * (w // 2) * c.image_conv[0] * c.image_conv[1] * 9
        gh, gw = c.image_grid
        out["image_head_per_frame"] = conv1 + conv2 + c.image_conv[1] * gh * gw * c.image_fc
    return out
