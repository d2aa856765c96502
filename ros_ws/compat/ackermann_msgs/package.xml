<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ackermann_msgs</name>
  <version>2.0.2</version>
  <description>Stand-in for the ROS 2 ackermann_msgs interfaces (built by arc-tvc only where the ROS installation lacks them, e.g. the PyPI wheels; same definitions and type hashes, tests/test_compat_interfaces.py).</description>
  <maintainer email="dev@arc-tvc.invalid">arc-tvc developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
