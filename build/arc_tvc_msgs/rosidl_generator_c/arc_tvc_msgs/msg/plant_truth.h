// generated from rosidl_generator_c/resource/idl.h.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

#ifndef ARC_TVC_MSGS__MSG__PLANT_TRUTH_H_
#define ARC_TVC_MSGS__MSG__PLANT_TRUTH_H_

#include "arc_tvc_msgs/msg/detail/plant_truth__struct.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__type_support.h"

#endif  // ARC_TVC_MSGS__MSG__PLANT_TRUTH_H_
