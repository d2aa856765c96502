// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__MPC_STATUS_HPP_
#define ARC_TVC_MSGS__MSG__MPC_STATUS_HPP_

#include "arc_tvc_msgs/msg/detail/mpc_status__struct.hpp"
#include "arc_tvc_msgs/msg/detail/mpc_status__builder.hpp"
#include "arc_tvc_msgs/msg/detail/mpc_status__traits.hpp"
#include "arc_tvc_msgs/msg/detail/mpc_status__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__MPC_STATUS_HPP_
