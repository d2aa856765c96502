<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>arc_tvc_core</name>
  <version>0.1.0</version>
  <description>The vehicle contract of arc-tvc, shared by the simulator and the controllers: vehicle data (paper Table 1), limits, the measurement type, the lockstep schedule, reference paths, faults, input validation, config loading and the QP backends. Pure Python and numpy: no ROS, no messages.</description>
  <maintainer email="dev@arc-tvc.invalid">arc-tvc developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-osqp</exec_depend>
  <exec_depend>python3-daqp</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
