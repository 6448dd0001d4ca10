"""Launch the xen graph with ``ros2 launch xen xen.launch.py`` (needs a full ROS 2 install with ros2launch).

Same params file as ``xen run``. Arguments: ``params:=/path/to/xen.yaml``,
``experts:=scene,interaction,behavior``, ``use_sim_time:=true|false``, ``tracker:=true|false`` (also start the
``tracker`` node: detector + tracker, camera in, boxes on ``tracks`` out).
On a pip-only install use ``xen run`` instead.

Like ``xen run``, it sets ``FASTRTPS_DEFAULT_PROFILES_FILE`` to the shipped shared-memory profile
(``config/fastdds_shm.xml``: a 32 MB segment, so that camera images go through shared memory)
unless the environment already names a profile.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction, SetEnvironmentVariable
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

FASTDDS_ENV = "FASTRTPS_DEFAULT_PROFILES_FILE"


def _nodes(context):
    params = LaunchConfiguration("params").perform(context)
    from xen_core.errors import XenError
    from xen_core.experts import parse_expert_names  # the one registry of experts

    try:
        specs = parse_expert_names(LaunchConfiguration("experts").perform(context))
    except XenError as e:
        raise RuntimeError(f"experts:= {e}") from None
    sim = LaunchConfiguration("use_sim_time").perform(context).lower() in ("1", "true", "yes")
    common = [params, {"use_sim_time": sim}]
    out = [Node(package="xen", executable="expert_node", name=s.node, arguments=["--expert", s.name],
                parameters=common, output="screen", respawn=True, respawn_delay=1.0) for s in specs]
    if LaunchConfiguration("tracker").perform(context).lower() in ("1", "true", "yes"):
        out.insert(0, Node(package="xen", executable="tracker", name="tracker", parameters=common, output="screen",
                           respawn=True, respawn_delay=1.0))
    from xen_core.experts import alarm_columns

    scores = ",".join(alarm_columns(specs))
    out.append(Node(package="xen", executable="fusion", name="fusion", parameters=common + [{"columns": scores}],
                    output="screen", respawn=True, respawn_delay=1.0))
    return out


def fastdds_profile_actions(share: str, environ=os.environ) -> list:
    """``SetEnvironmentVariable`` of the shared-memory profile, or nothing when the user set a profile."""
    if environ.get(FASTDDS_ENV):
        return []
    profile = os.path.join(share, "config", "fastdds_shm.xml")
    return [SetEnvironmentVariable(FASTDDS_ENV, profile)] if os.path.isfile(profile) else []


def generate_launch_description():
    share = get_package_share_directory("xen")
    default = os.path.join(share, "config", "xen.yaml")
    return LaunchDescription([
        *fastdds_profile_actions(share),
        DeclareLaunchArgument("params", default_value=default, description="xen params YAML"),
        DeclareLaunchArgument("experts", default_value="scene,interaction,behavior",
                              description="expert nodes to start"),
        DeclareLaunchArgument("use_sim_time", default_value="false", description="follow /clock"),
        DeclareLaunchArgument("tracker", default_value="false",
                              description="also start the tracker node (camera -> tracked boxes on 'tracks')"),
        OpaqueFunction(function=_nodes),
    ])
