<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>arc_tvc_plant</name>
  <version>0.1.0</version>
  <description>Nonlinear double-track vehicle simulator (Magic Formula 6.1 tires, actuator lags, in-wheel motors) and its ROS 2 node.</description>
  <maintainer email="dev@arc-tvc.invalid">arc-tvc developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>arc_tvc_core</exec_depend>
  <exec_depend>arc_tvc_ros</exec_depend>
  <exec_depend>arc_tvc_msgs</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>ackermann_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-numba</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
