# generated from rosidl_cmake/cmake/rosidl_cmake-extras.cmake.in

set(ackermann_msgs_IDL_FILES "msg/AckermannDrive.idl;msg/AckermannDriveStamped.idl")
set(ackermann_msgs_INTERFACE_FILES "msg/AckermannDrive.msg;msg/AckermannDriveStamped.msg")
