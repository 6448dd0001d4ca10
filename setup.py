"""Install xen as a pip package and as an ament_python ROS 2 package."""
from glob import glob

from setuptools import find_packages, setup

PACKAGE = "xen"

setup(
    name=PACKAGE,
    version="0.1.0",
    description="Xen expert ensemble: online anomaly detection for self-driving cars as ROS 2 nodes",
    packages=find_packages(include=["xen_core", "xen_core.*", "xen_ros", "xen_ros.*"]),
    package_data={"xen_core": ["weights/*.pt", "weights/*.onnx", "weights/*.md", "weights/*.json", "weights/*.int8.xml", "weights/*.int8.bin", "data/demo/*"]},
    include_package_data=True,
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + PACKAGE]),
        ("share/" + PACKAGE, ["package.xml"]),
        ("share/" + PACKAGE + "/config", glob("config/*")),
        ("share/" + PACKAGE + "/launch", glob("launch/*.py")),
    ],
    python_requires=">=3.10",
    install_requires=[
        # torch is capped below 2.14: a newer release is a multi-GB CUDA build on the development machine.
        "torch>=2.2,<2.14",
        "numpy>=1.24",
        "scipy>=1.10",
        "filterpy>=1.4.5",
        "opencv-python-headless>=4.8",
        "rosbags>=0.10",
        "tqdm>=4.60",
        "matplotlib>=3.7",
        # track front-end (xen track, tracker node): the detector runs in onnxruntime; the tracker is the
        # 'trackers' library (Apache-2.0) on 'supervision' (MIT). Those two are installed with --no-deps by
        # scripts/setup.sh because they require opencv-python, which clashes with opencv-python-headless;
        # these are the dependencies of theirs that the tracker code imports.
        "onnxruntime>=1.17",
        "pydeprecate>=0.14,<0.17",
        "rich>=13",
        "requests>=2.26",
        "defusedxml>=0.7",
        "pyyaml>=5.4",  # bag metadata, params files
        "pillow>=10",
    ],
    extras_require={
        "ros": ["ros-jazzy-rclpy[fastrtps]", "ros-jazzy-common-interfaces"],
        "test": ["pytest>=7", "scikit-learn>=1.3"],
        # Fast CPU inference of the scene networks (xen_core/runtime.py, docs/runtime.md): the ONNX export
        # (onnx) run by OpenVINO or ONNX Runtime; without them the scene expert runs on eager torch.
        "fast": ["onnx==1.23.2", "onnxruntime==1.32.0", "openvino==2026.5.0", "nncf==3.4.0"],
        # Data-set scale scoring (xen evaluate / xen calibrate --workers N, docs/scale.md): Ray actors, one
        # machine's cores or a cluster. Plain ray (core): the actors need no dashboard or Ray libraries.
        "scale": ["ray==2.61.0"],
    },
    zip_safe=True,
    entry_points={
        "console_scripts": [
            "xen = xen_ros.cli:main",
            "expert_node = xen_ros.nodes.expert_node:main",
            "fusion = xen_ros.nodes.fusion_node:main",
            "tracker = xen_ros.nodes.tracker_node:main",
            "overlay = xen_ros.nodes.overlay_node:main",
        ],
    },
)
