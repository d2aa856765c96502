// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/StepTiming.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__STEP_TIMING_H_
#define ARC_TVC_MSGS__MSG__STEP_TIMING_H_

#include "arc_tvc_msgs/msg/detail/step_timing__struct.h"
#include "arc_tvc_msgs/msg/detail/step_timing__functions.h"
#include "arc_tvc_msgs/msg/detail/step_timing__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__STEP_TIMING_H_
