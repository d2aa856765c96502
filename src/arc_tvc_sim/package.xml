<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>arc_tvc_sim</name>
  <version>0.1.0</version>
  <description>Scenarios, in-process closed-loop harness, KPIs, reports, MCAP recorder, replay and live view of the arc-tvc SIL stack.</description>
  <maintainer email="dev@arc-tvc.invalid">arc-tvc developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>arc_tvc_core</exec_depend>
  <exec_depend>arc_tvc_ros</exec_depend>
  <exec_depend>arc_tvc_plant</exec_depend>
  <exec_depend>arc_tvc_mpc</exec_depend>
  <exec_depend>arc_tvc_allocator</exec_depend>
  <exec_depend>arc_tvc_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-rosbags</exec_depend>
  <exec_depend>python3-mcap</exec_depend>
  <exec_depend>python3-clarabel</exec_depend>
  <exec_depend>python3-foxglove-sdk-pip</exec_depend>
  <exec_depend>python3-joblib</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
