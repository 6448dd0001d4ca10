"""RoIAlign (He et al., Mask R-CNN) of a dense field inside boxes, in plain PyTorch.

torchvision is not a dependency of xen. This is ``torchvision.ops.roi_align`` with
``aligned=True`` and a fixed ``sampling_ratio``: each of the ``out x out`` bins of a box
is the mean of ``sampling_ratio x sampling_ratio`` bilinear samples at the regular points
inside the bin. Coordinates are continuous pixels (pixel ``i`` covers ``[i, i + 1)``, its
centre is ``i + 0.5``). Samples outside the field take the nearest border value
(``grid_sample(padding_mode="border")``), so a box that is partly out of the image sees
the edge flow instead of zeros.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F


def roi_align(field: torch.Tensor, boxes: torch.Tensor, out: int = 5, sampling_ratio: int = 2) -> torch.Tensor:
    """Pool a (C, H, W) field inside N boxes.

    Args:
        field: (C, H, W) feature or flow field.
        boxes: (N, 4) boxes ``[x1, y1, x2, y2]`` in continuous pixel coordinates of ``field``.
        out: Output bins per side (5 for the behavior expert's 5x5 flow features).
        sampling_ratio: Samples per bin side.

    Returns:
        (N, C, out, out).
    """
    c, h, w = field.shape
    n = boxes.shape[0]
    if n == 0:
        return field.new_zeros(0, c, out, out)
    s = out * sampling_ratio
    frac = (torch.arange(s, dtype=field.dtype, device=field.device) + 0.5) / s  # sample points in [0, 1]
    x1, y1, x2, y2 = boxes.to(field.dtype).unbind(-1)
    xs = x1[:, None] + frac[None] * (x2 - x1)[:, None]  # (N, s)
    ys = y1[:, None] + frac[None] * (y2 - y1)[:, None]
    # grid_sample with align_corners=False: -1 is the left edge of pixel 0, +1 the right edge of pixel W-1.
    gx = (xs / w * 2 - 1)[:, None, :].expand(n, s, s)
    gy = (ys / h * 2 - 1)[:, :, None].expand(n, s, s)
    grid = torch.stack([gx, gy], dim=-1).reshape(1, n * s, s, 2)
    v = F.grid_sample(field[None], grid, mode="bilinear", padding_mode="border", align_corners=False)
    v = v.reshape(c, n, s, s).permute(1, 0, 2, 3)
    return F.avg_pool2d(v, sampling_ratio)


def roi_align_auto(field: torch.Tensor, boxes: torch.Tensor, out: int = 5, sampling_ratio: int = 2) -> torch.Tensor:
    """torchvision's RoIAlign when installed, else :func:`roi_align` (same result inside the field)."""
    try:
        from torchvision.ops import roi_align as tv_roi_align
    except ImportError:
        return roi_align(field, boxes, out, sampling_ratio)
    rois = torch.cat([boxes.new_zeros(len(boxes), 1), boxes], dim=1).to(field.dtype)
    return tv_roi_align(field[None], rois, out, 1.0, sampling_ratio, aligned=True)
