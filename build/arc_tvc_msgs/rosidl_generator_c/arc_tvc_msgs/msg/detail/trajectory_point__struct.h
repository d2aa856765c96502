// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/TrajectoryPoint.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/trajectory_point.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__STRUCT_H_

#ifdef __cplusplus
extern "C"
{
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

// Constants defined in the message

// Include directives for member types
// Member 'time_from_start'
#include "builtin_interfaces/msg/detail/duration__struct.h"
// Member 'pose'
#include "geometry_msgs/msg/detail/pose__struct.h"

/// Struct defined in msg/TrajectoryPoint in the package arc_tvc_msgs.
/**
  * One point of a reference trajectory, with the fields of Autoware's
  * autoware_planning_msgs/TrajectoryPoint (so a planner's trajectory maps field by field).
  * Only pose.position (x, y in the trajectory's frame) and longitudinal_velocity_mps are read by
  * the MPC; the orientation gives the heading for display, the other fields are carried along.
 */
typedef struct arc_tvc_msgs__msg__TrajectoryPoint
{
  builtin_interfaces__msg__Duration time_from_start;
  geometry_msgs__msg__Pose pose;
  /// Reference speed along the path at this point.
  float longitudinal_velocity_mps;
  float lateral_velocity_mps;
  float acceleration_mps2;
  float heading_rate_rps;
  float front_wheel_angle_rad;
  float rear_wheel_angle_rad;
} arc_tvc_msgs__msg__TrajectoryPoint;

// Struct for a sequence of arc_tvc_msgs__msg__TrajectoryPoint.
typedef struct arc_tvc_msgs__msg__TrajectoryPoint__Sequence
{
  arc_tvc_msgs__msg__TrajectoryPoint * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__TrajectoryPoint__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__STRUCT_H_
