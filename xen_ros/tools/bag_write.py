"""``xen bag from-video``: a bag of a clip's images (+ CameraInfo) and, with tracks, its box clouds.

Boxes are always written as the box cloud (``sensor_msgs/PointCloud2``, the layout of
:data:`xen_ros.messages.boxes.BOX_FIELDS`), the type every xen node and tool reads.

Stamps are ``start + t`` with ``t = (number - first number) / fps`` the frame's stamp from
:func:`xen_core.inputs.video.iter_frames`; the bag's metadata records ``xen.fps``,
``xen.first_frame``, ``xen.start`` and ``xen.clip`` so that ``xen bag to-csv`` can map stamps back
to frame numbers: ``frame = first_frame + round((stamp - start) * fps)``.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from xen_core.errors import XenError
from xen_ros.tools.bag_common import CUSTOM_KEYS, DEFAULT_TOPICS, POINTCLOUD2, abs_topic, open_writer, typestore


def from_video(source: str, output: str | Path, tracks: str | None = None, tracks_format: str = "csv",
               fps: float | None = None, bag_rate_hz: float | None = None, start: float = 0.0,
               image_topic: str = DEFAULT_TOPICS["image"], info_topic: str = DEFAULT_TOPICS["info"],
               boxes_topic: str = DEFAULT_TOPICS["boxes"], transport: str = "raw", encoding: str = "rgb8",
               frame_id: str = "camera", storage: str = "mcap", progress: bool = True) -> dict[str, Any]:
    """Write a bag of a clip's frames (and tracked boxes).

    Args:
        source: Video file or frame folder (``PATH[@FPS][:FIRST-LAST]``).
        output: Bag folder to create.
        tracks: Optional tracks file (``xen_core.inputs.tracks`` formats); a box cloud is
            written for **every** frame (empty when the frame has no object).
        fps: Frame rate of a folder (a video's own rate wins).
        bag_rate_hz: Subsample to this rate in the bag (default: keep every frame; the
            nodes subsample by stamp themselves).
        start: Stamp (s) of the first frame.
        transport: ``raw`` (sensor_msgs/Image) or ``compressed`` (JPEG on ``<image_topic>/compressed``).
        encoding: Raw image encoding (rgb8, bgr8, mono8).

    Returns:
        Summary: frames, boxes, fps, first frame, image size, topics.
    """
    from rclpy.serialization import serialize_message
    from tqdm import tqdm

    from xen_core.inputs.video import iter_frames, parse_source, source_fps
    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.common import sec_to_ns
    from xen_ros.messages.images import camera_info, rgb_to_compressed, rgb_to_image

    src = parse_source(source, fps)
    in_fps = source_fps(src)
    frames = iter_frames(src, in_fps, bag_rate_hz or None)
    try:
        first = next(frames)
    except StopIteration:
        raise XenError(f"{source}: no frames") from None
    h, w = first.image.shape[:2]
    track_boxes = None
    if tracks:
        from xen_core.inputs.tracks import read_tracks

        clips = read_tracks(tracks, tracks_format, (w, h), in_fps)
        track_boxes = next(iter(clips.values())).boxes
    ts = typestore()
    writer = open_writer(output, storage)
    image_topic, info_topic, boxes_topic = abs_topic(image_topic), abs_topic(info_topic), abs_topic(boxes_topic)
    try:
        if transport == "compressed":
            img_conn = writer.add_connection(image_topic + "/compressed", "sensor_msgs/msg/CompressedImage",
                                             typestore=ts)
        elif transport == "raw":
            img_conn = writer.add_connection(image_topic, "sensor_msgs/msg/Image", typestore=ts)
        else:
            raise XenError(f"transport must be raw or compressed, got {transport!r}")
        info_conn = writer.add_connection(info_topic, "sensor_msgs/msg/CameraInfo", typestore=ts)
        box_conn = (writer.add_connection(boxes_topic, POINTCLOUD2, typestore=ts)
                    if track_boxes is not None else None)
        n = nboxes = 0
        bar = tqdm(desc=f"writing {output}", unit="frame", disable=not progress)

        def frames_all():
            yield first
            yield from frames

        for fr in frames_all():
            stamp = sec_to_ns(start + fr.stamp)
            if transport == "compressed":
                img = rgb_to_compressed(fr.image, stamp, frame_id)
            else:
                img = rgb_to_image(fr.image, stamp, frame_id, encoding)
            writer.write(img_conn, stamp, serialize_message(img))
            writer.write(info_conn, stamp, serialize_message(camera_info(fr.image.shape[1], fr.image.shape[0],
                                                                            stamp, frame_id)))
            if box_conn is not None:
                b = Boxes.from_normalized(track_boxes.get(fr.index, {}), w, h)
                nboxes += len(b)
                writer.write(box_conn, stamp, serialize_message(boxes_to_cloud(b, stamp, frame_id)))
            n += 1
            bar.update()
        bar.close()
        # Frame numbers follow the input's rate, also when the bag is subsampled (--rate).
        for k, v in zip(CUSTOM_KEYS, (repr(float(in_fps)), str(first.index), repr(float(start)), src.clip)):
            writer.set_custom_data(k, v)
    except BaseException:
        writer.close()
        raise
    writer.close()
    return {"frames": n, "boxes": nboxes, "fps": in_fps, "first_frame": first.index, "size": (w, h),
            "topics": [c.topic for c in (img_conn, info_conn, box_conn) if c is not None]}

