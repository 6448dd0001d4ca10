"""Flow providers, the flow resize scaling (endnote 1) and the disparity providers."""
from __future__ import annotations

import importlib.util
import warnings

import cv2
import numpy as np
import pytest
import torch

from xen_core.inputs.depth import ExpansionDisparity, MiDaSDisparity, flow_divergence, make_depth_provider
from xen_core.errors import XenError
from xen_core.inputs.flow import FLOW_SIZE, DISFlow, FlowProvider, make_flow_provider, resize_flow


def _texture(rng, h=240, w=320):
    noise = rng.random((h // 8, w // 8)).astype(np.float32)
    img = cv2.resize(noise, (w, h), interpolation=cv2.INTER_CUBIC)
    img = cv2.GaussianBlur(img, (0, 0), 2.0)
    img = (255 * (img - img.min()) / (img.max() - img.min())).astype(np.uint8)
    return np.repeat(img[..., None], 3, axis=2)


def _expansion_field(h, w, k, center=None):
    cy, cx = center if center is not None else ((h - 1) / 2, (w - 1) / 2)
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    return np.stack([(x - cx) * k, (y - cy) * k], axis=-1).astype(np.float32)


def test_resize_flow_scales_each_component_by_its_axis_ratio():
    f = np.zeros((*FLOW_SIZE, 2), np.float32)
    f[..., 0], f[..., 1] = 6.0, 3.0
    out = resize_flow(f, (256, 256))
    assert out.shape == (256, 256, 2)
    np.testing.assert_allclose(out[..., 0], 6.0 * 256 / 672, rtol=1e-6)
    np.testing.assert_allclose(out[..., 1], 3.0 * 256 / 384, rtol=1e-6)


def test_resize_flow_keeps_a_shift_valid():
    # A pure translation of (u, v) pixels at 384x672 is (u*256/672, v*256/384) pixels at 256x256:
    # the same fraction of the image, in both grids.
    f = np.broadcast_to(np.array([13.44, 7.68], np.float32), (*FLOW_SIZE, 2)).copy()
    out = resize_flow(f, (256, 256))
    assert np.allclose(out[..., 0] / 256, 13.44 / 672) and np.allclose(out[..., 1] / 256, 7.68 / 384)


def test_dis_recovers_a_known_translation(rng):
    img = _texture(rng)
    dx, dy = 3.0, -2.0
    m = np.float32([[1, 0, dx], [0, 1, dy]])
    moved = cv2.warpAffine(img, m, (img.shape[1], img.shape[0]), borderMode=cv2.BORDER_REFLECT)
    dis = DISFlow("medium")
    assert isinstance(dis, FlowProvider)
    flow = dis.compute(img, moved)
    assert flow.shape == (*FLOW_SIZE, 2) and flow.dtype == np.float32
    inner = flow[48:-48, 84:-84]
    # in pixels of the 384x672 working grid: the shift scales with it
    assert np.median(inner[..., 0]) == pytest.approx(dx * 672 / 320, abs=0.3)
    assert np.median(inner[..., 1]) == pytest.approx(dy * 384 / 240, abs=0.3)


def test_flow_provider_factory_and_errors(tmp_path):
    assert make_flow_provider(None).config()["name"] == "dis"
    cfg = DISFlow("ultrafast").config()
    assert make_flow_provider(cfg).preset == "ultrafast"
    with pytest.raises(XenError, match="unknown DIS preset"):
        DISFlow("slow")
    with pytest.raises(XenError, match="unknown flow provider"):
        make_flow_provider({"name": "farneback"})
    with pytest.raises(XenError, match="weights"):
        make_flow_provider({"name": "raft"})
    if importlib.util.find_spec("torchvision") is None:
        with pytest.raises(XenError, match="torchvision"):
            make_flow_provider({"name": "raft"}, tmp_path / "raft.pth")
    else:
        with pytest.raises(XenError, match="no such RAFT weights"):
            make_flow_provider({"name": "raft"}, tmp_path / "raft.pth")


def test_divergence_of_an_expansion_field_is_2k():
    k = 0.05
    f = _expansion_field(256, 256, k)
    div = flow_divergence(f, sigma=4.0)
    np.testing.assert_allclose(div[20:-20, 20:-20], 2 * k, rtol=1e-4)
    # inverse time-to-contact = k per frame for f = (p - foe) k, wherever the FOE is
    off = _expansion_field(256, 256, k, center=(40.0, 200.0))
    np.testing.assert_allclose(ExpansionDisparity().inverse_ttc(off)[20:-20, 20:-20], k, rtol=1e-4)


def test_divergence_is_invariant_to_the_anisotropic_resize():
    k = 0.03
    big = _expansion_field(*FLOW_SIZE, k)
    small = resize_flow(big, (256, 256))
    np.testing.assert_allclose(flow_divergence(small)[20:-20, 20:-20], 2 * k, rtol=1e-3)


def test_expansion_disparity_clips_at_the_global_bound():
    e = ExpansionDisparity(sigma=4.0, bound=0.5)
    inner = (slice(20, -20), slice(20, -20))
    np.testing.assert_allclose(e.compute(None, _expansion_field(256, 256, 0.2), (256, 256))[inner], 0.4, rtol=1e-4)
    np.testing.assert_allclose(e.compute(None, _expansion_field(256, 256, 0.9), (256, 256))[inner], 1.0)
    np.testing.assert_allclose(e.compute(None, _expansion_field(256, 256, -0.2), (256, 256))[inner], 0.0)
    assert e.compute(None, None, (8, 8)).shape == (8, 8)
    assert not e.compute(None, None, (8, 8)).any()
    with pytest.raises(XenError, match="scene size"):
        e.compute(None, _expansion_field(64, 64, 0.1), (256, 256))
    assert make_depth_provider(e.config()).bound == 0.5


class _ConstDisparity(torch.nn.Module):
    """A stand-in MiDaS: disparity = value * (1 + x[:, 0]) per pixel, shape (1, H, W)."""

    def __init__(self, value: float) -> None:
        super().__init__()
        self.value = value

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.value * (1.0 + 0.0 * x[:, 0])


def test_midas_clip_at_2000_global_no_minmax(tmp_path):
    rgb = np.zeros((90, 160, 3), np.uint8)
    out = {}
    for v in (500.0, 1000.0, 5000.0):
        p = tmp_path / f"m{v:.0f}.pt"
        with warnings.catch_warnings():  # torch.jit is deprecated in recent torch, still works
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.jit.script(_ConstDisparity(v)).save(str(p))
        m = make_depth_provider({"name": "midas"}, p)
        assert isinstance(m, MiDaSDisparity)
        out[v] = m.compute(rgb, None, (64, 64))
    # a per-image min-max would make all three identical; the global bound keeps 0.25, 0.5 and clips 1
    np.testing.assert_allclose(out[500.0], 0.25)
    np.testing.assert_allclose(out[1000.0], 0.5)
    np.testing.assert_allclose(out[5000.0], 1.0)
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"junk")
    with pytest.raises(XenError, match="TorchScript"):
        MiDaSDisparity(junk)
    with pytest.raises(XenError, match="no such MiDaS"):
        MiDaSDisparity(tmp_path / "none.pt")
    with pytest.raises(XenError, match="TorchScript file"):
        make_depth_provider({"name": "midas"})
