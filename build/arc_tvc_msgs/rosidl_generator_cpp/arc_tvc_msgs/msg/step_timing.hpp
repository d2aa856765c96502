// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__STEP_TIMING_HPP_
#define ARC_TVC_MSGS__MSG__STEP_TIMING_HPP_

#include "arc_tvc_msgs/msg/detail/step_timing__struct.hpp"
#include "arc_tvc_msgs/msg/detail/step_timing__builder.hpp"
#include "arc_tvc_msgs/msg/detail/step_timing__traits.hpp"
#include "arc_tvc_msgs/msg/detail/step_timing__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__STEP_TIMING_HPP_
