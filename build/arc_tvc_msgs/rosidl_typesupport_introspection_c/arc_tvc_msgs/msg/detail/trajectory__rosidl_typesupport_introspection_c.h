// generated from rosidl_typesupport_introspection_c/resource/idl__rosidl_typesupport_introspection_c.h.em
// with input from arc_tvc_msgs:msg/Trajectory.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__ROSIDL_TYPESUPPORT_INTROSPECTION_C_H_
#define ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__ROSIDL_TYPESUPPORT_INTROSPECTION_C_H_

#ifdef __cplusplus
extern "C"
{
#endif


#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_introspection_c__visibility_control.h"

ROSIDL_TYPESUPPORT_INTROSPECTION_C_PUBLIC_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, arc_tvc_msgs, msg, Trajectory)();

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__ROSIDL_TYPESUPPORT_INTROSPECTION_C_H_
