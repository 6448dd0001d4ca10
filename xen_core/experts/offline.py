"""Offline scoring: a clip's model-rate frames through the same streaming scorers the nodes run.

:func:`clip_frames` turns a clip (a video or frame folder, and/or its tracks) into the model-rate
:class:`~xen_core.inputs.frame.Frame` stream that the generic expert node builds from messages;
:func:`score_frames` steps scorers over it with ``update(frame)`` and collects their columns into one
:class:`~xen_core.scores.io.ClipScores`. ``xen score``, ``xen evaluate``, ``xen calibrate`` and the
trainers' calibration all go through these two functions, which is why online equals offline.

**Schedule** (multi-rate ensemble). An expert of registry ``period`` k scores the frames 0, k, 2k, ...
after a reset (:class:`ScoreSchedule`) and only advances its state on the others (:func:`scheduled_update`);
the expert node runs the same two, so a slow expert's live scores equal these frame by frame.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, Sequence

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.experts import ExpertSpec, get
from xen_core.inputs.frame import Frame
from xen_core.scores.io import ClipScores

Boxes = Mapping[int, Sequence[float]]


def clip_frames(source: Any = None, tracks: Mapping[int, Boxes] | None = None, *, fps: float | None = None,
                model_rate_hz: float | None = MODEL_RATE_HZ, tracks_start: int = 1) -> Iterator[Frame]:
    """The model-rate frames of one clip.

    Args:
        source: A frames folder / video / ``PATH[@FPS][:FIRST-LAST]`` spec / ``video.Source``, or None
            for a tracks-only clip.
        tracks: ``{frame_number: {track_id: [cx, cy, w, h]}}`` (normalised, ``TrackClip.boxes``), or None
            when the clip has no box input (frames then carry ``boxes=None``).
        fps: Input frame rate when the source has none of its own (and for tracks-only clips).
        model_rate_hz: Model rate; frames are resampled by stamp (None or 0 keeps every frame).
        tracks_start: First frame number of a tracks-only clip (its stamp origin).

    Yields:
        Frames with ``index`` = the input frame number, ``stamp`` = seconds from the clip's first frame.
    """
    if source is not None:
        from xen_core.inputs.video import iter_frames

        for fr in iter_frames(source, fps, model_rate_hz):
            yield fr if tracks is None else Frame(fr.stamp, fr.image, tracks.get(fr.index, {}), fr.index)
        return
    if tracks is None:
        raise ValueError("clip_frames needs a frames source or tracks")
    if not fps:
        raise ValueError("a tracks-only clip needs its fps")
    from xen_core.inputs.timing import RateSubsampler

    sub = RateSubsampler(model_rate_hz or None)
    last = max(tracks) if tracks else tracks_start - 1
    for f in range(tracks_start, last + 1):
        t = (f - tracks_start) / fps
        if sub.update(t):
            yield Frame(t, None, tracks.get(f, {}), f)


class ScoreSchedule:
    """Which frames an expert of period ``period`` scores: 0, k, 2k, ... counted from :meth:`reset`.

    Args:
        period: Model-rate frames per scored frame (``ExpertSpec.period``; 1 = every frame).
    """

    def __init__(self, period: int = 1) -> None:
        if int(period) < 1:
            raise ValueError(f"period must be >= 1, got {period}")
        self.period = int(period)
        self.reset()

    def reset(self) -> None:
        """Start a new stream: the next frame is scored."""
        self.frames = 0

    def due(self) -> bool:
        """Advance by one frame; True when that frame is to be scored."""
        d = self.frames % self.period == 0
        self.frames += 1
        return d


def takes_score_flag(scorer: Any) -> bool:
    """The scorer's ``update`` has the ``score`` keyword (it can advance its state without scoring)."""
    import inspect

    try:
        return "score" in inspect.signature(scorer.update).parameters
    except (TypeError, ValueError):
        return False


def scheduled_update(scorer: Any, frame: Frame, due: bool, score_flag: bool | None = None) -> dict[str, Any]:
    """One frame through ``scorer`` under its schedule.

    Due: ``scorer.update(frame)``. Not due: ``scorer.update(frame, score=False)`` when it has that hook (it
    advances its causal state, e.g. the scene expert's flow, and returns the scores that come for free, maybe
    none), else ``scorer.update(frame)`` with its scores discarded (the state is right; nothing is saved).

    Args:
        scorer: A streaming scorer.
        frame: The model-rate frame.
        due: :meth:`ScoreSchedule.due` for this frame.
        score_flag: :func:`takes_score_flag` of the scorer (computed when None).
    """
    if due:
        return scorer.update(frame)
    if score_flag is None:
        score_flag = takes_score_flag(scorer)
    if score_flag:
        return dict(scorer.update(frame, score=False) or {})
    scorer.update(frame)
    return {}


def score_frames(scorers: Mapping[str, Any], frames: Iterable[Frame], progress: bool = False,
                 desc: str = "score", periods: Mapping[str, int] | None = None) -> ClipScores:
    """Step every scorer over the same frames (each reset first) and collect their columns.

    Args:
        scorers: ``{registry name: scorer}`` (``scene``, ``interaction``, ``behavior``, a baseline).
        frames: One clip's model-rate frames (:func:`clip_frames`).
        progress: A tqdm bar over the frames.
        desc: Its label.
        periods: ``{name: period}`` overriding the registry's ``period`` (the schedule of
            :class:`ScoreSchedule`); the expert node's ``period`` parameter is the live counterpart.

    Returns:
        ``ClipScores(frame numbers, {column: values})``, NaN where a scorer returned None or was not due.
    """
    from tqdm import tqdm

    specs: dict[str, ExpertSpec] = {name: get(name) for name in scorers}
    sched = {name: ScoreSchedule((periods or {}).get(name) or specs[name].period) for name in scorers}
    flags = {name: takes_score_flag(s) for name, s in scorers.items()}
    for s in scorers.values():
        s.reset()
    numbers: list[int] = []
    cols: dict[str, list[float]] = {c: [] for sp in specs.values() for c in sp.columns}
    for i, fr in enumerate(tqdm(frames, desc=desc, unit="frame", disable=not progress, leave=False)):
        numbers.append(fr.index if fr.index is not None else i)
        for name, s in scorers.items():
            out = scheduled_update(s, fr, sched[name].due(), flags[name])
            for c in specs[name].columns:
                v = out.get(c)
                cols[c].append(np.nan if v is None else float(v))
    return ClipScores(np.array(numbers, dtype=np.int64), {c: np.array(v, dtype=float) for c, v in cols.items()})


def score_track_clips(name: str, scorer: Any, clips: Mapping[str, Any], model_rate_hz: float | None = MODEL_RATE_HZ,
                      fps: float | None = None, progress: bool = False) -> dict[str, ClipScores]:
    """``{clip: ClipScores}`` of a box scorer run over tracks-only clips (``TrackClip``; frames without images).

    Args:
        name: The scorer's registry name (its columns).
        scorer: A box scorer (``frame_inputs`` has ``boxes``).
        clips: ``{clip name: TrackClip}``.
        model_rate_hz: Model rate (None keeps every frame).
        fps: Input rate override (else each clip's own).
        progress: A tqdm bar over the clips.
    """
    from tqdm import tqdm

    return {c: score_frames({name: scorer}, clip.frames(fps or clip.fps, model_rate_hz))
            for c, clip in tqdm(clips.items(), desc=f"score {name}", unit="clip", disable=not progress)}


def load_scorers(names: Sequence[str], checkpoints: str | Path | None = None, **options: Any) -> dict[str, Any]:
    """``{name: scorer}`` from the registry, each from ``<checkpoints>/<its checkpoint file>`` when that
    file exists, else from the shipped default; ``options`` as :meth:`ExpertSpec.build`."""
    out = {}
    for name in names:
        spec = get(name)
        path = Path(checkpoints) / spec.checkpoint if checkpoints is not None else None
        out[name] = spec.build(str(path) if path is not None and path.is_file() else None, **options)
    return out
