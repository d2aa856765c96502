// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/Trajectory.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__TRAJECTORY_H_
#define ARC_TVC_MSGS__MSG__TRAJECTORY_H_

#include "arc_tvc_msgs/msg/detail/trajectory__struct.h"
#include "arc_tvc_msgs/msg/detail/trajectory__functions.h"
#include "arc_tvc_msgs/msg/detail/trajectory__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__TRAJECTORY_H_
