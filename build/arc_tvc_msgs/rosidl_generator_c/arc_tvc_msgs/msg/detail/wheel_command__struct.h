// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/wheel_command.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_H_

#ifdef __cplusplus
extern "C"
{
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

// Constants defined in the message

/// Constant 'MODE_NORMAL'.
/**
  * Mode I: force and yaw moment as equalities
 */
enum
{
  arc_tvc_msgs__msg__WheelCommand__MODE_NORMAL = 1
};

/// Constant 'MODE_APPROACHING'.
/**
  * Mode II: yaw moment equality, force soft
 */
enum
{
  arc_tvc_msgs__msg__WheelCommand__MODE_APPROACHING = 2
};

/// Constant 'MODE_LIMIT'.
/**
  * Mode III: both soft
 */
enum
{
  arc_tvc_msgs__msg__WheelCommand__MODE_LIMIT = 3
};

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__struct.h"
// Member 'solver_status'
#include "rosidl_runtime_c/string.h"

/// Struct defined in msg/WheelCommand in the package arc_tvc_msgs.
/**
  * Per-wheel in-wheel-motor command from the allocator. Arrays in wheel order FL, FR, RL, RR.
  * header.stamp: the control period this command is for; header.frame_id: base_link.
 */
typedef struct arc_tvc_msgs__msg__WheelCommand
{
  std_msgs__msg__Header header;
  /// Motor torque command, positive = driving forward.
  double torque[4];
  /// Longitudinal tire force the torque is meant to produce, wheel frame.
  double fx[4];
  /// Allocation mode selected from the stability index and saturation (MODE_* above); a failed
  /// QP is flagged by `fallback`, not by the mode.
  uint8_t mode;
  /// Phase-plane stability index of eq. 27.
  double stability_index;
  /// Yaw moment demanded and achieved by the longitudinal forces, CCW positive.
  double delta_mz;
  double mz_achieved;
  /// Longitudinal force demanded and achieved along body x.
  double fx_demand;
  double fx_achieved;
  /// Tire at its friction limit (saturation flag of section 3.2.1).
  bool saturated[4];
  /// Motor marked failed (bounded to zero torque).
  bool failed[4];
  /// True when the mode's equalities could not be met inside the bounds and were solved soft.
  bool equality_relaxed;
  /// True when the QP failed and the fallback allocation was sent.
  bool fallback;
  /// QP solver status ('solved', 'max_iter', ...; 'interior' when no bound was active).
  rosidl_runtime_c__String solver_status;
} arc_tvc_msgs__msg__WheelCommand;

// Struct for a sequence of arc_tvc_msgs__msg__WheelCommand.
typedef struct arc_tvc_msgs__msg__WheelCommand__Sequence
{
  arc_tvc_msgs__msg__WheelCommand * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__WheelCommand__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_H_
