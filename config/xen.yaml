# xen ROS 2 graph: every parameter and topic name of every node, in one file.
# Used by `xen run --params config/xen.yaml` and `ros2 launch xen xen.launch.py params:=...`.
# Topic names are relative (resolved in the node's namespace) and can also be remapped
# with --ros-args -r old:=new. Empty checkpoint = the shipped default xen_core/weights/<expert>.pt.

/**:
  ros__parameters:
    qos_depth: 10              # history depth of subscriptions/publishers
    jump_threshold: 1.0        # s: a stamp this much earlier than the last one = time jump (bag loop) -> reset
    diagnostics_period: 1.0    # s between /diagnostics messages
    diagnostics_topic: diagnostics

# Expert nodes: one generic node per entry of the expert registry (xen_core.experts); every expert takes
# the parameters below (box ones only when it reads boxes, image ones only when it reads images).
# (live) = takes effect when set at run time; every other parameter is read-only.
scene_expert:
  ros__parameters:
    checkpoint: ""             # .pt; "" = the shipped xen_core/weights/scene.pt (its calibration is published latched)
    threads: 1                 # intra-op threads of the model; the nodes' budgets sum to the 2 cores
    runtime: auto              # auto (fastest available) | torch | onnxruntime | openvino
    model_rate_hz: 10.0        # Hz the model was trained at; faster cameras are subsampled by stamp
    period: 0                  # model-rate frames per scored frame (multi-rate); 0 = the registry's (xen score/evaluate run the same)
    image_topic: camera/image_raw
    image_transport: raw       # raw (sensor_msgs/Image) | compressed (<image_topic>/compressed)
    image_qos: sensor_data     # sensor_data (best effort: matches reliable and best-effort publishers) | reliable | default

interaction_expert:
  ros__parameters:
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
    max_boxes: 256             # (live) more boxes in one frame are cut (counted as too_many_boxes); 0 = no limit

behavior_expert:
  ros__parameters:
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
    max_boxes: 256             # (live)
    image_topic: camera/image_raw   # subscribed only when the model reads the image (flow or appearance)
    image_transport: raw
    image_qos: sensor_data
    pair_timeout: 0.5          # (live) s a box message waits for the image of its stamp

fusion:
  ros__parameters:
    # Score sources and their calibration topics come from the expert registry (xen_core.experts);
    # docs/fusion.md: alignment rule, health, watchdog, alarm policy. (live) = takes effect when set
    # at run time (ros2 param set /fusion ...); every other fusion parameter is read-only.
    experts: ffp,str,int,beh   # or a variant S, SI, SIB (xen run sets it from --experts)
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
    alarm_k: 3                 # (live) k_of_n: frames above tau needed (1 <= k <= n)
    alarm_n: 5                 # (live) k_of_n: window in frames
    alarm_transient_local: true
    diagnostics_window: 10.0   # (live) s of recent history that set the /diagnostics level
    score_topic: anomaly_score
    alarm_topic: anomaly_alarm
    state_topic: xen/fusion/state
