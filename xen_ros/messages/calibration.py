"""The latched calibration topic (``xen/<expert>/calibration``): ``std_msgs/String`` holding the JSON of
:meth:`xen_core.scores.calibration.Calibration.to_dict` restricted to the expert's score columns."""
from __future__ import annotations

import dataclasses
import json
from typing import Any, Sequence

from xen_core.errors import XenError
from xen_ros.messages.common import ConversionError


def calibration_to_msg(calibration: Any, columns: Sequence[str] | None = None):
    """A :class:`xen_core.scores.calibration.Calibration` -> ``std_msgs/String`` (JSON of ``to_dict()``).

    Args:
        calibration: The expert's calibration.
        columns: Keep only these score columns (an expert publishes its own: ``spec.columns``).

    Raises:
        XenError: A column in ``columns`` has no calibration.
    """
    from std_msgs.msg import String

    if columns is not None:
        missing = [c for c in columns if c not in calibration.columns]
        if missing:
            raise XenError(f"calibration has no {','.join(missing)} (has {','.join(calibration.columns) or 'none'})")
        # every setting but the columns travels (the low-pass start included: the fusion runs the fitted filter)
        calibration = dataclasses.replace(calibration, columns={c: calibration.columns[c] for c in columns})
    return String(data=json.dumps(calibration.to_dict()))


def msg_to_calibration(msg: Any):
    """``std_msgs/String`` of :func:`calibration_to_msg` -> :class:`xen_core.scores.calibration.Calibration`.

    Raises:
        ConversionError: ``calibration`` when the text is not JSON or not a xen calibration.
    """
    from xen_core.experts import SCORE_COLUMNS
    from xen_core.scores.calibration import Calibration

    try:
        d = json.loads(str(msg.data))
    except (json.JSONDecodeError, TypeError) as e:
        raise ConversionError("calibration", f"calibration message is not JSON ({e})") from None
    try:
        return Calibration.from_dict(d, "calibration message", known=SCORE_COLUMNS)
    except ConversionError:
        raise
    except (XenError, KeyError, TypeError, ValueError) as e:
        raise ConversionError("calibration", str(e)) from None
