// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__VEHICLE_STATE_HPP_
#define ARC_TVC_MSGS__MSG__VEHICLE_STATE_HPP_

#include "arc_tvc_msgs/msg/detail/vehicle_state__struct.hpp"
#include "arc_tvc_msgs/msg/detail/vehicle_state__builder.hpp"
#include "arc_tvc_msgs/msg/detail/vehicle_state__traits.hpp"
#include "arc_tvc_msgs/msg/detail/vehicle_state__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__VEHICLE_STATE_HPP_
