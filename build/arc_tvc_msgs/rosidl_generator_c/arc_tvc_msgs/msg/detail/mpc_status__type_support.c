// generated from rosidl_generator_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

#include <string.h>

#include "arc_tvc_msgs/msg/detail/mpc_status__functions.h"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__struct.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__type_support.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifdef __cplusplus
}
#endif
