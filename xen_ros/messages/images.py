"""Camera messages: ``sensor_msgs/Image`` (``rgb8``, ``bgr8``, ``mono8``; ``rgba8``/``bgra8`` read),
``sensor_msgs/CompressedImage`` (JPEG/PNG) <-> RGB ``uint8`` HxWx3, and ``sensor_msgs/CameraInfo``."""
from __future__ import annotations

from typing import Any

import numpy as np

from xen_core.errors import XenError
from xen_ros.messages.common import ConversionError, header

#: Raw image encodings the nodes write (and read).
IMAGE_ENCODINGS = ("rgb8", "bgr8", "mono8")
#: Raw image encodings the nodes read: the written ones, and 4-channel ones whose alpha is dropped.
#: Any other (``yuv422``, ``16UC1``, Bayer, ...) is a counted ``encoding`` error, never a guess.
READ_ENCODINGS = IMAGE_ENCODINGS + ("rgba8", "bgra8")
_CHANNELS = {"rgb8": 3, "bgr8": 3, "mono8": 1, "rgba8": 4, "bgra8": 4}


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
    return Image(header=header(stamp_ns, frame_id), height=h, width=w, encoding=encoding, is_bigendian=0,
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
    return CompressedImage(header=header(stamp_ns, frame_id), format="jpeg" if ext == ".jpg" else "png",
                           data=buf.tobytes())


def _check_rgb(rgb: np.ndarray) -> np.ndarray:
    rgb = np.asarray(rgb)
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise XenError(f"expected an RGB uint8 HxWx3 image, got {rgb.dtype} {rgb.shape}")
    return rgb


def camera_info(width: int, height: int, stamp_ns: int = 0, frame_id: str = "camera"):
    """A minimal ``sensor_msgs/CameraInfo`` carrying the image size (no intrinsics)."""
    from sensor_msgs.msg import CameraInfo

    return CameraInfo(header=header(stamp_ns, frame_id), width=int(width), height=int(height))
