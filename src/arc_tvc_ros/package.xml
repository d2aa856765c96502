<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>arc_tvc_ros</name>
  <version>0.1.0</version>
  <description>ROS 2 side of the arc-tvc contract: topic names, QoS, node parameters, step monitor and /diagnostics, the node runtime (DDS settings, signals, scheduling) and the only conversions between messages and the core types. No simulator.</description>
  <maintainer email="dev@arc-tvc.invalid">arc-tvc developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>arc_tvc_core</exec_depend>
  <exec_depend>arc_tvc_msgs</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
