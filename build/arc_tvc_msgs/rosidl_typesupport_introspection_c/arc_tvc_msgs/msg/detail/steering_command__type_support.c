// generated from rosidl_typesupport_introspection_c/resource/idl__type_support.c.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice

#include <stddef.h>
#include "arc_tvc_msgs/msg/detail/steering_command__rosidl_typesupport_introspection_c.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_introspection_c__visibility_control.h"
#include "rosidl_typesupport_introspection_c/field_types.h"
#include "rosidl_typesupport_introspection_c/identifier.h"
#include "rosidl_typesupport_introspection_c/message_introspection.h"
#include "arc_tvc_msgs/msg/detail/steering_command__functions.h"
#include "arc_tvc_msgs/msg/detail/steering_command__struct.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/header.h"
// Member `header`
#include "std_msgs/msg/detail/header__rosidl_typesupport_introspection_c.h"

#ifdef __cplusplus
extern "C"
{
#endif

void arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_init_function(
  void * message_memory, enum rosidl_runtime_c__message_initialization _init)
{
  // TODO(karsten1987): initializers are not yet implemented for typesupport c
  // see https://github.com/ros2/ros2/issues/397
  (void) _init;
  arc_tvc_msgs__msg__SteeringCommand__init(message_memory);
}

void arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_fini_function(void * message_memory)
{
  arc_tvc_msgs__msg__SteeringCommand__fini(message_memory);
}

static rosidl_typesupport_introspection_c__MessageMember arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_member_array[2] = {
  {
    "header",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message (initialized later)
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__SteeringCommand, header),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  },
  {
    "delta_f",  // name
    rosidl_typesupport_introspection_c__ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    NULL,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs__msg__SteeringCommand, delta_f),  // bytes offset in struct
    NULL,  // default value
    NULL,  // size() function pointer
    NULL,  // get_const(index) function pointer
    NULL,  // get(index) function pointer
    NULL,  // fetch(index, &value) function pointer
    NULL,  // assign(index, value) function pointer
    NULL  // resize(index) function pointer
  }
};

static const rosidl_typesupport_introspection_c__MessageMembers arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_members = {
  "arc_tvc_msgs__msg",  // message namespace
  "SteeringCommand",  // message name
  2,  // number of fields
  sizeof(arc_tvc_msgs__msg__SteeringCommand),
  false,  // has_any_key_member_
  arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_member_array,  // message members
  arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_init_function,  // function to initialize message memory (memory has to be allocated)
  arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_fini_function  // function to terminate message instance (will not free memory)
};

// this is not const since it must be initialized on first access
// since C does not allow non-integral compile-time constants
static rosidl_message_type_support_t arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_type_support_handle = {
  0,
  &arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__SteeringCommand__get_type_hash,
  &arc_tvc_msgs__msg__SteeringCommand__get_type_description,
  &arc_tvc_msgs__msg__SteeringCommand__get_type_description_sources,
};

ROSIDL_TYPESUPPORT_INTROSPECTION_C_EXPORT_arc_tvc_msgs
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, arc_tvc_msgs, msg, SteeringCommand)() {
  arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_member_array[0].members_ =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, std_msgs, msg, Header)();
  if (!arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_type_support_handle.typesupport_identifier) {
    arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_type_support_handle.typesupport_identifier =
      rosidl_typesupport_introspection_c__identifier;
  }
  return &arc_tvc_msgs__msg__SteeringCommand__rosidl_typesupport_introspection_c__SteeringCommand_message_type_support_handle;
}
#ifdef __cplusplus
}
#endif
