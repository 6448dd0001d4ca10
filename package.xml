<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>xen</name>
  <version>0.1.0</version>
  <description>Xen expert ensemble: online anomaly detection for self-driving cars (scene, interaction and behavior experts fused by a Kalman filter).</description>
  <maintainer email="xen@example.com">xen developers</maintainer>
  <license>Apache-2.0</license>

  <!-- ROS packages the nodes and tools import (xen_ros/, launch/). -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>rmw_fastrtps_cpp</exec_depend>  <!-- config/fastdds_shm.xml is a Fast DDS profile -->
  <!-- Optional: vision_msgs (boxes_type vision_msgs); installed, it is used, not required. -->

  <!-- Python libraries xen_core/ and xen_ros/ import (rosdep keys). -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- filterpy and rosbags have no rosdep key checked here: pip installs them (setup.py install_requires):
       pip install filterpy rosbags -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
