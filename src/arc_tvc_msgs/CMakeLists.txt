cmake_minimum_required(VERSION 3.8)
project(arc_tvc_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/SteeringCommand.msg"
  "msg/CamberCommand.msg"
  "msg/YawMomentDemand.msg"
  "msg/WheelCommand.msg"
  "msg/MpcStatus.msg"
  "msg/PlantTruth.msg"
  "msg/VehicleState.msg"
  "msg/StepTiming.msg"
  "msg/TrajectoryPoint.msg"
  "msg/Trajectory.msg"
  "msg/Environment.msg"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs nav_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
