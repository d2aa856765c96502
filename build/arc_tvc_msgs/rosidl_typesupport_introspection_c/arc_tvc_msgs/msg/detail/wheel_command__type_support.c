// generated from rosidl_typesupport_introspection_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

#include <stddef.h>
#include "arc_tvc_msgs/msg/detail/wheel_command__rosidl_typesupport_introspection_c.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_introspection_c__visibility_control.h"
#include "rosidl_typesupport_introspection_c/field_types.h"
#include "rosidl_typesupport_introspection_c/identifier.h"
#include "rosidl_typesupport_introspection_c/message_introspection.h"
#include "arc_tvc_msgs/msg/detail/wheel_command__functions.h"
#include "arc_tvc_msgs/msg/detail/wheel_command__struct.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/header.h"
// Member `header`
#include "std_msgs/msg/detail/header__rosidl_typesupport_introspection_c.h"
// Member `solver_status`
#include "rosidl_runtime_c/string_functions.h"

#ifdef __cplusplus
extern "C"
{
#endif

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_init_function(
  void * message_memory, enum rosidl_runtime_c__message_initialization _init)
{
  // TODO(karsten1987): initializers are not yet implemented for typesupport c
  // see https://github.com/ros2/ros2/issues/397
  (void) _init;
  arc_tvc_msgs__msg__WheelCommand__init(message_memory);
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_fini_function(void * message_memory)
{
  arc_tvc_msgs__msg__WheelCommand__fini(message_memory);
}

size_t arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__torque(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__torque(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__torque(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__torque(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__torque(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__torque(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__torque(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__fx(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__fx(
  const void * untyped_member, size_t index)
{
  const double * member =
    (const double *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__fx(
  void * untyped_member, size_t index)
{
  double * member =
    (double *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__fx(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__fx(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__fx(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__fx(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__saturated(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__saturated(
  const void * untyped_member, size_t index)
{
  const bool * member =
    (const bool *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__saturated(
  void * untyped_member, size_t index)
{
  bool * member =
    (bool *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__saturated(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const bool * item =
    ((const bool *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__saturated(untyped_member, index));
  bool * value =
    (bool *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__saturated(
  void * untyped_member, size_t index, const void * untyped_value)
{
  bool * item =
    ((bool *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__saturated(untyped_member, index));
  const bool * value =
    (const bool *)(untyped_value);
  *item = *value;
}

size_t arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__failed(
  const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__failed(
  const void * untyped_member, size_t index)
{
  const bool * member =
    (const bool *)(untyped_member);
  return &member[index];
}

void * arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__failed(
  void * untyped_member, size_t index)
{
  bool * member =
    (bool *)(untyped_member);
  return &member[index];
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__failed(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const bool * item =
    ((const bool *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__failed(untyped_member, index));
  bool * value =
    (bool *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__failed(
  void * untyped_member, size_t index, const void * untyped_value)
{
  bool * item =
    ((bool *)
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__failed(untyped_member, index));
  const bool * value =
    (const bool *)(untyped_value);
  *item = *value;
}

static rosidl_typesupport_introspection_c__MessageMember arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_member_array[14] = {
  {
    "header",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message (initialized later)
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, header),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "torque",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, torque),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__torque,  // size() function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__torque,  // get_const(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__torque,  // get(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__torque,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__torque,  // assign(index, value) function pointer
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
    offsetof(arc_tvc_msgs__msg__WheelCommand, fx),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__fx,  // size() function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__fx,  // get_const(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__fx,  // get(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__fx,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__fx,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "mode",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_UINT8,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, mode),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "stability_index",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, stability_index),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "delta_mz",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, delta_mz),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "mz_achieved",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, mz_achieved),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fx_demand",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, fx_demand),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fx_achieved",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, fx_achieved),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "saturated",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_BOOLEAN,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, saturated),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__saturated,  // size() function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__saturated,  // get_const(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__saturated,  // get(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__saturated,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__saturated,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "failed",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_BOOLEAN,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, failed),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__size_function__WheelCommand__failed,  // size() function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_const_function__WheelCommand__failed,  // get_const(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__get_function__WheelCommand__failed,  // get(index) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__fetch_function__WheelCommand__failed,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__assign_function__WheelCommand__failed,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "equality_relaxed",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_BOOLEAN,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, equality_relaxed),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "fallback",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_BOOLEAN,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, fallback),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "solver_status",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_STRING,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__WheelCommand, solver_status),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  }
};

static const rosidl_typesupport_introspection_c__MessageMembers arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_members = {
  "arc_tvc_msgs__msg",  // message namespace
  "WheelCommand",  // message name
  14,  // number of fields
  sizeof(arc_tvc_msgs__msg__WheelCommand),
  false,  // has_any_key_member_
  arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_member_array,  // message members
  arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_init_function,  // function to initialize message memory (memory has to be allocated)
  arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_fini_function  // function to terminate message instance (will not free memory)
};

// this is not const since it must be initialized on first access
// since C does not allow non-integral compile-time constants
static rosidl_message_type_support_t arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_type_support_handle = {
  0,
  &arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__WheelCommand__get_type_hash,
  &arc_tvc_msgs__msg__WheelCommand__get_type_description,
  &arc_tvc_msgs__msg__WheelCommand__get_type_description_sources,
};

ROSIDL_TYPESUPPORT_INTROSPECTION_C_EXPORT_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, arc_tvc_msgs, msg, WheelCommand)() {
  arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_member_array[0].members_ =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, std_msgs, msg, Header)();
  if (!arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_type_support_handle.typesupport_identifier) {
    arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_type_support_handle.typesupport_identifier =
      rosidl_typesupport_introspection_c__identifier;
  }
  return &arc_tvc_msgs__msg__WheelCommand__rosidl_typesupport_introspection_c__WheelCommand_message_type_support_handle;
}
#ifdef __cplusplus
}
#endif
