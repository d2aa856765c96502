// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_H_
#define ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_H_

#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__struct.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__functions.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__YAW_MOMENT_DEMAND_H_
