"""Every ROS message <-> NumPy conversion of xen, one module per message family:

* :mod:`~xen_ros.messages.images`, :mod:`~xen_ros.messages.boxes`, :mod:`~xen_ros.messages.diagnostics`
  (scores, fusion state, ``/diagnostics``), :mod:`~xen_ros.messages.calibration`;
* :mod:`~xen_ros.messages.common` (:class:`~xen_ros.messages.common.ConversionError`, stamps) and
  :mod:`~xen_ros.messages.qos`.

Import what you use from its module (this package re-exports nothing).

Only common_interfaces types are used on the wire (plus ``vision_msgs`` when
it can be imported):

* **Camera**: ``sensor_msgs/Image`` (``rgb8``, ``bgr8``, ``mono8``) or
  ``sensor_msgs/CompressedImage`` (JPEG/PNG) -> RGB ``uint8`` HxWx3
  (:func:`~xen_ros.messages.images.image_to_rgb`, :func:`~xen_ros.messages.images.compressed_to_rgb`).
* **Tracked boxes**: the *box cloud*, a ``sensor_msgs/PointCloud2`` with one
  point per tracked object and the fields (:data:`~xen_ros.messages.boxes.BOX_FIELDS`, little endian,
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
  (:func:`~xen_ros.messages.boxes.detections_to_boxes`: ``Detection2D.id`` = track ID,
  ``bbox.center.position`` / ``size_x`` / ``size_y``, ``results[0].hypothesis``).
* **Per-expert scores**: ``diagnostic_msgs/DiagnosticArray`` stamped with the
  source image stamp (and its ``frame_id``), one status per score named
  ``xen/ffp``, ``xen/str``, ``xen/int``, ``xen/beh`` with the key/values
  ``raw``, ``normalized``, ``valid`` (and for ``int``/``beh``: ``smoothed``,
  the low-passed raw score the fusion normalises); ``level`` is WARN when the
  expert alone is above its threshold tau (Sec. 5.1). Floats are written with
  ``repr`` so that they round-trip exactly; an invalid score (expert not
  ready, bad input, not scheduled) has ``valid = false``, ``raw = nan`` and
  ``nothing_to_score`` (``true`` when the expert looked and found nothing to
  score: no pair, no track long enough; :func:`~xen_ros.messages.diagnostics.nothing_to_score`).
  Every status also carries ``period``, the expert's model-rate frames per
  scored frame (:func:`~xen_ros.messages.diagnostics.score_period`).
* **Fusion state** (``xen/fusion/state``): a ``DiagnosticArray`` with one
  status ``xen/fusion`` (level WARN while the alarm is on) whose values are,
  in this order: ``score``, ``threshold``, ``alarm`` (``true``/``false``, the
  gated alarm), ``alarm_raw`` (the paper's ``score > threshold``), one
  ``x_<expert>`` per Kalman state, ``x_s`` (= score), one ``norm_<expert>``
  per expert (the normalised observation fed to the filter, ``nan`` when
  missing), ``contributed`` (comma-separated experts whose score arrived),
  ``missing`` (experts waited for that did not arrive), ``reset`` (``true``
  on the first frame after a reset), then ``health`` (``ok``, ``degraded``:
  an expert missing, stale, or without a score for bad input or its warm-up,
  ``blind``: no usable input for ``stale_after``),
  ``fused`` (``false`` for a watchdog heartbeat: no frame was fused, the
  stamp is the node clock, score and states are ``nan``) and ``stale``
  (comma-separated stale score sources), ``fresh`` (comma-separated columns
  whose last score is fresh: scored within its expert's period),
  ``nothing_to_score`` (comma-separated columns whose expert found nothing
  to score: not a fault, ``health`` stays ``ok``)
  and one ``fresh_for_<expert>`` per column (seconds a score of it stays
  fresh, declared: its expert's period). ``level``: ERROR when blind, WARN
  while the alarm is on, else OK.
* **Calibration** (``xen/<expert>/calibration``, latched): ``std_msgs/String``
  holding ``json.dumps(Calibration.to_dict())`` restricted to that expert's
  score columns (:func:`~xen_ros.messages.calibration.calibration_to_msg`,
  :func:`~xen_ros.messages.calibration.msg_to_calibration`).

Conversion errors raise :class:`~xen_ros.messages.common.ConversionError`, whose ``reason`` is the
short key under which the nodes count bad messages in ``/diagnostics``.
"""
