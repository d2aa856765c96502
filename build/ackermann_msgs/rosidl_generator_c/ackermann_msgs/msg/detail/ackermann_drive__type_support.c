// generated from rosidl_generator_c/resource/idl__type_support.c.em
// with input from ackermann_msgs:msg/AckermannDrive.idl
// generated code does not contain a copyright notice

#include <string.h>

#include "ackermann_msgs/msg/detail/ackermann_drive__functions.h"
#include "ackermann_msgs/msg/detail/ackermann_drive__struct.h"
#include "ackermann_msgs/msg/detail/ackermann_drive__type_support.h"
#include "rosidl_typesupport_interface/macros.h"

#ifdef __cplusplus
extern "C"
{
#endif

#ifdef __cplusplus
}
#endif
