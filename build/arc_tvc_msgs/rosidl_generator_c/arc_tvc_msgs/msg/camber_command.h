// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/CamberCommand.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__CAMBER_COMMAND_H_
#define ARC_TVC_MSGS__MSG__CAMBER_COMMAND_H_

#include "arc_tvc_msgs/msg/detail/camber_command__struct.h"
#include "arc_tvc_msgs/msg/detail/camber_command__functions.h"
#include "arc_tvc_msgs/msg/detail/camber_command__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__CAMBER_COMMAND_H_
