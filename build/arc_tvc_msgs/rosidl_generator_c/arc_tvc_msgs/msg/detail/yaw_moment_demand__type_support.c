// generated from rosidl_generator_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

#include <string.h>

#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__struct.h"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__functions.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__type_support.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifdef __cplusplus
}
#endif
