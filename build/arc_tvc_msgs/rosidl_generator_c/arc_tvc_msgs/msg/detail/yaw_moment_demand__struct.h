// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/yaw_moment_demand.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_H_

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

/// Struct defined in msg/YawMomentDemand in the package arc_tvc_msgs.
/**
  * Upper-level demand to the torque allocator.
  * header.stamp: the control period this demand is for; header.frame_id: base_link.
 */
typedef struct arc_tvc_msgs__msg__YawMomentDemand
{
  std_msgs__msg__Header header;
  /// Corrective yaw moment about z, positive = counter-clockwise seen from above.
  double delta_mz;
  /// Total longitudinal force demand along body x (speed control), positive = forward.
  double fx_demand;
} arc_tvc_msgs__msg__YawMomentDemand;

// Struct for a sequence of arc_tvc_msgs__msg__YawMomentDemand.
typedef struct arc_tvc_msgs__msg__YawMomentDemand__Sequence
{
  arc_tvc_msgs__msg__YawMomentDemand * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__YawMomentDemand__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_H_
