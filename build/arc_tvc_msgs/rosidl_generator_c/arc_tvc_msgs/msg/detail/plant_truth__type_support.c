// generated from rosidl_generator_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

#include <string.h>

#include "arc_tvc_msgs/msg/detail/plant_truth__struct.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__type_support.h"
#include "rosidl_typesupport_interface/macros.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifdef __cplusplus
}
#endif
