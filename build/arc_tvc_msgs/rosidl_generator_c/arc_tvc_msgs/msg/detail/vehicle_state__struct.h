// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/vehicle_state.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__STRUCT_H_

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

/// Struct defined in msg/VehicleState in the package arc_tvc_msgs.
/**
  * Vehicle state as the car's sensors measure it (the controllers' only input besides commands).
  * Axes ISO 8855 / REP-103; names as in the paper and arc_tvc_core.measurement.Measurement.
  * header.stamp: simulation time of the sample; header.frame_id: map (pose) / base_link (rates).
 */
typedef struct arc_tvc_msgs__msg__VehicleState
{
  std_msgs__msg__Header header;
  /// Pose of the CG in the map frame (GNSS/INS) [m, m, rad]; heading psi positive CCW.
  double x;
  double y;
  double psi;
  /// Body-frame velocities at the CG [m/s] and yaw rate r [rad/s].
  double vx;
  double vy;
  double r;
  /// Sideslip angle at the CG, atan2(vy, vx).
  double beta;
  /// Body-frame accelerations at the CG as an IMU reads them, gravity removed.
  double ax;
  double ay;
  /// Wheel spin speeds, order FL, FR, RL, RR.
  double omega[4];
  /// Actual front road-wheel angle, positive = wheels turned left.
  double delta_f;
  /// Actual rear camber actuator angle (CamberCommand sign).
  double gamma_r;
  /// The car's road friction estimate (docs/interfaces.md, "Friction estimate").
  double mu_estimate;
} arc_tvc_msgs__msg__VehicleState;

// Struct for a sequence of arc_tvc_msgs__msg__VehicleState.
typedef struct arc_tvc_msgs__msg__VehicleState__Sequence
{
  arc_tvc_msgs__msg__VehicleState * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__VehicleState__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__STRUCT_H_
