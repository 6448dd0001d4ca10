"""ROS 2 bags through the pure-Python ``rosbags`` library (sqlite3 and mcap; no rosbag2 needed).

The tools live in one module each; this module gathers them (``from xen_ros.tools import bag``):

* :mod:`xen_ros.tools.bag_common`: topics, storages, opening bags (a ``*.bag`` folder works), :func:`bag_info`;
* :mod:`xen_ros.tools.bag_write`: :func:`from_video` (images + CameraInfo + box clouds);
* :mod:`xen_ros.tools.bag_play`: :func:`play` at the bag's timing, optionally with ``/clock``;
* :mod:`xen_ros.tools.bag_record`: :func:`record` until SIGINT / SIGTERM, closing the bag cleanly;
* :mod:`xen_ros.tools.bag_csv`: :func:`to_csv` (scores CSV and fused CSV), :func:`read_outputs`, :func:`read_camera`;
* :mod:`xen_ros.tools.bag_calibrate`: :func:`scores_from_bags` (``xen calibrate --bag``, registered by the ``xen`` CLI);
* :mod:`xen_ros.tools.install`: :func:`config_file`, :func:`ensure_fastdds_profile`.

Importing this module is cheap (numpy, rclpy and rosbags load inside the functions).
"""
from __future__ import annotations

from xen_ros.tools.bag_common import (ANOMALY_TOPIC, BOX_TYPES, CUSTOM_KEYS, DEFAULT_TOPICS, POINTCLOUD2,  # noqa: F401
                                      SCORE_TOPICS, STATE_TOPIC, STORAGES, VISION_DETECTIONS, abs_topic, check_bag,
                                      bag_info, msg_class, open_reader, open_writer, read_custom_data, typestore)
from xen_ros.tools.install import config_file, ensure_fastdds_profile  # noqa: F401

from xen_ros.tools.bag_calibrate import scores_from_bags  # noqa: F401
from xen_ros.tools.bag_csv import read_camera, read_outputs, to_csv  # noqa: F401
from xen_ros.tools.bag_play import play  # noqa: F401
from xen_ros.tools.bag_record import record  # noqa: F401
from xen_ros.tools.bag_write import from_video  # noqa: F401
