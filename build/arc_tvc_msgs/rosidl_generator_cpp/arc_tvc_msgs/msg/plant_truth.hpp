// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__PLANT_TRUTH_HPP_
#define ARC_TVC_MSGS__MSG__PLANT_TRUTH_HPP_

#include "arc_tvc_msgs/msg/detail/plant_truth__struct.hpp"
#include "arc_tvc_msgs/msg/detail/plant_truth__builder.hpp"
#include "arc_tvc_msgs/msg/detail/plant_truth__traits.hpp"
#include "arc_tvc_msgs/msg/detail/plant_truth__type_support.hpp"

#endif  // ARC_TVC_MSGS__MSG__PLANT_TRUTH_HPP_
