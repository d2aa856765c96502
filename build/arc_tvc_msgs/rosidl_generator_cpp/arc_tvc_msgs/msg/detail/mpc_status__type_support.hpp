// generated from rosidl_generator_cpp/resource/idl__type_support.hpp.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TYPE_SUPPORT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TYPE_SUPPORT_HPP_

#include "rosidl_typesupport_interface/macros.h"

#include "arc_tvc_msgs/msg/rosidl_generator_cpp__visibility_control.hpp"

#include "rosidl_typesupport_cpp/message_type_support.hpp"

#ifdef __cplusplus
extern "C"
{
#endif
// Forward declare the get type support functions for this type.
ROSIDL_GENERATOR_CPP_PUBLIC_arc_tvc_msgs
const rosidl_message_type_support_t *
  ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(
  rosidl_typesupport_cpp,
  arc_tvc_msgs,
  msg,
  MpcStatus
)();
#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TYPE_SUPPORT_HPP_
