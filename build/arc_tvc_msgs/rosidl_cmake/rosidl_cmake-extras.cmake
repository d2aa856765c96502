# generated from rosidl_cmake/cmake/rosidl_cmake-extras.cmake.in

set(arc_tvc_msgs_IDL_FILES "msg/SteeringCommand.idl;msg/CamberCommand.idl;msg/YawMomentDemand.idl;msg/WheelCommand.idl;msg/MpcStatus.idl;msg/PlantTruth.idl;msg/VehicleState.idl;msg/StepTiming.idl;msg/TrajectoryPoint.idl;msg/Trajectory.idl")
set(arc_tvc_msgs_INTERFACE_FILES "msg/SteeringCommand.msg;msg/CamberCommand.msg;msg/YawMomentDemand.msg;msg/WheelCommand.msg;msg/MpcStatus.msg;msg/PlantTruth.msg;msg/VehicleState.msg;msg/StepTiming.msg;msg/TrajectoryPoint.msg;msg/Trajectory.msg")
