"""The label-free cues (xen_core.experts.cues): looming against a hand-computed scale rate, ego motion
against a synthetic similarity field, prefix invariance of both, and their registry entries."""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.experts import get
from xen_core.experts.cues.egomotion import EgoMotionScorer, similarity_motion
from xen_core.experts.cues.looming import LoomingScorer
from xen_core.inputs.frame import Frame


def _boxes(n, rate=0.5, cx=0.5, h0=0.1):
    """A box whose width and height grow as exp(rate * t), t in seconds at 10 Hz: 1/TTC = rate."""
    return [{1: [cx, 0.6, h0 * np.exp(rate * k / 10), h0 * np.exp(rate * k / 10)]} for k in range(n)]


def test_looming_is_the_inverse_time_to_contact_of_a_box_ahead():
    s = LoomingScorer()
    out = [s.update(Frame(k / 10, boxes=b))["loom"] for k, b in enumerate(_boxes(12, rate=0.5))]
    assert out[0] is None and out[1] == 0.0  # fewer than min_points boxes of the track yet
    np.testing.assert_allclose(out[2:], 0.5, rtol=1e-9)


def test_looming_ignores_boxes_off_ahead_and_receding_ones():
    s = LoomingScorer()
    assert max(s.update(Frame(k / 10, boxes=b))["loom"] or 0 for k, b in enumerate(_boxes(10, cx=0.05))) == 0
    s.reset()
    assert max(s.update(Frame(k / 10, boxes=b))["loom"] or 0 for k, b in enumerate(_boxes(10, rate=-1.0))) == 0
    s.reset()
    assert s.update(Frame(0, boxes={}))["loom"] is None and s.update(Frame(0.1, boxes={}))["loom"] == 0.0


def test_similarity_motion_recovers_a_synthetic_field():
    h, w = 96, 160
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    x, y = (xs - (w - 1) / 2) / w, (ys - (h - 1) / 2) / w
    tx, ty, s, r = 0.01, -0.004, 0.03, 0.002
    flow = np.stack([tx + s * x - r * y, ty + s * y + r * x], -1) * w
    flow[40:50, 60:80] += 20  # an object moving on its own: dropped as an outlier
    np.testing.assert_allclose(similarity_motion(flow.astype(np.float32), step=2), [tx, ty, s, r], atol=2e-4)


def _frames(rng, n, jolt_at=None):
    base = (rng.random((200, 300, 3)) * 255).astype(np.uint8)
    import cv2

    base = cv2.GaussianBlur(base, (7, 7), 2)
    out = []
    for k in range(n):
        dx = 2 * k + (15 if jolt_at is not None and k >= jolt_at else 0)
        out.append(np.ascontiguousarray(base[20:180, 20 + dx % 60: 260 + dx % 60]))
    return out


def test_ego_motion_jolt_is_small_for_steady_motion_and_large_at_a_jolt(rng):
    s = EgoMotionScorer()
    steady = [s.update(Frame(k / 10, image=im))["jolt"] for k, im in enumerate(_frames(rng, 8))]
    assert steady[:2] == [None, None] and max(steady[2:]) < 0.005
    s.reset()
    jolt = [s.update(Frame(k / 10, image=im))["jolt"] for k, im in enumerate(_frames(rng, 8, jolt_at=5))]
    assert jolt[5] > 5 * max(steady[2:]) + 0.005  # the motion jumps between frames 4 and 5, and back


@pytest.mark.parametrize("name", ["looming", "egomotion"])
def test_prefix_invariance(name, rng):
    frames = [Frame(k / 10, image=im, boxes=b) for k, (im, b) in enumerate(zip(_frames(rng, 10), _boxes(10)))]
    s = get(name).build()
    full = [s.update(f) for f in frames]
    for n in (3, 7):
        s.reset()
        assert [s.update(f) for f in frames[:n]] == full[:n]


def test_registry_entries_build_without_a_shipped_file_and_refuse_unknown_config():
    from xen_core.errors import XenError

    for name in ("looming", "egomotion"):
        spec = get(name)
        assert not spec.fused and spec.scorer_class().expert == name
    with pytest.raises(XenError, match="unknown config"):
        LoomingScorer({"windw": 3})
