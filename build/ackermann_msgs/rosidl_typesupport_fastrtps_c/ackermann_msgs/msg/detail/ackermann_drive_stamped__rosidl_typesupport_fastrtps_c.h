// generated from rosidl_typesupport_fastrtps_c/resource/idl__rosidl_typesupport_fastrtps_c.h.em
// with input from ackermann_msgs:msg/AckermannDriveStamped.idl
// generated code does not contain a copyright notice
#ifndef ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_
#define ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_


#include <stddef.h>
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_interface/macros.h"
#include "ackermann_msgs/msg/rosidl_typesupport_fastrtps_c__visibility_control.h"
#include "ackermann_msgs/msg/detail/ackermann_drive_stamped__struct.h"
#include "fastcdr/Cdr.h"

#ifdef __cplusplus
extern "C"
{
#endif

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
bool cdr_serialize_ackermann_msgs__msg__AckermannDriveStamped(
  const ackermann_msgs__msg__AckermannDriveStamped * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
bool cdr_deserialize_ackermann_msgs__msg__AckermannDriveStamped(
  eprosima::fastcdr::Cdr &,
  ackermann_msgs__msg__AckermannDriveStamped * ros_message);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
size_t get_serialized_size_ackermann_msgs__msg__AckermannDriveStamped(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
size_t max_serialized_size_ackermann_msgs__msg__AckermannDriveStamped(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
bool cdr_serialize_key_ackermann_msgs__msg__AckermannDriveStamped(
  const ackermann_msgs__msg__AckermannDriveStamped * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
size_t get_serialized_size_key_ackermann_msgs__msg__AckermannDriveStamped(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
size_t max_serialized_size_key_ackermann_msgs__msg__AckermannDriveStamped(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_ackermann_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, ackermann_msgs, msg, AckermannDriveStamped)();

#ifdef __cplusplus
}
#endif

#endif  // ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__ROSIDL_TYPESUPPORT_FASTRTPS_C_H_
