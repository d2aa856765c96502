// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef TF2_MSGS__ACTION__LOOKUP_TRANSFORM_HPP_
#define TF2_MSGS__ACTION__LOOKUP_TRANSFORM_HPP_

#include "tf2_msgs/action/detail/lookup_transform__struct.hpp"
#include "tf2_msgs/action/detail/lookup_transform__builder.hpp"
#include "tf2_msgs/action/detail/lookup_transform__traits.hpp"
#include "tf2_msgs/action/detail/lookup_transform__type_support.hpp"

#endif  // TF2_MSGS__ACTION__LOOKUP_TRANSFORM_HPP_
