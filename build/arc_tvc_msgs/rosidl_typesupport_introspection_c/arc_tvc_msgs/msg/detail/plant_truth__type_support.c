// generated from rosidl_typesupport_introspection_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

#include <stddef.h>
#include "arc_tvc_msgs/msg/detail/plant_truth__rosidl_typesupport_introspection_c.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_introspection_c__visibility_control.h"
#include "rosidl_typesupport_introspection_c/field_types.h"
#include "rosidl_typesupport_introspection_c/identifier.h"
#include "rosidl_typesupport_introspection_c/message_introspection.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__struct.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/header.h"
// Member `header`
#include "std_msgs/msg/detail/header__rosidl_typesupport_introspection_c.h"

#ifdef __cplusplus
extern "C"
{
#endif

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_init_function(
  void * message_memory, enum rosidl_runtime_c__message_initialization _init)
{
  // TODO(karsten1987): initializers are not yet implemented for typesupport c
  // see https://github.com/ros2/ros2/issues/397
  (void) _init;
  arc_tvc_msgs__msg__PlantTruth__init(message_memory);
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_fini_function(void * message_memory)
{
  arc_tvc_msgs__msg__PlantTruth__fini(message_memory);
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fx(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fx(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fx(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fx(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fx(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fx(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fx(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fy(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fy(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fy(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fy(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fy(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fy(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fy(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fz(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fz(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fz(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fz(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fz(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fz(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fz(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__slip_angle(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_angle(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_angle(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__slip_angle(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_angle(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__slip_angle(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_angle(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__slip_ratio(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_ratio(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_ratio(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__slip_ratio(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_ratio(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__slip_ratio(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_ratio(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__camber(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__camber(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__camber(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__camber(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__camber(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__camber(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__camber(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__motor_torque(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__motor_torque(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__motor_torque(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__motor_torque_limit(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque_limit(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque_limit(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__motor_torque_limit(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque_limit(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__motor_torque_limit(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque_limit(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__torque_cmd(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__torque_cmd(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__torque_cmd(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__torque_cmd(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__torque_cmd(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__torque_cmd(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__torque_cmd(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

static rosidl_typesupport_introspection_c__MessageMember arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_member_array[14] = {
  {
    "header",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message (initialized later)
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, header),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fx",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, fx),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fx,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fx,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fx,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fx,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fx,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fy",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, fy),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fy,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fy,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fy,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fy,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fy,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fz",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, fz),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__fz,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__fz,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__fz,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__fz,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__fz,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "slip_angle",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, slip_angle),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__slip_angle,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_angle,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_angle,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__slip_angle,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__slip_angle,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "slip_ratio",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, slip_ratio),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__slip_ratio,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__slip_ratio,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__slip_ratio,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__slip_ratio,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__slip_ratio,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "camber",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, camber),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__camber,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__camber,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__camber,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__camber,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__camber,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "roll",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, roll),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "roll_rate",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, roll_rate),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "motor_torque",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, motor_torque),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__motor_torque,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__motor_torque,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__motor_torque,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "motor_torque_limit",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, motor_torque_limit),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__motor_torque_limit,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__motor_torque_limit,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__motor_torque_limit,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__motor_torque_limit,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__motor_torque_limit,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "delta_cmd",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, delta_cmd),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "gamma_cmd",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, gamma_cmd),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "torque_cmd",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__PlantTruth, torque_cmd),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__size_function__PlantTruth__torque_cmd,  // size() function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_const_function__PlantTruth__torque_cmd,  // get_const(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__get_function__PlantTruth__torque_cmd,  // get(index) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__fetch_function__PlantTruth__torque_cmd,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__assign_function__PlantTruth__torque_cmd,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  }
};

static const rosidl_typesupport_introspection_c__MessageMembers arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_members = {
  "arc_tvc_msgs__msg",  // message namespace
  "PlantTruth",  // message name
  14,  // number of fields
  sizeof(arc_tvc_msgs__msg__PlantTruth),
  false,  // has_any_key_member_
  arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_member_array,  // message members
  arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_init_function,  // function to initialize message memory (memory has to be allocated)
  arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_fini_function  // function to terminate message instance (will not free memory)
};

// this is not const since it must be initialized on first access
// since C does not allow non-integral compile-time constants
static rosidl_message_type_support_t arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_type_support_handle = {
  0,
  &arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__PlantTruth__get_type_hash,
  &arc_tvc_msgs__msg__PlantTruth__get_type_description,
  &arc_tvc_msgs__msg__PlantTruth__get_type_description_sources,
};

ROSIDL_TYPESUPPORT_INTROSPECTION_C_EXPORT_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, arc_tvc_msgs, msg, PlantTruth)() {
  arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_member_array[0].members_ =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, std_msgs, msg, Header)();
  if (!arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_type_support_handle.typesupport_identifier) {
    arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_type_support_handle.typesupport_identifier =
      rosidl_typesupport_introspection_c__identifier;
  }
  return &arc_tvc_msgs__msg__PlantTruth__rosidl_typesupport_introspection_c__PlantTruth_message_type_support_handle;
}
#ifdef __cplusplus
}
#endif
