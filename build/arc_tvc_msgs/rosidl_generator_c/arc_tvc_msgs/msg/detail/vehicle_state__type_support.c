// generated from rosidl_generator_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice

#include <string.h>

#include "arc_tvc_msgs/msg/detail/vehicle_state__type_support.h"
#include "arc_tvc_msgs/msg/detail/vehicle_state__functions.h"
#include "arc_tvc_msgs/msg/detail/vehicle_state__struct.h"
#include "rosidl_typesupport_interface/macros.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifdef __cplusplus
}
#endif
