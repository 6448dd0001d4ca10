r"""The scene networks' inference step as exported to the compiled runtimes (ONNX Runtime, OpenVINO, INT8).

:class:`SceneStepExport` is :class:`~xen_core.experts.scene.scorer.SceneStep` (OFP -> (STR, FFP) as one graph)
written without channel ``Concat``, which OpenVINO runs at these channel counts in its slow reference
implementation (``docs/runtime.md``): the same layers and weights, the same arithmetic up to float32 rounding.
:func:`step_inputs` and :func:`step_check_inputs` are the step's input shapes and the inputs of the load-time
check against eager torch (:func:`xen_core.runtime.compile_module`).
"""
from __future__ import annotations

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from xen_core.experts.scene.model import OFP, SceneNets


def conv_of_concat(conv: nn.Conv2d, parts: list[torch.Tensor]) -> torch.Tensor:
    """``conv(torch.cat(parts, 1))`` as a sum of one convolution per part, each with its slice of the weights
    along the input channels (the bias once): equal in exact arithmetic, float rounding apart."""
    out, c0 = None, 0
    for i, p in enumerate(parts):
        c1 = c0 + p.shape[1]
        y = F.conv2d(p, conv.weight[:, c0:c1], conv.bias if i == 0 else None, conv.stride, conv.padding,
                     conv.dilation, conv.groups)
        out = y if out is None else out + y
        c0 = c1
    return out


def backward_warp_no_concat(image: torch.Tensor, flow: torch.Tensor) -> torch.Tensor:
    """:func:`~xen_core.experts.scene.model.backward_warp` with the sampling grid built by a transpose and
    broadcasts instead of ``stack`` (a last-axis Concat): the same values bit for bit."""
    _, _, h, w = image.shape
    dt = image.dtype
    xs = torch.arange(w, dtype=dt).view(1, 1, w, 1) * torch.tensor([1.0, 0.0], dtype=dt).view(1, 1, 1, 2)
    ys = torch.arange(h, dtype=dt).view(1, h, 1, 1) * torch.tensor([0.0, 1.0], dtype=dt).view(1, 1, 1, 2)
    scale = torch.tensor([2.0 / max(w - 1, 1), 2.0 / max(h - 1, 1)], dtype=dt).view(1, 1, 1, 2)
    # (x - u, 0 - v) + (0, y) = (x - u, y - v) exactly; the order keeps the grid from being folded into a
    # (1, H, W, 2) constant by the exporter (two small ones instead)
    grid = ((xs - flow.permute(0, 2, 3, 1)) + ys) * scale - 1.0
    return F.grid_sample(image, grid, mode="bilinear", padding_mode="border", align_corners=True)


class _OFPNoConcat(nn.Module):
    """OFP's forward without Concat (the skip convolutions split); holds OFP's own layers under their names."""

    def __init__(self, ofp: nn.Module) -> None:
        super().__init__()
        self.down, self.up, self.dec, self.out = ofp.down, ofp.up, ofp.dec, ofp.out
        self.flow_scale, self.residual = ofp.flow_scale, ofp.residual

    def forward(self, flows: torch.Tensor) -> torch.Tensor:
        return OFP.unet(self, flows, lambda dec, skip, up: dec[1](F.relu(conv_of_concat(dec[0][0], [skip, up]))))


class _STRNoConcat(nn.Module):
    """STR on ``([fhat, d])`` given as its two parts (the first convolution split)."""

    def __init__(self, st: nn.Module) -> None:
        super().__init__()
        self.enc, self.dec, self.out, self.flow_scale = st.enc, st.dec, st.out, st.flow_scale

    def forward(self, fhat: torch.Tensor, disp: torch.Tensor) -> torch.Tensor:
        h = F.max_pool2d(F.relu(conv_of_concat(self.enc[0][0], [fhat / self.flow_scale, disp])), 2)
        for conv in self.enc[1:]:
            h = F.max_pool2d(conv(h), 2)
        for dec in self.dec:
            h = dec(F.interpolate(h, scale_factor=2, mode="nearest"))
        return self.out(h) * fhat.new_tensor([self.flow_scale, self.flow_scale, 1.0]).view(1, 3, 1, 1)


class _FFPNoConcat(nn.Module):
    """FFP on ``(I_t, fhat)`` with its input convolution split and the warp's grid built without ``stack``."""

    def __init__(self, ffp: nn.Module) -> None:
        super().__init__()
        self.inp, self.res, self.out = ffp.inp, ffp.res, ffp.out
        self.flow_scale, self.residual = ffp.flow_scale, ffp.residual

    def forward(self, image: torch.Tensor, fhat: torch.Tensor) -> torch.Tensor:
        g = self.out(self.res(F.relu(conv_of_concat(self.inp[0], [image, fhat / self.flow_scale]))))
        return (backward_warp_no_concat(image, fhat) + g).clamp(-1.0, 1.0) if self.residual else torch.tanh(g)


class SceneStepExport(nn.Module):
    r""":class:`~xen_core.experts.scene.scorer.SceneStep` as exported to the compiled runtimes (ONNX Runtime,
    OpenVINO, the INT8 IR).

    The same weights (the layers of ``nets``, under the same names: ``ofp/down.0/...``) and arithmetic,
    written without channel ``Concat`` (OpenVINO runs those, at the channel counts of these narrow networks,
    in its slow reference implementation; ``docs/runtime.md``): every convolution of a concatenation (OFP's
    U-net skips, FFP's ``[I_t, \hat f_t]``, STR's ``[\hat f_t, d_t]``) is the sum of one convolution per part
    (:func:`conv_of_concat`), and the warp's grid is built without ``stack`` (:func:`backward_warp_no_concat`).
    Outputs equal ``SceneStep``'s within float32 rounding (~6e-6 of max |output| measured). Eager torch keeps
    ``SceneStep``.
    """

    #: The class in its :func:`~xen_core.runtime.weights_key`: the name the shipped INT8 IR
    #: (``weights/scene.int8.xml``) and the export caches are keyed with.
    weights_key_class = "xen_core.experts.scene.scorer.SceneStepExport"

    def __init__(self, nets: SceneNets) -> None:
        super().__init__()
        self.ofp, self.str, self.ffp = _OFPNoConcat(nets.ofp), _STRNoConcat(nets.str), _FFPNoConcat(nets.ffp)

    def forward(self, flows: torch.Tensor, image: torch.Tensor,
                disp: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        fhat = self.ofp(flows)
        return fhat, self.str(fhat, disp), self.ffp(image, fhat)


def step_inputs(nets: SceneNets, size: tuple[int, int]) -> list[np.ndarray]:
    """Zero arrays of :class:`~xen_core.experts.scene.scorer.SceneStep`'s input shapes (batch 1 at ``size``)."""
    h, w = size
    return [np.zeros((1, 2 * (nets.t_ffp - 1), h, w), np.float32), np.zeros((1, 3, h, w), np.float32),
            np.zeros((1, 1, h, w), np.float32)]


def step_check_inputs(nets: SceneNets, size: tuple[int, int], seed: int = 0) -> list[np.ndarray]:
    """Random inputs in the ranges :class:`~xen_core.experts.scene.scorer.SceneStep` sees (flows ~3 px, images
    and disparities in range), for the load-time check of a compiled runtime against eager torch."""
    rng = np.random.default_rng(seed)
    flows, image, disp = step_inputs(nets, size)
    return [(3.0 * rng.standard_normal(flows.shape)).astype(np.float32),
            rng.uniform(-1, 1, image.shape).astype(np.float32), rng.uniform(0, 1, disp.shape).astype(np.float32)]
