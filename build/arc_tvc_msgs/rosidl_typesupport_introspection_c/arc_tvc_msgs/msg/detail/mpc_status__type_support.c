// generated from rosidl_typesupport_introspection_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

#include <stddef.h>
#include "arc_tvc_msgs/msg/detail/mpc_status__rosidl_typesupport_introspection_c.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_introspection_c__visibility_control.h"
#include "rosidl_typesupport_introspection_c/field_types.h"
#include "rosidl_typesupport_introspection_c/identifier.h"
#include "rosidl_typesupport_introspection_c/message_introspection.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__functions.h"
#include "arc_tvc_msgs/msg/detail/mpc_status__struct.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/header.h"
// Member `header`
#include "std_msgs/msg/detail/header__rosidl_typesupport_introspection_c.h"
// Member `config`
// Member `solver_status`
#include "rosidl_runtime_c/string_functions.h"
// Member `predicted_path`
#include "nav_msgs/msg/path.h"
// Member `predicted_path`
#include "nav_msgs/msg/detail/path__rosidl_typesupport_introspection_c.h"
// Member `predicted_beta`
// Member `predicted_r`
#include "rosidl_runtime_c/primitives_sequence_functions.h"

#ifdef __cplusplus
extern "C"
{
#endif

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_init_function(
  void * message_memory, enum rosidl_runtime_c__message_initialization _init)
{
  // TODO(karsten1987): initializers are not yet implemented for typesupport c
  // see https://github.com/ros2/ros2/issues/397
  (void) _init;
  arc_tvc_msgs__msg__MpcStatus__init(message_memory);
}

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_fini_function(void * message_memory)
{
  arc_tvc_msgs__msg__MpcStatus__fini(message_memory);
}

size_t arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__size_function__MpcStatus__predicted_beta(
  const void * untyped_member)
{
  const rosidl_runtime_c__double__Sequence * member =
    (const rosidl_runtime_c__double__Sequence *)(untyped_member);
  return member->size;
}

const void * arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_beta(
  const void * untyped_member, size_t index)
{
  const rosidl_runtime_c__double__Sequence * member =
    (const rosidl_runtime_c__double__Sequence *)(untyped_member);
  return &member->data[index];
}

void * arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_beta(
  void * untyped_member, size_t index)
{
  rosidl_runtime_c__double__Sequence * member =
    (rosidl_runtime_c__double__Sequence *)(untyped_member);
  return &member->data[index];
}

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__fetch_function__MpcStatus__predicted_beta(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_beta(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__assign_function__MpcStatus__predicted_beta(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_beta(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

bool arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__resize_function__MpcStatus__predicted_beta(
  void * untyped_member, size_t size)
{
  rosidl_runtime_c__double__Sequence * member =
    (rosidl_runtime_c__double__Sequence *)(untyped_member);
  rosidl_runtime_c__double__Sequence__fini(member);
  return rosidl_runtime_c__double__Sequence__init(member, size);
}

size_t arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__size_function__MpcStatus__predicted_r(
  const void * untyped_member)
{
  const rosidl_runtime_c__double__Sequence * member =
    (const rosidl_runtime_c__double__Sequence *)(untyped_member);
  return member->size;
}

const void * arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_r(
  const void * untyped_member, size_t index)
{
  const rosidl_runtime_c__double__Sequence * member =
    (const rosidl_runtime_c__double__Sequence *)(untyped_member);
  return &member->data[index];
}

void * arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_r(
  void * untyped_member, size_t index)
{
  rosidl_runtime_c__double__Sequence * member =
    (rosidl_runtime_c__double__Sequence *)(untyped_member);
  return &member->data[index];
}

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__fetch_function__MpcStatus__predicted_r(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const double * item =
    ((const double *)
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_r(untyped_member, index));
  double * value =
    (double *)(untyped_value);
  *value = *item;
}

void arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__assign_function__MpcStatus__predicted_r(
  void * untyped_member, size_t index, const void * untyped_value)
{
  double * item =
    ((double *)
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_r(untyped_member, index));
  const double * value =
    (const double *)(untyped_value);
  *item = *value;
}

bool arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__resize_function__MpcStatus__predicted_r(
  void * untyped_member, size_t size)
{
  rosidl_runtime_c__double__Sequence * member =
    (rosidl_runtime_c__double__Sequence *)(untyped_member);
  rosidl_runtime_c__double__Sequence__fini(member);
  return rosidl_runtime_c__double__Sequence__init(member, size);
}

static rosidl_typesupport_introspection_c__MessageMember arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_member_array[14] = {
  {
    "header",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message (initialized later)
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, header),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "config",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_STRING,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, config),  // bytes offset in struct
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
    offsetof(arc_tvc_msgs__msg__MpcStatus, solver_status),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "solved",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_BOOLEAN,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, solved),  // bytes offset in struct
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
    offsetof(arc_tvc_msgs__msg__MpcStatus, fallback),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "iterations",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_INT32,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, iterations),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "solve_time",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, solve_time),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "slack",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, slack),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "beta_bound",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, beta_bound),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "e_y",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, e_y),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "e_psi",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, e_psi),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "predicted_path",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message (initialized later)
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, predicted_path),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "predicted_beta",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, predicted_beta),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__size_function__MpcStatus__predicted_beta,  // size() function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_beta,  // get_const(index) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_beta,  // get(index) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__fetch_function__MpcStatus__predicted_beta,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__assign_function__MpcStatus__predicted_beta,  // assign(index, value) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__resize_function__MpcStatus__predicted_beta  // resize(index) function pointer
  },
  {
    "predicted_r",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    true,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__MpcStatus, predicted_r),  // bytes offset in struct
    NULL,  // default value
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__size_function__MpcStatus__predicted_r,  // size() function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_const_function__MpcStatus__predicted_r,  // get_const(index) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__get_function__MpcStatus__predicted_r,  // get(index) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__fetch_function__MpcStatus__predicted_r,  // fetch(index, &value) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__assign_function__MpcStatus__predicted_r,  // assign(index, value) function pointer
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__resize_function__MpcStatus__predicted_r  // resize(index) function pointer
  }
};

static const rosidl_typesupport_introspection_c__MessageMembers arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_members = {
  "arc_tvc_msgs__msg",  // message namespace
  "MpcStatus",  // message name
  14,  // number of fields
  sizeof(arc_tvc_msgs__msg__MpcStatus),
  false,  // has_any_key_member_
  arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_member_array,  // message members
  arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_init_function,  // function to initialize message memory (memory has to be allocated)
  arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_fini_function  // function to terminate message instance (will not free memory)
};

// this is not const since it must be initialized on first access
// since C does not allow non-integral compile-time constants
static rosidl_message_type_support_t arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_type_support_handle = {
  0,
  &arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__MpcStatus__get_type_hash,
  &arc_tvc_msgs__msg__MpcStatus__get_type_description,
  &arc_tvc_msgs__msg__MpcStatus__get_type_description_sources,
};

ROSIDL_TYPESUPPORT_INTROSPECTION_C_EXPORT_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, arc_tvc_msgs, msg, MpcStatus)() {
  arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_member_array[0].members_ =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, std_msgs, msg, Header)();
  arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_member_array[11].members_ =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, nav_msgs, msg, Path)();
  if (!arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_type_support_handle.typesupport_identifier) {
    arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_type_support_handle.typesupport_identifier =
      rosidl_typesupport_introspection_c__identifier;
  }
  return &arc_tvc_msgs__msg__MpcStatus__rosidl_typesupport_introspection_c__MpcStatus_message_type_support_handle;
}
#ifdef __cplusplus
}
#endif
