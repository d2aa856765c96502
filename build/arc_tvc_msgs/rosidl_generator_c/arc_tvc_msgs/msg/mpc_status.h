// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__MPC_STATUS_H_
#define ARC_TVC_MSGS__MSG__MPC_STATUS_H_

#include "arc_tvc_msgs/msg/detail/mpc_status__struct.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__functions.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__MPC_STATUS_H_
