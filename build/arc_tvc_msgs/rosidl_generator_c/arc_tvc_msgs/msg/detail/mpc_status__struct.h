// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/mpc_status.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_H_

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
// Member 'config'
// Member 'solver_status'
#include "rosidl_runtime_c/string.h"
// Member 'predicted_path'
#include "nav_msgs/msg/detail/path__struct.h"
// Member 'predicted_beta'
// Member 'predicted_r'
#include "rosidl_runtime_c/primitives_sequence.h"

/// Struct defined in msg/MpcStatus in the package arc_tvc_msgs.
/**
  * Status of one upper-level MPC solve.
  * header.stamp: the control period of the solve; header.frame_id: map.
 */
typedef struct arc_tvc_msgs__msg__MpcStatus
{
  std_msgs__msg__Header header;
  /// Actuator configuration: afs, afs_ac, afs_tvc or afs_tvc_ac.
  rosidl_runtime_c__String config;
  /// QP solver status ('solved', 'max_iter_fallback', ...).
  rosidl_runtime_c__String solver_status;
  bool solved;
  /// True when the shifted previous plan was used because the solve failed.
  bool fallback;
  /// Solver iterations.
  int32_t iterations;
  /// Wall time of update + solve + post-processing.
  double solve_time;
  /// Largest sideslip-bound slack over the horizon (0 when the bound holds).
  double slack;
  /// Sideslip bound used.
  double beta_bound;
  /// Current lateral error (positive = vehicle left of the path) [m] and heading error [rad].
  double e_y;
  double e_psi;
  /// Predicted vehicle positions over the horizon in the map frame.
  nav_msgs__msg__Path predicted_path;
  /// Predicted sideslip beta [rad] and yaw rate r [rad/s] over the horizon.
  rosidl_runtime_c__double__Sequence predicted_beta;
  rosidl_runtime_c__double__Sequence predicted_r;
} arc_tvc_msgs__msg__MpcStatus;

// Struct for a sequence of arc_tvc_msgs__msg__MpcStatus.
typedef struct arc_tvc_msgs__msg__MpcStatus__Sequence
{
  arc_tvc_msgs__msg__MpcStatus * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__MpcStatus__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_H_
