// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/Trajectory.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/trajectory.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__STRUCT_H_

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
// Member 'points'
#include "arc_tvc_msgs/msg/detail/trajectory_point__struct.h"

/// Struct defined in msg/Trajectory in the package arc_tvc_msgs.
/**
  * A reference path with a speed at every point (topic planning/trajectory).
  * header.frame_id: map; points in driving order, consecutive points distinct.
 */
typedef struct arc_tvc_msgs__msg__Trajectory
{
  std_msgs__msg__Header header;
  arc_tvc_msgs__msg__TrajectoryPoint__Sequence points;
} arc_tvc_msgs__msg__Trajectory;

// Struct for a sequence of arc_tvc_msgs__msg__Trajectory.
typedef struct arc_tvc_msgs__msg__Trajectory__Sequence
{
  arc_tvc_msgs__msg__Trajectory * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__Trajectory__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY__STRUCT_H_
