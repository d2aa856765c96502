// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/TrajectoryPoint.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__TRAJECTORY_POINT_H_
#define ARC_TVC_MSGS__MSG__TRAJECTORY_POINT_H_

#include "arc_tvc_msgs/msg/detail/trajectory_point__struct.h"
#include "arc_tvc_msgs/msg/detail/trajectory_point__functions.h"
#include "arc_tvc_msgs/msg/detail/trajectory_point__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__TRAJECTORY_POINT_H_
