r"""Unsupervised ego / non-ego classification of a clip (Sec. 6.7).

For a clip of length :math:`T`, :math:`m^{exp}` is the mean of the highest
10% of the Kalman state :math:`x^{exp}_{1:T}` (at least one value). The
decision, eq. (classifier-decision):

.. math::
    y = \text{ego involved} \iff m^{ffp} + m^{str} > m^{int} + m^{beh}.
"""
from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from xen_core.errors import XenError
from xen_core.experts import FUSED_COLUMNS, get

TOP_FRACTION = 0.10
#: The Kalman state columns of Xen-SIB (``x_ffp, x_str, x_int, x_beh``).
STATE_COLUMNS = tuple(f"x_{c}" for c in FUSED_COLUMNS)
#: The ego side of eq. (classifier-decision): the scene expert's columns; the object experts' are the other side.
EGO_COLUMNS = get("scene").columns


def top_mean(x: np.ndarray, fraction: float = TOP_FRACTION) -> float:
    """Mean of the highest ``ceil(fraction * T)`` values (at least one)."""
    x = np.asarray(x, dtype=float)
    if len(x) == 0:
        raise XenError("cannot classify an empty clip")
    k = max(1, math.ceil(fraction * len(x)))
    return float(np.sort(x)[-k:].mean())


def classify_clip(states: Mapping[str, np.ndarray]) -> dict:
    """Classify one clip from its state columns ``x_ffp, x_str, x_int, x_beh``.

    Returns:
        ``{"m_ffp": .., "m_str": .., "m_int": .., "m_beh": .., "ego": bool, "class": "ego"|"non-ego"}``.
    """
    missing = [c for c in STATE_COLUMNS if c not in states]
    if missing:
        raise XenError(f"the classifier needs all four states (Xen-SIB); missing {','.join(missing)}")
    m = {c[2:]: top_mean(states[c]) for c in STATE_COLUMNS}
    # eq. (classifier-decision): m^ffp + m^str > m^int + m^beh
    ego = sum(m[c] for c in EGO_COLUMNS) > sum(v for c, v in m.items() if c not in EGO_COLUMNS)
    return {**{f"m_{k}": v for k, v in m.items()}, "ego": bool(ego), "class": "ego" if ego else "non-ego"}
