// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/StepTiming.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/step_timing.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_H_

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
// Member 'node'
#include "rosidl_runtime_c/string.h"

/// Struct defined in msg/StepTiming in the package arc_tvc_msgs.
/**
  * Compute-time record of one periodic step of a node.
  * header.stamp: the (sim or wall) time of the step.
 */
typedef struct arc_tvc_msgs__msg__StepTiming
{
  std_msgs__msg__Header header;
  /// Node name.
  rosidl_runtime_c__String node;
  /// Step counter since start.
  uint64_t step;
  /// Wall time spent computing this step.
  double compute_time;
  /// Nominal period of the step.
  double period;
  /// True when compute_time <= period.
  bool deadline_met;
} arc_tvc_msgs__msg__StepTiming;

// Struct for a sequence of arc_tvc_msgs__msg__StepTiming.
typedef struct arc_tvc_msgs__msg__StepTiming__Sequence
{
  arc_tvc_msgs__msg__StepTiming * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__StepTiming__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_H_
