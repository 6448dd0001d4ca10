"""xen_core: the ROS-free maths and models of the Xen expert ensemble.

Everything here is pure Python, NumPy, SciPy and PyTorch. The ROS 2 nodes in
``xen_ros`` only convert messages and call the streaming classes defined here,
so that a score computed online through the graph equals the one computed
offline by ``xen score`` / ``xen fuse`` on the same data.
"""

__version__ = "0.1.0"

#: The four expert scores of the paper, in the order of the Kalman state (Sec. 5.2).
EXPERTS = ("ffp", "str", "int", "beh")
#: Experts whose raw score goes through the causal Butterworth low-pass (Sec. 4.2, 4.3).
LOWPASS_EXPERTS = ("int", "beh")
#: Score columns of the paper's baselines (Table 2), calibrated like the experts but never fused.
BASELINES = ("conv_ae", "anopred", "fol", "fol_ensemble")
#: The model rate of the experts (DoTA is 10 fps).
MODEL_RATE_HZ = 10.0
