"""xen_core: the ROS-free maths and models of the Xen expert ensemble.

Everything here is pure Python, NumPy, SciPy and PyTorch. The ROS 2 nodes in
``xen_ros`` only convert messages and call the streaming classes defined here,
so that a score computed online through the graph equals the one computed
offline by ``xen score`` / ``xen fuse`` on the same data.
"""

__version__ = "0.1.0"

# The experts, their score columns and which are low-passed: the registry, xen_core/experts/__init__.py.
#: The model rate of the experts (DoTA is 10 fps).
MODEL_RATE_HZ = 10.0
#: Supports of the KDE of a score (``xen_core.scores.calibration``, Sec. 5.1): the score's range, whose
#: boundary is reflected. Each registry entry names one per column (``ExpertSpec.support``).
SUPPORTS = ("real", "positive", "nonnegative")
