# xen ROS 2 graph: every parameter and topic name of every node, in one file.
# Used by `xen run --params config/xen.yaml` and `ros2 launch xen xen.launch.py params:=...`.
# Topic names are relative (resolved in the node's namespace) and can also be remapped
# with --ros-args -r old:=new. Empty checkpoint = the shipped default xen_core/weights/<expert>.pt.

# A plain `xen run --ros-args -p NAME:=V` beats every section of this file (xen run makes it node-named);
# `-p NODE:NAME:=V` sets one node. A name that is in no section here is refused.

/**:
  ros__parameters:
    autostart: true            # lifecycle: configure + activate at start; false (xen run --managed): wait for a manager
    qos_depth: 10              # history depth of subscriptions/publishers
    jump_threshold: 1.0        # (live) s: a stamp this much earlier than the last one = time jump (bag loop) -> reset
    diagnostics_period: 1.0    # (live) s between /diagnostics messages
    diagnostics_window: 10.0   # (live) s of recent history that set the /diagnostics level (a bad message: WARN that long)
    diagnostics_topic: diagnostics

# Expert nodes: one generic node per entry of the expert registry (xen_core.experts); every expert takes
# the parameters below (box ones only when it reads boxes, image ones only when it reads images).
# (live) = takes effect when set at run time; every other parameter is read-only.
scene_expert:
  ros__parameters:
    scores_topic: xen/scene/scores            # (DiagnosticArray) raw + normalised scores
    calibration_topic: xen/scene/calibration  # (String JSON, latched) the checkpoint's calibration
    scorer_class: ""           # advanced/testing: module:Class of a scorer with the expert API; "" = the real one
    checkpoint: ""             # .pt; "" = the shipped xen_core/weights/scene.pt (its calibration is published latched)
    threads: 1                 # intra-op threads of the model; the nodes' budgets sum to the 2 cores
    runtime: auto              # auto (fastest available) | torch | onnxruntime | openvino
    model_rate_hz: 10.0        # Hz the model was trained at; faster cameras are subsampled by stamp
    period: 0                  # model-rate frames per scored frame (multi-rate); 0 = the registry's (xen score/evaluate run the same)
    image_topic: camera/image_raw
    image_transport: raw       # raw (sensor_msgs/Image) | compressed (<image_topic>/compressed)
    image_qos: sensor_data     # sensor_data (best effort: matches reliable and best-effort publishers) | reliable | default
    jump_hold: 0.5             # (live) s a jump back waits for the next stamp; an isolated stray old stamp is dropped

interaction_expert:
  ros__parameters:
    scores_topic: xen/interaction/scores            # (DiagnosticArray) raw + normalised scores
    calibration_topic: xen/interaction/calibration  # (String JSON, latched) the checkpoint's calibration
    scorer_class: ""
    checkpoint: ""
    threads: 1
    model_rate_hz: 10.0
    period: 0
    boxes_topic: tracks
    boxes_type: pointcloud2    # pointcloud2 (the xen box cloud) | vision_msgs (Detection2DArray, when installed)
    boxes_qos: sensor_data
    image_width: 0             # (live) px the boxes refer to; 0 = from camera_info_topic
    image_height: 0            # (live)
    camera_info_topic: camera/camera_info
    camera_info_qos: sensor_data
    camera_info_wait: 2.0      # (live) s boxes wait for the first camera_info when the size is unknown (0: no wait)
    max_boxes: 256             # (live) more boxes in one frame are cut (counted as too_many_boxes); 0 = no limit
    jump_hold: 0.5             # (live)

behavior_expert:
  ros__parameters:
    scores_topic: xen/behavior/scores            # (DiagnosticArray) raw + normalised scores
    calibration_topic: xen/behavior/calibration  # (String JSON, latched) the checkpoint's calibration
    scorer_class: ""
    checkpoint: ""
    threads: 1
    model_rate_hz: 10.0
    period: 0
    boxes_topic: tracks
    boxes_type: pointcloud2
    boxes_qos: sensor_data
    image_width: 0             # (live) 0 = from the camera image, else camera_info_topic
    image_height: 0            # (live)
    camera_info_topic: camera/camera_info
    camera_info_qos: sensor_data
    camera_info_wait: 2.0      # (live)
    max_boxes: 256             # (live)
    jump_hold: 0.5             # (live)
    image_topic: camera/image_raw   # subscribed only when the model reads the image (flow or appearance)
    image_transport: raw
    image_qos: sensor_data
    pair_timeout: 0.5          # (live) s a box message waits for the image of its stamp

fusion:
  ros__parameters:
    # Score sources and their calibration topics come from the expert registry (xen_core.experts);
    # docs/fusion.md: alignment rule, health, watchdog, alarm policy. (live) = takes effect when set
    # at run time (ros2 param set /fusion ...); every other fusion parameter is read-only.
    columns: int,beh           # score columns fused: the shipped alarm (scene runs, publishes, is not fused); or ffp,str,int,beh, a variant S, SI, SIB (xen run sets it from --experts)
    start: immediate           # immediate (paper ★, filter from the first score) | all (Table 2)
    operating_point: shipped   # shipped (xen_core/weights/operating_point.json) | a file | paper (Sec. 5.2 rule)
    calibration_file: ""       # calibration JSON (xen calibrate) overriding the experts' published ones
    model_rate_hz: 10.0        # Hz grid: scores in the same 1/rate cell are one frame; watchdog rate
    max_wait: 0.5              # (live) s (node clock) a frame waits for every live expert; int or float
    period_wait: 0.0           # (live) ... and at most this many of an expert's periods (0 = max_wait only; --profile edge2: 1)
    stale_after: 1.0           # (live) s without a message -> expert stale; no fused frame -> blind
    alarm_when_blind: raise    # (live) raise (fail-safe) | hold (last fused alarm) | clear (false)
    alarm_mode: threshold      # (live) threshold (paper: score > tau) | hysteresis | k_of_n
    alarm_on_margin: 0.0       # (live) hysteresis: on above tau + margin
    alarm_off_margin: 0.0      # (live) hysteresis: off below tau - margin
    alarm_k: 3                 # (live) k_of_n: frames above tau needed (1 <= k <= n, checked in every mode)
    alarm_n: 5                 # (live) k_of_n: window in frames
    alarm_transient_local: true
    output_deadline: 0.3       # s (3 model periods) score/alarm/state offer as DDS deadline QoS; 0 = none (docs/ros.md)
    liveliness_lease: 1.0      # s lease of the AUTOMATIC liveliness they offer; 0 = the middleware's (infinite)
    score_topic: anomaly_score
    alarm_topic: anomaly_alarm
    state_topic: xen/fusion/state

# The track front-end (xen run --tracker): camera in, the box cloud on `tracks` out.
tracker:
  ros__parameters:
    image_topic: camera/image_raw
    image_transport: raw
    boxes_topic: tracks
    model_rate_hz: 10.0        # Hz tracked (by stamp, on the experts' k/rate grid); 0 = every frame
    tracker: bytetrack         # sort | bytetrack | ocsort | botsort
    detector_model: ""         # "" = the shipped xen_core/weights/detector.onnx
    tiles: 0                   # 0 = whole frame; 2 = also two strips (3x the time)
    threads: 1
    runtime: auto              # auto (INT8 on OpenVINO where a valid detector.int8.xml exists, else f32 on ONNX Runtime) | onnxruntime | openvino
    precision: auto            # auto | f32 | int8 (docs/runtime.md, detector)
    score_threshold: 0.3

# The overlay (xen run --overlay; off by default): what xen sees, on xen/overlay (sensor_msgs/Image rgb8).
overlay:
  ros__parameters:
    image_topic: camera/image_raw
    image_transport: raw
    boxes_topic: tracks
    state_topic: xen/fusion/state
    overlay_topic: xen/overlay
    trace_frames: 100          # (live) fused frames in the score trace
