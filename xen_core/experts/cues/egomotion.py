r"""Ego motion: the jolt of the camera's own motion, from the global optical flow.

An impact, a hard brake or a swerve changes how the camera itself moves within a frame or two, which a
smooth drive does not. The global motion between consecutive model-rate frames is fitted as a similarity
flow field about the image centre,

.. math::
    u(x, y) = t_x + s\,x - r\,y, \qquad v(x, y) = t_y + s\,y + r\,x,

(:math:`x, y` in image widths from the centre; :math:`t` translation, :math:`s` zoom, the forward motion,
:math:`r` roll), by least squares on a grid of DIS flow vectors (OpenCV ``ultrafast`` at a small working
size), with the vectors whose residual is beyond 3 median deviations dropped once (independently moving
objects). The score is the change of :math:`g_t = (t_x, t_y, s, r)` from the previous frame,
:math:`\lVert g_t - g_{t-1} \rVert_2`, per frame: the camera's acceleration. None for the first two frames.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from xen_core.experts.cues.common import CueScorer
from xen_core.inputs.frame import Frame


def similarity_motion(flow: np.ndarray, step: int = 4) -> np.ndarray:
    """``(t_x, t_y, s, r)`` of the similarity field that best fits ``flow`` ((H, W, 2) px), in image widths.

    Least squares on every ``step``-th vector, then again without the vectors beyond 3 median absolute
    residuals (objects that move on their own).
    """
    h, w = flow.shape[:2]
    ys, xs = np.mgrid[0:h:step, 0:w:step]
    x = (xs.ravel() - (w - 1) / 2) / w
    y = (ys.ravel() - (h - 1) / 2) / w
    f = flow[::step, ::step].reshape(-1, 2) / w
    one, zero = np.ones_like(x), np.zeros_like(x)
    a = np.concatenate([np.stack([one, zero, x, -y], 1), np.stack([zero, one, y, x], 1)])
    b = np.concatenate([f[:, 0], f[:, 1]])
    g = np.linalg.lstsq(a, b, rcond=None)[0]
    res = np.abs(a @ g - b)
    keep = res <= 3 * max(float(np.median(res)), 1e-9) * 1.4826
    if keep.sum() >= 8:
        g = np.linalg.lstsq(a[keep], b[keep], rcond=None)[0]
    return g


class EgoMotionScorer(CueScorer):
    """``update(frame) -> {"jolt": the jolt of the camera's motion}`` (see the module docstring)."""

    expert = "egomotion"
    DEFAULTS: dict[str, Any] = {"size": [96, 160], "preset": "ultrafast", "step": 4}

    def __init__(self, config: dict[str, Any] | None = None, calibration=None) -> None:
        from xen_core.inputs.flow import DISFlow, FlowStream

        super().__init__(config, calibration)
        self.flows = FlowStream(DISFlow(self.config["preset"], tuple(self.config["size"])))
        self.reset()

    def reset(self) -> None:
        if hasattr(self, "flows"):
            self.flows.reset()
        self.prev: np.ndarray | None = None

    def update(self, frame: Frame) -> dict[str, float | None]:
        from xen_core.errors import XenError

        if frame.image is None:
            raise XenError("the ego-motion cue needs the frame's image")
        flow = self.flows.update(frame.image)
        if flow is None:
            return {"jolt": None}
        g = similarity_motion(flow, int(self.config["step"]))
        jolt = None if self.prev is None else float(np.linalg.norm(g - self.prev))
        self.prev = g
        return {"jolt": jolt}
