// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/CamberCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/camber_command.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_H_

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

/// Struct defined in msg/CamberCommand in the package arc_tvc_msgs.
/**
  * Rear active camber command, the same angle on both rear wheels.
  * header.stamp: the control period this command is for; header.frame_id: base_link.
 */
typedef struct arc_tvc_msgs__msg__CamberCommand
{
  std_msgs__msg__Header header;
  /// Rear camber actuator angle. Positive = rotation of both rear wheels about the vehicle x
  /// axis in the direction of positive roll (wheel tops toward -y), i.e. a positive ISO inclination
  /// angle on both wheels. Its camber thrust points to -y (docs/interfaces.md).
  double gamma_r;
} arc_tvc_msgs__msg__CamberCommand;

// Struct for a sequence of arc_tvc_msgs__msg__CamberCommand.
typedef struct arc_tvc_msgs__msg__CamberCommand__Sequence
{
  arc_tvc_msgs__msg__CamberCommand * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__CamberCommand__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_H_
