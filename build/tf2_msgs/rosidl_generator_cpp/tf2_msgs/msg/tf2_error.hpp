// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef TF2_MSGS__MSG__TF2_ERROR_HPP_
#define TF2_MSGS__MSG__TF2_ERROR_HPP_

#include "tf2_msgs/msg/detail/tf2_error__struct.hpp"
#include "tf2_msgs/msg/detail/tf2_error__builder.hpp"
#include "tf2_msgs/msg/detail/tf2_error__traits.hpp"
#include "tf2_msgs/msg/detail/tf2_error__type_support.hpp"

#endif  // TF2_MSGS__MSG__TF2_ERROR_HPP_
