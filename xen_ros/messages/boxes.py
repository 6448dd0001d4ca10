"""Tracked boxes: the *box cloud* (``sensor_msgs/PointCloud2``, layout :data:`BOX_FIELDS`) and
``vision_msgs/Detection2DArray`` <-> :class:`Boxes` (see :mod:`xen_ros.messages` for the wire format)."""
from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from xen_core.errors import XenError
from xen_ros.messages.common import ConversionError, header

# sensor_msgs/PointField datatypes -> numpy
_PF = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}
INT32, FLOAT32 = 5, 7
#: The box-cloud layout written by :func:`boxes_to_cloud`: (name, offset, PointField datatype).
BOX_FIELDS = (("track_id", 0, INT32), ("x", 4, FLOAT32), ("y", 8, FLOAT32), ("w", 12, FLOAT32),
              ("h", 16, FLOAT32), ("score", 20, FLOAT32), ("class_id", 24, INT32))
BOX_POINT_STEP = 28
REQUIRED_BOX_FIELDS = ("track_id", "x", "y", "w", "h")


@dataclass
class Boxes:
    """The tracked boxes of one frame, in pixels.

    Attributes:
        track_id: int64 (N,).
        xywh: float64 (N, 4): centre x, centre y, width, height in pixels.
        score: float64 (N,).
        class_id: int64 (N,).
        duplicates: Boxes dropped because their track ID repeated in the frame.
    """

    track_id: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    xywh: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    score: np.ndarray = field(default_factory=lambda: np.zeros(0))
    class_id: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    duplicates: int = 0

    def __len__(self) -> int:
        return len(self.track_id)

    @classmethod
    def from_pixels(cls, rows: Iterable[Sequence[float]]) -> "Boxes":
        """From rows ``(track_id, cx, cy, w, h[, score[, class_id]])`` in pixels."""
        rows = [list(r) for r in rows]
        tid = np.array([int(r[0]) for r in rows], np.int64)
        xywh = np.array([[float(v) for v in r[1:5]] for r in rows], float).reshape(-1, 4)
        score = np.array([float(r[5]) if len(r) > 5 else 1.0 for r in rows], float)
        cls_ = np.array([int(r[6]) if len(r) > 6 else -1 for r in rows], np.int64)
        return cls(tid, xywh, score, cls_)

    def dedup(self) -> "Boxes":
        """Keep the first box of each track ID; count the others in ``duplicates``."""
        _, first = np.unique(self.track_id, return_index=True)
        if len(first) == len(self.track_id):
            return self
        keep = np.sort(first)
        return Boxes(self.track_id[keep], self.xywh[keep], self.score[keep], self.class_id[keep],
                     self.duplicates + len(self.track_id) - len(keep))

    def limit(self, max_boxes: int) -> tuple["Boxes", int]:
        """At most ``max_boxes`` boxes (the most confident, stable order); returns (boxes, dropped)."""
        n = len(self)
        if max_boxes <= 0 or n <= max_boxes:
            return self, 0
        keep = np.sort(np.argsort(-np.nan_to_num(self.score, nan=-np.inf), kind="stable")[:max_boxes])
        return Boxes(self.track_id[keep], self.xywh[keep], self.score[keep], self.class_id[keep],
                     self.duplicates), n - max_boxes

    def normalized(self, width: int, height: int) -> dict[int, list[float]]:
        """``{track_id: [cx, cy, w, h]}`` divided by the image size, as the experts take them (Sec. 4.2).

        Non-finite values pass through unchanged: the experts' own sanitiser
        (``xen_core.inputs.tracks.sanitize_boxes``) drops and counts them, as offline.
        """
        if width <= 0 or height <= 0:
            raise XenError(f"image size must be positive, got {width}x{height}")
        scale = np.array([width, height, width, height], float)
        return {int(t): list(map(float, b / scale)) for t, b in zip(self.track_id, self.xywh)}

    @classmethod
    def from_normalized(cls, boxes: Mapping[int, Sequence[float]], width: int, height: int) -> "Boxes":
        """The inverse of :meth:`normalized` (score 1, class -1)."""
        rows = [(t, b[0] * width, b[1] * height, b[2] * width, b[3] * height) for t, b in sorted(boxes.items())]
        return cls.from_pixels(rows)


def boxes_to_cloud(boxes: Boxes, stamp_ns: int = 0, frame_id: str = "camera"):
    """:class:`Boxes` -> the box cloud (``sensor_msgs/PointCloud2``, layout :data:`BOX_FIELDS`)."""
    from sensor_msgs.msg import PointCloud2, PointField

    n = len(boxes)
    dtype = np.dtype({"names": [f[0] for f in BOX_FIELDS], "formats": ["<" + _PF[f[2]] for f in BOX_FIELDS],
                      "offsets": [f[1] for f in BOX_FIELDS], "itemsize": BOX_POINT_STEP})
    arr = np.zeros(n, dtype)
    arr["track_id"] = boxes.track_id
    for i, k in enumerate("xywh"):
        arr[k] = boxes.xywh[:, i] if n else []
    arr["score"] = boxes.score
    arr["class_id"] = boxes.class_id
    fields = [PointField(name=name, offset=off, datatype=dt, count=1) for name, off, dt in BOX_FIELDS]
    return PointCloud2(header=header(stamp_ns, frame_id), height=1, width=n, fields=fields, is_bigendian=False,
                       point_step=BOX_POINT_STEP, row_step=BOX_POINT_STEP * n, data=arr.tobytes(),
                       is_dense=bool(np.isfinite(boxes.xywh).all()))


def cloud_to_boxes(msg: Any) -> Boxes:
    """The box cloud (``sensor_msgs/PointCloud2``) -> :class:`Boxes` (duplicate IDs dropped and counted).

    A cloud without points and data (``width * height == 0``) is a frame with no objects, also when it has no
    ``fields`` (a tracker's empty message): scored as a frame without boxes, never a bad message.

    Raises:
        ConversionError: ``fields`` when a required field is missing or has an
            unknown datatype, ``size`` when the data length disagrees with the layout.
    """
    if int(msg.width) * int(msg.height) == 0 and not len(msg.data):
        return Boxes()  # an empty cloud is "no objects" (what trackers send), whatever its fields say
    fields = {f.name: f for f in msg.fields}
    missing = [k for k in REQUIRED_BOX_FIELDS if k not in fields]
    if missing:
        raise ConversionError("fields", f"box cloud lacks field(s) {','.join(missing)} "
                                        f"(has {','.join(fields) or 'none'})")
    order = ">" if msg.is_bigendian else "<"
    names, formats, offsets = [], [], []
    for k in ("track_id", "x", "y", "w", "h", "score", "class_id"):
        f = fields.get(k)
        if f is None:
            continue
        if int(f.datatype) not in _PF or int(f.count) not in (0, 1):
            raise ConversionError("fields", f"box cloud field {k!r} has datatype {f.datatype} count {f.count}")
        names.append(k)
        formats.append(order + _PF[int(f.datatype)])
        offsets.append(int(f.offset))
    step = int(msg.point_step)
    n = int(msg.width) * int(msg.height)
    try:
        dtype = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": step})
    except (ValueError, TypeError) as e:
        raise ConversionError("fields", f"box cloud fields do not fit point_step {step} ({e})") from None
    data = np.frombuffer(msg.data, dtype=np.uint8)
    if n == 0:
        return Boxes()
    row = int(msg.row_step) if int(msg.height) > 1 else step * int(msg.width)
    if row < step * int(msg.width) or data.size < row * (int(msg.height) - 1) + step * int(msg.width):
        raise ConversionError("size", f"box cloud data has {data.size} bytes, {n} points of {step} need "
                                      f"{n * step}")
    if int(msg.height) == 1:
        arr = np.frombuffer(data[: step * n].tobytes(), dtype)
    else:
        arr = np.concatenate([np.frombuffer(data[r * row: r * row + step * int(msg.width)].tobytes(), dtype)
                              for r in range(int(msg.height))])
    tid = arr["track_id"].astype(np.float64)
    if not np.isfinite(tid).all():
        raise ConversionError("fields", "box cloud has a non-finite track_id")
    xywh = np.stack([arr[k].astype(np.float64) for k in "xywh"], axis=1)
    score = arr["score"].astype(np.float64) if "score" in names else np.ones(n)
    cls_ = arr["class_id"].astype(np.int64) if "class_id" in names else -np.ones(n, np.int64)
    return Boxes(tid.astype(np.int64), xywh, score, cls_).dedup()


def _track_int(text: str) -> int:
    """A Detection2D ``id`` (string) as an integer track ID (stable CRC32 for non-numeric IDs)."""
    try:
        return int(str(text).strip())
    except ValueError:
        return zlib.crc32(str(text).encode()) & 0x7FFFFFFF


def detections_to_boxes(msg: Any) -> Boxes:
    """``vision_msgs/Detection2DArray`` (rclpy or rosbags object) -> :class:`Boxes`.

    ``Detection2D.id`` is the track ID (a non-numeric ID maps to a stable
    CRC32); ``bbox.center.position.{x,y}``, ``bbox.size_x/size_y`` the box in
    pixels; ``results[0].hypothesis.{score,class_id}`` the confidence and class
    (class -1 when not an integer).
    """
    rows = []
    for d in msg.detections:
        c = d.bbox.center
        pos = getattr(c, "position", c)  # vision_msgs 4 (Jazzy): center.position; older: center.x
        score, cls_ = 1.0, -1
        if len(d.results):
            hyp = getattr(d.results[0], "hypothesis", d.results[0])
            score = float(getattr(hyp, "score", 1.0))
            try:
                cls_ = int(str(getattr(hyp, "class_id", "-1")))
            except ValueError:
                cls_ = -1
        rows.append((_track_int(d.id), float(pos.x), float(pos.y), float(d.bbox.size_x), float(d.bbox.size_y),
                     score, cls_))
    return Boxes.from_pixels(rows).dedup()


def vision_msgs_available() -> bool:
    """True when ``vision_msgs`` can be imported."""
    try:
        import vision_msgs.msg  # noqa: F401
    except ImportError:
        return False
    return True
