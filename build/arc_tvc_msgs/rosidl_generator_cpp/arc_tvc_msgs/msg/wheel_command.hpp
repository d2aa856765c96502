// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__WHEEL_COMMAND_HPP_
#define ARC_TVC_MSGS__MSG__WHEEL_COMMAND_HPP_

#include "arc_tvc_msgs/msg/detail/wheel_command__struct.hpp"
#include "arc_tvc_msgs/msg/detail/wheel_command__builder.hpp"
#include "arc_tvc_msgs/msg/detail/wheel_command__traits.hpp"
#include "arc_tvc_msgs/msg/detail/wheel_command__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__WHEEL_COMMAND_HPP_
