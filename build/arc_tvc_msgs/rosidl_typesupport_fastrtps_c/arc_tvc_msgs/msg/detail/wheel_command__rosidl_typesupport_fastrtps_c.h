// generated from rosidl_typesupport_fastrtps_c/resource/idl__rosidl_typesupport_fastrtps_c.h.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice
#ifndef ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_
#define ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_


#include <stddef.h>
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_fastrtps_c__visibility_control.h"
#include "arc_tvc_msgs/msg/detail/wheel_command__struct.h"
#include "fastcdr/Cdr.h"

#ifdef __cplusplus
extern "C"
{
#endif

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_serialize_arc_tvc_msgs__msg__WheelCommand(
  const arc_tvc_msgs__msg__WheelCommand * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_deserialize_arc_tvc_msgs__msg__WheelCommand(
  eprosima::fastcdr::Cdr &,
  arc_tvc_msgs__msg__WheelCommand * ros_message);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t get_serialized_size_arc_tvc_msgs__msg__WheelCommand(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t max_serialized_size_arc_tvc_msgs__msg__WheelCommand(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_serialize_key_arc_tvc_msgs__msg__WheelCommand(
  const arc_tvc_msgs__msg__WheelCommand * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t get_serialized_size_key_arc_tvc_msgs__msg__WheelCommand(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t max_serialized_size_key_arc_tvc_msgs__msg__WheelCommand(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, arc_tvc_msgs, msg, WheelCommand)();

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_
