"""Every ROS message <-> NumPy conversion of xen, in one place.

Only common_interfaces types are used on the wire (plus ``vision_msgs`` when
it can be imported):

* **Camera**: ``sensor_msgs/Image`` (``rgb8``, ``bgr8``, ``mono8``) or
  ``sensor_msgs/CompressedImage`` (JPEG/PNG) -> RGB ``uint8`` HxWx3
  (:func:`image_to_rgb`, :func:`compressed_to_rgb`).
* **Tracked boxes**: the *box cloud*, a ``sensor_msgs/PointCloud2`` with one
  point per tracked object and the fields (:data:`BOX_FIELDS`, little endian,
  ``height = 1``, ``width = N``, ``point_step = 28``)::

      offset  name      type     meaning
      0       track_id  INT32    track ID (unique within the frame)
      4       x         FLOAT32  box centre x, pixels
      8       y         FLOAT32  box centre y, pixels
      12      w         FLOAT32  box width, pixels
      16      h         FLOAT32  box height, pixels
      20      score     FLOAT32  detection confidence (optional on input, default 1)
      24      class_id  INT32    class (optional on input, default -1)

  The header stamp is the stamp of the image the boxes belong to. A frame
  with no object is a cloud with ``width = 0`` (it must still be sent: it is
  a frame). Readers accept any layout that has ``track_id x y w h`` (any
  numeric datatype, either endianness, extra fields ignored).
  ``vision_msgs/Detection2DArray`` converts to the same boxes
  (:func:`detections_to_boxes`: ``Detection2D.id`` = track ID,
  ``bbox.center.position`` / ``size_x`` / ``size_y``, ``results[0].hypothesis``).
* **Per-expert scores**: ``diagnostic_msgs/DiagnosticArray`` stamped with the
  source image stamp (and its ``frame_id``), one status per score named
  ``xen/ffp``, ``xen/str``, ``xen/int``, ``xen/beh`` with the key/values
  ``raw``, ``normalized``, ``valid`` (and for ``int``/``beh``: ``smoothed``,
  the low-passed raw score the fusion normalises); ``level`` is WARN when the
  expert alone is above its threshold tau (Sec. 5.1). Floats are written with
  ``repr`` so that they round-trip exactly; an invalid score (expert not
  ready, bad input, not scheduled) has ``valid = false`` and ``raw = nan``.
  Every status also carries ``period``, the expert's model-rate frames per
  scored frame (:func:`score_period`).
* **Fusion state** (``xen/fusion/state``): a ``DiagnosticArray`` with one
  status ``xen/fusion`` (level WARN while the alarm is on) whose values are,
  in this order: ``score``, ``threshold``, ``alarm`` (``true``/``false``, the
  gated alarm), ``alarm_raw`` (the paper's ``score > threshold``), one
  ``x_<expert>`` per Kalman state, ``x_s`` (= score), one ``norm_<expert>``
  per expert (the normalised observation fed to the filter, ``nan`` when
  missing), ``contributed`` (comma-separated experts whose score arrived),
  ``missing`` (experts waited for that did not arrive), ``reset`` (``true``
  on the first frame after a reset), then ``health`` (``ok``, ``degraded``:
  an expert missing or stale, ``blind``: no usable input for ``stale_after``),
  ``fused`` (``false`` for a watchdog heartbeat: no frame was fused, the
  stamp is the node clock, score and states are ``nan``) and ``stale``
  (comma-separated stale score sources), ``fresh`` (comma-separated columns
  whose last score is fresh: scored within its expert's period, issue 18)
  and one ``fresh_for_<expert>`` per column (seconds a score of it stays
  fresh, declared: its expert's period). ``level``: ERROR when blind, WARN
  while the alarm is on, else OK.
* **Calibration** (``xen/<expert>/calibration``, latched): ``std_msgs/String``
  holding ``json.dumps(Calibration.to_dict())`` restricted to that expert's
  score columns (:func:`calibration_to_msg`, :func:`msg_to_calibration`).

Conversion errors raise :class:`ConversionError`, whose ``reason`` is the
short key under which the nodes count bad messages in ``/diagnostics``.
"""
from __future__ import annotations

import dataclasses
import json
import math
import zlib
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from xen_core.errors import XenError

#: Raw image encodings the nodes write (and read).
IMAGE_ENCODINGS = ("rgb8", "bgr8", "mono8")
#: Raw image encodings the nodes read: the written ones, and 4-channel ones whose alpha is dropped.
#: Any other (``yuv422``, ``16UC1``, Bayer, ...) is a counted ``encoding`` error, never a guess.
READ_ENCODINGS = IMAGE_ENCODINGS + ("rgba8", "bgra8")
_CHANNELS = {"rgb8": 3, "bgr8": 3, "mono8": 1, "rgba8": 4, "bgra8": 4}

# sensor_msgs/PointField datatypes -> numpy
_PF = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}
INT32, FLOAT32 = 5, 7
#: The box-cloud layout written by :func:`boxes_to_cloud`: (name, offset, PointField datatype).
BOX_FIELDS = (("track_id", 0, INT32), ("x", 4, FLOAT32), ("y", 8, FLOAT32), ("w", 12, FLOAT32),
              ("h", 16, FLOAT32), ("score", 20, FLOAT32), ("class_id", 24, INT32))
BOX_POINT_STEP = 28
REQUIRED_BOX_FIELDS = ("track_id", "x", "y", "w", "h")
#: Score status names.
SCORE_PREFIX = "xen/"
FUSION_STATUS = "xen/fusion"


class ConversionError(XenError):
    """A message that cannot be converted; ``reason`` is the diagnostics counter key."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


# ----------------------------------------------------------------------------------------------- QoS
#: ``qos`` parameter values of a subscription (:func:`subscription_qos`).
QOS_KINDS = ("sensor_data", "reliable", "default")


def subscription_qos(kind: str = "sensor_data", depth: int = 10):
    """The QoS of an input subscription (camera, camera_info, boxes) from a parameter string.

    * ``sensor_data`` (default): best effort, volatile, keep last ``depth`` -- REP 2003's choice for
      sensor subscriptions. It matches **both** reliable and best-effort publishers (a best-effort
      subscription accepts a reliable writer; the converse does not hold), and volatile or
      transient-local ones; a slow node drops old frames instead of stalling the publisher.
    * ``reliable``: reliable, volatile, keep last ``depth``: every message of a reliable publisher
      (a bag replay), but no match with a best-effort publisher (most camera drivers and trackers).
    * ``default``: rclpy's default profile with this depth (reliable, volatile, keep last in Jazzy).

    Args:
        kind: One of :data:`QOS_KINDS`.
        depth: History depth (>= 1).

    Raises:
        XenError: Unknown kind or depth < 1 (one line, for a node parameter).
    """
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    if kind not in QOS_KINDS:
        raise XenError(f"qos must be one of {'|'.join(QOS_KINDS)}, got {kind!r}")
    if int(depth) < 1:
        raise XenError(f"qos depth must be >= 1, got {depth}")
    if kind == "default":
        return QoSProfile(depth=int(depth))
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=int(depth),
                      reliability=ReliabilityPolicy.BEST_EFFORT if kind == "sensor_data" else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


def qos_compatible(publisher: Any, subscription: Any) -> bool:
    """Whether a publisher and a subscription QoS connect (the request-vs-offered rule of DDS / ROS 2).

    A subscription asking for more than the publisher offers does not match: a reliable subscription
    needs a reliable publisher, a transient-local subscription a transient-local publisher. (Deadline
    and liveliness are not used by xen.)
    """
    from rclpy.qos import DurabilityPolicy, ReliabilityPolicy

    if (subscription.reliability == ReliabilityPolicy.RELIABLE
            and publisher.reliability == ReliabilityPolicy.BEST_EFFORT):
        return False
    if (subscription.durability == DurabilityPolicy.TRANSIENT_LOCAL
            and publisher.durability == DurabilityPolicy.VOLATILE):
        return False
    return True


# ----------------------------------------------------------------------------------------------- stamps
def stamp_to_ns(stamp: Any) -> int:
    """``builtin_interfaces/Time`` (rclpy or rosbags) -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def ns_to_stamp(ns: int):
    """Integer nanoseconds -> ``builtin_interfaces/Time``."""
    from builtin_interfaces.msg import Time

    ns = int(ns)
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def sec_to_ns(t: float) -> int:
    """Seconds (float) -> integer nanoseconds, rounded to the nearest ns."""
    return int(round(float(t) * 1e9))


def _header(stamp_ns: int, frame_id: str):
    from std_msgs.msg import Header

    return Header(stamp=ns_to_stamp(stamp_ns), frame_id=frame_id)


# ----------------------------------------------------------------------------------------------- images
def image_to_rgb(msg: Any) -> np.ndarray:
    """``sensor_msgs/Image`` -> RGB uint8 HxWx3 (a copy).

    Raises:
        ConversionError: ``encoding`` for an unsupported encoding, ``size`` when
            the dimensions, step or data length do not agree.
    """
    enc = str(msg.encoding).lower()
    if enc not in READ_ENCODINGS:
        raise ConversionError("encoding", f"unsupported image encoding {msg.encoding!r}; "
                                          f"expected one of {','.join(READ_ENCODINGS)}")
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    ch = _CHANNELS[enc]
    if h <= 0 or w <= 0:
        raise ConversionError("size", f"empty image {w}x{h}")
    if step < w * ch:
        raise ConversionError("size", f"image step {step} < width*channels {w * ch}")
    data = np.frombuffer(msg.data, dtype=np.uint8)
    if data.size < step * (h - 1) + w * ch:
        raise ConversionError("size", f"image data has {data.size} bytes, {w}x{h} {enc} with step {step} "
                                      f"needs {step * h}")
    if data.size >= step * h:
        rows = data[: step * h].reshape(h, step)
    else:  # the last row may be unpadded
        rows = np.zeros((h, step), np.uint8)
        rows.reshape(-1)[: data.size] = data
    img = rows[:, : w * ch].reshape(h, w, ch)
    if enc in ("rgb8", "rgba8"):
        return np.ascontiguousarray(img[:, :, :3])
    if enc in ("bgr8", "bgra8"):
        return np.ascontiguousarray(img[:, :, 2::-1])
    return np.repeat(img, 3, axis=2)


def compressed_to_rgb(msg: Any) -> np.ndarray:
    """``sensor_msgs/CompressedImage`` (any format OpenCV decodes) -> RGB uint8 HxWx3.

    Raises:
        ConversionError: ``decode`` when OpenCV cannot decode the data.
    """
    import cv2

    data = np.frombuffer(msg.data, dtype=np.uint8)
    img = cv2.imdecode(data, cv2.IMREAD_COLOR) if data.size else None
    if img is None:
        raise ConversionError("decode", f"cannot decode compressed image (format {msg.format!r}, {data.size} bytes)")
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def rgb_to_image(rgb: np.ndarray, stamp_ns: int = 0, frame_id: str = "camera", encoding: str = "rgb8"):
    """RGB uint8 HxWx3 -> ``sensor_msgs/Image`` in ``encoding`` (rgb8, bgr8 or mono8)."""
    from sensor_msgs.msg import Image

    rgb = _check_rgb(rgb)
    if encoding == "rgb8":
        px = rgb
    elif encoding == "bgr8":
        px = rgb[:, :, ::-1]
    elif encoding == "mono8":
        import cv2

        px = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
    else:
        raise XenError(f"cannot write image encoding {encoding!r}; choose from {','.join(IMAGE_ENCODINGS)}")
    px = np.ascontiguousarray(px)
    h, w = px.shape[:2]
    return Image(header=_header(stamp_ns, frame_id), height=h, width=w, encoding=encoding, is_bigendian=0,
                 step=int(px.strides[0]), data=px.tobytes())


def rgb_to_compressed(rgb: np.ndarray, stamp_ns: int = 0, frame_id: str = "camera", fmt: str = "jpeg",
                      quality: int = 95):
    """RGB uint8 HxWx3 -> ``sensor_msgs/CompressedImage`` (``jpeg`` or ``png``)."""
    import cv2
    from sensor_msgs.msg import CompressedImage

    rgb = _check_rgb(rgb)
    ext = {"jpeg": ".jpg", "jpg": ".jpg", "png": ".png"}.get(fmt)
    if ext is None:
        raise XenError(f"compressed format must be jpeg or png, got {fmt!r}")
    params = [cv2.IMWRITE_JPEG_QUALITY, int(quality)] if ext == ".jpg" else []
    ok, buf = cv2.imencode(ext, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), params)
    if not ok:
        raise XenError("OpenCV could not encode the image")
    return CompressedImage(header=_header(stamp_ns, frame_id), format="jpeg" if ext == ".jpg" else "png",
                           data=buf.tobytes())


def _check_rgb(rgb: np.ndarray) -> np.ndarray:
    rgb = np.asarray(rgb)
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise XenError(f"expected an RGB uint8 HxWx3 image, got {rgb.dtype} {rgb.shape}")
    return rgb


def camera_info(width: int, height: int, stamp_ns: int = 0, frame_id: str = "camera"):
    """A minimal ``sensor_msgs/CameraInfo`` carrying the image size (no intrinsics)."""
    from sensor_msgs.msg import CameraInfo

    return CameraInfo(header=_header(stamp_ns, frame_id), width=int(width), height=int(height))


# ----------------------------------------------------------------------------------------------- boxes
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
    return PointCloud2(header=_header(stamp_ns, frame_id), height=1, width=n, fields=fields, is_bigendian=False,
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


# ----------------------------------------------------------------------------------------------- scores
def fmt_float(v: float | None) -> str:
    """A float as text that round-trips exactly (``nan`` for None)."""
    return "nan" if v is None or not math.isfinite(float(v)) else repr(float(v))


def parse_float(text: str) -> float | None:
    """Inverse of :func:`fmt_float`: None for ``nan``/empty/unparseable."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


@dataclass
class ScoreValue:
    """One expert score as published: ``raw`` (None = no score), its normalised value and WARN flag."""

    raw: float | None
    normalized: float | None = None
    warn: bool = False
    smoothed: float | None = None
    message: str = ""


def scores_to_diagnostic(stamp_ns: int, frame_id: str, scores: Mapping[str, ScoreValue], hardware_id: str = "",
                         extra: Mapping[str, str] | None = None):
    """Per-expert scores -> ``DiagnosticArray`` (one status ``xen/<expert>`` per score)."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    arr = DiagnosticArray(header=_header(stamp_ns, frame_id))
    for name, s in scores.items():
        valid = s.raw is not None and math.isfinite(s.raw)
        kv = [KeyValue(key="raw", value=fmt_float(s.raw)), KeyValue(key="normalized", value=fmt_float(s.normalized)),
              KeyValue(key="valid", value="true" if valid else "false")]
        if s.smoothed is not None or name in ("int", "beh"):
            kv.append(KeyValue(key="smoothed", value=fmt_float(s.smoothed)))
        for k, v in (extra or {}).items():
            kv.append(KeyValue(key=k, value=str(v)))
        arr.status.append(DiagnosticStatus(
            level=DiagnosticStatus.WARN if (valid and s.warn) else DiagnosticStatus.OK,
            name=SCORE_PREFIX + name, message=s.message or ("above threshold" if valid and s.warn else
                                                              ("" if valid else "no score")),
            hardware_id=hardware_id, values=kv))
    return arr


def diagnostic_to_scores(msg: Any) -> tuple[int, dict[str, float | None]]:
    """``DiagnosticArray`` of expert scores -> ``(stamp_ns, {expert: raw or None})``.

    Statuses not named ``xen/<expert>`` are ignored.

    Raises:
        ConversionError: ``scores`` when no status is a xen score.
    """
    from xen_core.experts import FUSED_COLUMNS as EXPERTS

    out: dict[str, float | None] = {}
    for st in msg.status:
        name = str(st.name)
        if not name.startswith(SCORE_PREFIX) or name[len(SCORE_PREFIX):] not in EXPERTS:
            continue
        vals = {kv.key: kv.value for kv in st.values}
        raw = parse_float(vals.get("raw", "nan")) if vals.get("valid", "true") == "true" else None
        out[name[len(SCORE_PREFIX):]] = raw
    if not out:
        raise ConversionError("scores", "score message has no xen/<expert> status")
    return stamp_to_ns(msg.header.stamp), out


def score_period(msg: Any) -> int | None:
    """The ``period`` (model-rate frames per score) an expert's score message declares, None without one."""
    for st in msg.status:
        if str(st.name).startswith(SCORE_PREFIX):
            for kv in st.values:
                if kv.key == "period":
                    try:
                        k = int(kv.value)
                    except ValueError:
                        raise ConversionError("scores", f"score message period {kv.value!r} is not an integer") \
                            from None
                    if k < 1:
                        raise ConversionError("scores", f"score message period {k} is below 1")
                    return k
            return None
    return None


#: Health values of the fusion state.
HEALTH = ("ok", "degraded", "blind")


def fusion_state_to_msg(stamp_ns: int, frame_id: str, step: Any, alarm: bool, missing: Sequence[str] = (),
                        reset: bool = False, hardware_id: str = "fusion", health: str = "ok",
                        stale: Sequence[str] = (), experts: Sequence[str] = (), threshold: float | None = None,
                        fresh: Sequence[str] | None = None, fresh_for: Mapping[str, float] | None = None):
    """A :class:`xen_core.fusion.kalman.FusionStep` -> the fusion-state ``DiagnosticArray`` (layout in the module doc).

    ``step = None`` is a watchdog heartbeat (``fused = false``): ``experts`` names the ``x_``/``norm_``
    keys (all ``nan``) and ``threshold`` the ensemble threshold. ``fresh``: the columns with a fresh score
    (key ``fresh``; default: those that contributed); ``fresh_for``: ``{column: seconds a score stays fresh}``
    (keys ``fresh_for_<column>``, the declared period of its expert).
    """
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    if health not in HEALTH:
        raise XenError(f"health must be one of {','.join(HEALTH)}, got {health!r}")
    if step is None:
        nan = float("nan")
        kv = [("score", "nan"), ("threshold", fmt_float(threshold)), ("alarm", "true" if alarm else "false"),
              ("alarm_raw", "false")]
        kv += [(f"x_{e}", "nan") for e in experts] + [("x_s", "nan")] + [(f"norm_{e}", fmt_float(nan))
                                                                         for e in experts]
        kv += [("contributed", ""), ("missing", ",".join(missing)), ("reset", "false")]
    else:
        kv = [("score", fmt_float(step.score)), ("threshold", fmt_float(step.threshold)),
              ("alarm", "true" if alarm else "false"), ("alarm_raw", "true" if step.alarm else "false")]
        kv += [(f"x_{e}", fmt_float(v)) for e, v in step.states.items()]
        kv += [("x_s", fmt_float(step.score))]
        kv += [(f"norm_{e}", fmt_float(v)) for e, v in step.normalized.items()]
        kv += [("contributed", ",".join(step.contributed)), ("missing", ",".join(missing)),
               ("reset", "true" if reset else "false")]
    if fresh is None:
        fresh = () if step is None else step.contributed
    kv += [("health", health), ("fused", "false" if step is None else "true"), ("stale", ",".join(stale)),
           ("fresh", ",".join(fresh))]
    kv += [(f"fresh_for_{e}", fmt_float(v)) for e, v in (fresh_for or {}).items()]
    level = (DiagnosticStatus.ERROR if health == "blind" else DiagnosticStatus.WARN if alarm
             else DiagnosticStatus.OK)
    message = "; ".join(m for m in ("alarm" if alarm else "", "" if health == "ok" else health) if m)
    st = DiagnosticStatus(level=level, name=FUSION_STATUS, message=message, hardware_id=hardware_id,
                          values=[KeyValue(key=k, value=v) for k, v in kv])
    return DiagnosticArray(header=_header(stamp_ns, frame_id), status=[st])


def msg_to_fusion_state(msg: Any) -> tuple[int, dict[str, Any]]:
    """The fusion-state ``DiagnosticArray`` -> ``(stamp_ns, {key: float | bool | str})``.

    Raises:
        ConversionError: ``state`` when there is no ``xen/fusion`` status.
    """
    for st in msg.status:
        if st.name == FUSION_STATUS:
            out: dict[str, Any] = {}
            for kv in st.values:
                if kv.value in ("true", "false"):
                    out[kv.key] = kv.value == "true"
                elif kv.key in ("contributed", "missing", "stale", "fresh"):
                    out[kv.key] = tuple(x for x in kv.value.split(",") if x)
                elif kv.key == "health":
                    out[kv.key] = kv.value
                else:
                    v = parse_float(kv.value)
                    out[kv.key] = math.nan if v is None else v
            return stamp_to_ns(msg.header.stamp), out
    raise ConversionError("state", "no xen/fusion status in the message")


def diagnostic_status(name: str, level: str, message: str, values: Mapping[str, Any], hardware_id: str = ""):
    """A ``DiagnosticStatus`` with ``level`` ``ok``/``warn``/``error``/``stale`` and stringified values."""
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

    lv = {"ok": DiagnosticStatus.OK, "warn": DiagnosticStatus.WARN, "error": DiagnosticStatus.ERROR,
          "stale": DiagnosticStatus.STALE}[level]
    return DiagnosticStatus(level=lv, name=name, message=message, hardware_id=hardware_id,
                            values=[KeyValue(key=str(k), value=v if isinstance(v, str) else
                                             (f"{v:.6g}" if isinstance(v, float) else str(v)))
                                    for k, v in values.items()])


# ----------------------------------------------------------------------------------------------- calibration
def calibration_to_msg(calibration: Any, columns: Sequence[str] | None = None):
    """A :class:`xen_core.scores.calibration.Calibration` -> ``std_msgs/String`` (JSON of ``to_dict()``).

    Args:
        calibration: The expert's calibration.
        columns: Keep only these score columns (an expert publishes its own: ``spec.columns``).

    Raises:
        XenError: A column in ``columns`` has no calibration.
    """
    from std_msgs.msg import String

    from xen_core.scores.calibration import Calibration

    if columns is not None:
        missing = [c for c in columns if c not in calibration.experts]
        if missing:
            raise XenError(f"calibration has no {','.join(missing)} (has {','.join(calibration.experts) or 'none'})")
        # every setting but the columns travels (the low-pass start included: the fusion runs the fitted filter)
        calibration = dataclasses.replace(calibration, experts={c: calibration.experts[c] for c in columns})
    return String(data=json.dumps(calibration.to_dict()))


def msg_to_calibration(msg: Any):
    """``std_msgs/String`` of :func:`calibration_to_msg` -> :class:`xen_core.scores.calibration.Calibration`.

    Raises:
        ConversionError: ``calibration`` when the text is not JSON or not a xen calibration.
    """
    from xen_core.scores.calibration import Calibration

    try:
        d = json.loads(str(msg.data))
    except (json.JSONDecodeError, TypeError) as e:
        raise ConversionError("calibration", f"calibration message is not JSON ({e})") from None
    try:
        return Calibration.from_dict(d, "calibration message")
    except ConversionError:
        raise
    except (XenError, KeyError, TypeError, ValueError) as e:
        raise ConversionError("calibration", str(e)) from None
