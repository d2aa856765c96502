// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__VEHICLE_STATE_H_
#define ARC_TVC_MSGS__MSG__VEHICLE_STATE_H_

#include "arc_tvc_msgs/msg/detail/vehicle_state__struct.h"
#include "arc_tvc_msgs/msg/detail/vehicle_state__functions.h"
#include "arc_tvc_msgs/msg/detail/vehicle_state__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__VEHICLE_STATE_H_
