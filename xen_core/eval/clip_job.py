"""One clip's scoring in one process, as the serial path and every Ray worker run it.

:func:`score_one` makes the clip's missing front-end tracks first (:class:`FrontEnd`, its detector loaded once
per process), then scores the clip with the process's scorers (:func:`xen_core.eval.evaluate.score_clip`) and
returns the scores with what they cost and where they were made; an error is returned as one line, never raised,
so that a failed clip does not stop the others (:func:`xen_core.eval.parallel.score_clips`).
"""
from __future__ import annotations

import os
import time
import traceback
from pathlib import Path
from typing import Any, Mapping, Sequence


def error_line(e: BaseException) -> str:
    """``Type: first line of the message`` of an error (a failed clip's report)."""
    msg = str(e).strip().splitlines()
    return f"{type(e).__name__}: {msg[0] if msg else ''}".rstrip(": ")


class FrontEnd:
    """The track front-end of one process (detector + tracker, :class:`xen_core.inputs.track.Tracker`), its
    detector loaded once, on the first clip that needs it; makes a clip's cached front-end tracks when missing
    (:func:`xen_core.eval.datasets.make_auto_tracks`, as :func:`xen_core.eval.datasets.add_auto_tracks` does).
    """

    def __init__(self) -> None:
        self.trackers: dict[float, Any] = {}

    def ensure(self, clip, model_rate_hz: float) -> tuple[float, bool] | None:
        """Make ``clip.tracks`` at ``model_rate_hz`` unless the file is there.

        Returns:
            ``(seconds, loaded)``: the time it took and whether the detector was loaded for it (this process's
            first clip at that rate); None when the file was there.
        """
        if Path(clip.tracks).is_file():
            return None
        from xen_core.eval.datasets import make_auto_tracks
        from xen_core.inputs.track import Tracker

        t = time.perf_counter()
        tracker = self.trackers.get(model_rate_hz)
        loaded = tracker is None
        if loaded:
            tracker = self.trackers[model_rate_hz] = Tracker(model_rate_hz=model_rate_hz)
        make_auto_tracks(clip, clip.tracks, model_rate_hz, tracker, progress=False)
        return time.perf_counter() - t, loaded


def score_one(scorers: Mapping[str, Any], clip, names: Sequence[str] | None, model_rate_hz: float,
              tracks_rate: float | None = None, front_end: FrontEnd | None = None,
              where: Mapping[str, Any] | None = None):
    """``("ok", ClipScores, costs)`` or ``("error", line, traceback)``: an error never escapes.

    ``tracks_rate`` (with ``front_end``): first make the clip's missing front-end tracks at that rate. ``costs``:
    ``{"tracks_made", "tracks_s", "detector_loaded", "scoring_s", "frames"}`` and ``where`` (the process: node,
    host, pid).
    """
    from xen_core.eval.evaluate import score_clip

    try:
        made = front_end.ensure(clip, tracks_rate) if tracks_rate is not None and front_end is not None else None
        t = time.perf_counter()
        use = dict(scorers) if names is None else {n: scorers[n] for n in names}
        scores = score_clip(clip, use, model_rate_hz)
        costs = {"tracks_made": made is not None, "tracks_s": made[0] if made else 0.0,
                 "detector_loaded": bool(made and made[1]), "scoring_s": time.perf_counter() - t,
                 "frames": len(scores)}
        return ("ok", scores, {**costs, **(where or process_info(None))})
    except Exception as e:  # noqa: BLE001 - a clip's failure is reported, the others go on
        return ("error", error_line(e), traceback.format_exc())


def process_info(node: str | None) -> dict[str, Any]:
    """``{"node", "host", "pid"}`` of this process (``node``: its Ray node id, None outside Ray)."""
    import socket

    return {"node": node, "host": socket.gethostname(), "pid": os.getpid()}
