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
coordinate, no object at all) raises :class:`~xen_core.errors.XenError` with a one-line reason.
Geometrically bad boxes (zero size, outside the image) are *kept* by the
readers and dropped, counted, by :func:`sanitize_boxes` inside the stream,
so that offline scoring sees exactly what the online node sees.
"""
from xen_core.inputs.tracks.buffer import TrackBuffer, TrackUpdate  # noqa: F401
from xen_core.inputs.tracks.readers import (clip_name, parse_image_size, read_csv_tracks,  # noqa: F401
                                             read_dota_tracks, read_kitti_tracks, read_tracks, split_clips)
from xen_core.inputs.tracks.types import (BAD_REASONS, DEFAULT_FPS, DEFAULT_IMAGE_SIZE, FORMATS,  # noqa: F401
                                          BadBoxCounter, Box, TrackClip, sanitize_boxes)
