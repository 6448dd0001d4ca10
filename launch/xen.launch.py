"""Launch the xen graph with ``ros2 launch xen xen.launch.py`` (needs a full ROS 2 install with ros2launch).

Same params file as ``xen run``. Arguments: ``params:=/path/to/xen.yaml``,
``experts:=scene,interaction,behavior``, ``use_sim_time:=true|false``, ``tracker:=true|false`` (also start the
``tracker`` node: detector + tracker, camera in, boxes on ``tracks`` out).
On a pip-only install use ``xen run`` instead.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

NODES = {"scene": ("scene_expert", ("ffp", "str")), "interaction": ("interaction_expert", ("int",)),
         "behavior": ("behavior_expert", ("beh",))}


def _nodes(context):
    params = LaunchConfiguration("params").perform(context)
    experts = [e.strip() for e in LaunchConfiguration("experts").perform(context).split(",") if e.strip()]
    sim = LaunchConfiguration("use_sim_time").perform(context).lower() in ("1", "true", "yes")
    common = [params, {"use_sim_time": sim}]
    out = [Node(package="xen", executable=NODES[e][0], name=NODES[e][0], parameters=common, output="screen",
                respawn=True, respawn_delay=1.0) for e in experts]
    if LaunchConfiguration("tracker").perform(context).lower() in ("1", "true", "yes"):
        out.insert(0, Node(package="xen", executable="tracker", name="tracker", parameters=common, output="screen",
                           respawn=True, respawn_delay=1.0))
    scores = ",".join(s for e in experts for s in NODES[e][1])
    out.append(Node(package="xen", executable="fusion", name="fusion", parameters=common + [{"experts": scores}],
                    output="screen", respawn=True, respawn_delay=1.0))
    return out


def generate_launch_description():
    default = os.path.join(get_package_share_directory("xen"), "config", "xen.yaml")
    return LaunchDescription([
        DeclareLaunchArgument("params", default_value=default, description="xen params YAML"),
        DeclareLaunchArgument("experts", default_value="scene,interaction,behavior",
                              description="expert nodes to start"),
        DeclareLaunchArgument("use_sim_time", default_value="false", description="follow /clock"),
        DeclareLaunchArgument("tracker", default_value="false",
                              description="also start the tracker node (camera -> tracked boxes on 'tracks')"),
        OpaqueFunction(function=_nodes),
    ])
