"""Object tracks: readers for the user formats, box sanitising and the streaming track buffer.

Both object experts (Sec. 4.2, 4.3) consume, per frame, a mapping
``track_id -> [cx, cy, w, h]`` with the box centre and size normalised by the
image width and height (Sec. 4.2: "Each bounding box is normalized with
respect to the dimensions of the images").

Readers (:func:`read_tracks`) turn the three user formats into
``{clip: TrackClip}``:

* ``csv``: MOT-style ``frame,track_id,label,x1,y1,x2,y2,score`` in pixels;
  the image size must be given (``--image-size WxH``).
* ``kitti``: KITTI tracking ``label_02`` text files
  (``frame track_id type truncated occluded alpha left top right bottom ...``);
  ``DontCare`` rows and ``track_id == -1`` are not objects. Image size 1242x375
  by default (the most common KITTI size).
* ``dota``: DoTA per-clip annotation JSON (``labels[].objects[]`` with
  ``obj_track_id`` and ``bbox`` x1y1x2y2 on 1280x720).

A file that cannot be read (missing file or column, a non-numeric or NaN
coordinate, no object at all) raises :class:`XenError` with a one-line reason.
Geometrically bad boxes (zero size, outside the image) are *kept* by the
readers and dropped, counted, by :func:`sanitize_boxes` inside the stream,
so that offline scoring sees exactly what the online node sees.
"""
from xen_core.inputs.tracks.buffer import TrackBuffer, TrackUpdate  # noqa: F401
from xen_core.inputs.tracks.readers import (clip_name, parse_image_size, read_csv_tracks,  # noqa: F401
                                             read_dota_tracks, read_kitti_tracks, read_tracks, split_clips)
from xen_core.inputs.tracks.types import (BAD_REASONS, DEFAULT_FPS, DEFAULT_IMAGE_SIZE, FORMATS,  # noqa: F401
                                          BadBoxCounter, Box, TrackClip, sanitize_boxes)

import numpy as np  # noqa: E402
from typing import Mapping  # noqa: E402


# transitional: replaced by xen_core.experts.offline.score_frames once every scorer takes update(frame)
def score_clips(scorer, clips: Mapping[str, TrackClip], column: str, rate_hz: float | None,
                fps: float | None = None, progress: bool = False, extra=None):
    """Run a streaming scorer frame by frame over clips: ``{clip: ClipScores}`` with NaN where it returned None.

    Args:
        scorer: An object with ``reset()`` and ``update(boxes, **kw) -> float | None``.
        clips: The clips.
        column: Scores column name (``int`` / ``beh``).
        rate_hz: Model rate; frames are resampled by stamp ``frame / fps`` (None keeps all).
        fps: Input rate override (else each clip's own).
        progress: Show a tqdm bar over the clips.
        extra: Optional ``callable(clip, frame) -> dict`` of extra ``update`` arguments (flow, image).
    """
    from tqdm import tqdm

    from xen_core.scores.io import ClipScores

    out = {}
    for name, clip in tqdm(clips.items(), desc=f"score {column}", unit="clip", disable=not progress):
        scorer.reset()
        if extra is not None and hasattr(extra, "reset"):
            extra.reset()
        frames, values = [], []
        for f, boxes in clip.iter_frames(fps or clip.fps, rate_hz):
            kw = extra(clip, f) if extra is not None else {}
            s = scorer.update(boxes, **kw)
            frames.append(f)
            values.append(np.nan if s is None else float(s))
        out[name] = ClipScores(np.array(frames, dtype=np.int64), {column: np.array(values, dtype=float)})
    return out
