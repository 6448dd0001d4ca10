"""The one unit every scorer consumes: a model-rate frame with its stamp, its image if any, its boxes if any.

A scorer's ``update(frame) -> dict[str, float | None]`` takes what it needs from the frame (the scene expert
the image, the interaction expert the boxes, the behavior expert both, computing flow from its previous frame
itself) and returns one value per score column of its registry entry (``None`` = not ready / nothing to score).
The same frames are built offline from a clip (``xen score``, ``xen evaluate``) and online from messages (the
generic expert node), which is why a live score equals the offline one.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np


@dataclass(frozen=True)
class Frame:
    """One model-rate frame.

    Attributes:
        stamp: Seconds on the clip (offline) or graph (online) clock.
        image: RGB ``uint8`` ``(H, W, 3)``, or None when the frame has no image (tracks only).
        boxes: ``{track_id: [cx, cy, w, h]}`` normalised by the image size (Sec. 4.2), or None when the
            frame has no box input (an empty mapping means "boxes given, no object").
        index: Frame number in its clip (offline bookkeeping), or None.
    """

    stamp: float
    image: np.ndarray | None = None
    boxes: Mapping[int, Sequence[float]] | None = None
    index: int | None = None
