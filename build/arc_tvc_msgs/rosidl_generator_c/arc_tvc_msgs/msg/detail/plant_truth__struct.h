// generated from rosidl_generator_c/resource/idl__struct.h.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/plant_truth.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_H_
#define ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_H_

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

/// Struct defined in msg/PlantTruth in the package arc_tvc_msgs.
/**
  * Plant-truth quantities of the simulator, for logging and analysis only (topic vehicle/truth).
  * Controllers must not use them: a car cannot measure them.
  * header.stamp: the simulation time of the VehicleState it belongs to; header.frame_id: base_link.
  * Arrays in wheel order FL, FR, RL, RR; tire forces in each wheel's own frame.
 */
typedef struct arc_tvc_msgs__msg__PlantTruth
{
  std_msgs__msg__Header header;
  /// Longitudinal and lateral tire forces [N] and vertical loads [N].
  double fx[4];
  double fy[4];
  double fz[4];
  /// Slip angle [rad] (ISO: positive when the contact point moves to the left of the wheel
  /// heading) and longitudinal slip ratio [-].
  double slip_angle[4];
  double slip_ratio[4];
  /// Wheel inclination (camber) angle, ISO sign.
  double camber[4];
  /// Body roll angle [rad] and rate [rad/s], positive = right side down.
  double roll;
  double roll_rate;
  /// Motor torque delivered [N*m] and the envelope limit at the current speed [N*m].
  double motor_torque[4];
  double motor_torque_limit[4];
  /// The commands the plant applies over the tick that starts here, after amplitude clipping,
  /// the motor envelope and actuator faults: steer [rad], camber [rad], motor torques [N*m].
  double delta_cmd;
  double gamma_cmd;
  double torque_cmd[4];
} arc_tvc_msgs__msg__PlantTruth;

// Struct for a sequence of arc_tvc_msgs__msg__PlantTruth.
typedef struct arc_tvc_msgs__msg__PlantTruth__Sequence
{
  arc_tvc_msgs__msg__PlantTruth * data;
  /// The number of valid items in data
  size_t size;
  /// The number of allocated items in data
  size_t capacity;
} arc_tvc_msgs__msg__PlantTruth__Sequence;

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_H_
