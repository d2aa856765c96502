// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_HPP_
#define ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_HPP_

#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__struct.hpp"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__builder.hpp"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__traits.hpp"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_HPP_
