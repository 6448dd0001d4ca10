"""Label-free physical cues, weight-free streaming scorers beside the paper's three experts.

* :class:`~xen_core.experts.cues.looming.LoomingScorer` (``loom``): the scale rate of the boxes ahead, the
  inverse time to contact of the classic forward-collision cue;
* :class:`~xen_core.experts.cues.egomotion.EgoMotionScorer` (``jolt``): the jolt of the camera's own motion,
  the change of the global flow from one frame to the next.

Neither has weights or training: a "checkpoint" holds its config and its calibration (Sec. 5.1), so it is
normalised and fused like the other experts (``xen_core/weights/<name>.pt``).
"""
