"""xen_core: the ROS-free maths and models of the Xen expert ensemble.

Everything here is pure Python, NumPy, SciPy and PyTorch. The ROS 2 nodes in
``xen_ros`` only convert messages and call the streaming classes defined here,
so that a score computed online through the graph equals the one computed
offline by ``xen score`` / ``xen fuse`` on the same data.
"""

__version__ = "0.1.0"

# The experts, their score columns and which are low-passed: the registry, xen_core/experts/__init__.py.
# The model rate (MODEL_RATE_HZ) and the KDE supports (SUPPORTS) live in xen_core.config, with the other
# constants every layer may read; re-exported here.
from xen_core.config import MODEL_RATE_HZ, SUPPORTS  # noqa: E402,F401
