// generated from rosidl_generator_c/resource/idl__type_support.h.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/vehicle_state.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__TYPE_SUPPORT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__TYPE_SUPPORT_H_

#include "rosidl_typesupport_interface/macros.h"

#include "arc_tvc_msgs/msg/rosidl_generator_c__visibility_control.h"

#ifdef __cplusplus
extern "C"
{
#endif

#include "rosidl_runtime_c/message_type_support_struct.h"

// Forward declare the get type support functions for this type.
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(
  rosidl_typesupport_c,
  arc_tvc_msgs,
  msg,
  VehicleState
)(void);

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__TYPE_SUPPORT_H_
