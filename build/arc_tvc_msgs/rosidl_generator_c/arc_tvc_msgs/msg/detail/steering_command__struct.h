// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/steering_command.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_H_

#ifdef __cplusplus
extern "C"
{
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

// Constants defined in the message

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__struct.h"

/// Struct defined in msg/SteeringCommand in the package arc_tvc_msgs.
/**
  * Front road-wheel steering command (active front steering).
  * Axes ISO 8855 / REP-103: x forward, y left, z up.
  * header.stamp: the control period this command is for; header.frame_id: base_link.
 */
typedef struct arc_tvc_msgs__msg__SteeringCommand
{
  std_msgs__msg__Header header;
  /// Road-wheel angle of the front axle, positive = wheels turned left (CCW seen from above).
  double delta_f;
} arc_tvc_msgs__msg__SteeringCommand;

// Struct for a sequence of arc_tvc_msgs__msg__SteeringCommand.
typedef struct arc_tvc_msgs__msg__SteeringCommand__Sequence
{
  arc_tvc_msgs__msg__SteeringCommand * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__SteeringCommand__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_H_
