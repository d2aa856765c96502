// generated from rosidl_typesupport_introspection_cpp/resource/idl__type_support.cpp.em
// with input from tf2_msgs:msg/TF2Error.idl
// generated code does not contain a copyright notice

#include "array"
#include "cstddef"
#include "string"
#include "vector"
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_cpp/message_type_support.hpp"
#include "rosidl_typesupport_interface/macros.h"
#include "tf2_msgs/msg/detail/tf2_error__functions.h"
#include "tf2_msgs/msg/detail/tf2_error__struct.hpp"
#include "rosidl_typesupport_introspection_cpp/field_types.hpp"
#include "rosidl_typesupport_introspection_cpp/identifier.hpp"
#include "rosidl_typesupport_introspection_cpp/message_introspection.hpp"
#include "rosidl_typesupport_introspection_cpp/message_type_support_decl.hpp"
#include "rosidl_typesupport_introspection_cpp/visibility_control.h"

namespace tf2_msgs
{

namespace msg
{

namespace rosidl_typesupport_introspection_cpp
{

void TF2Error_init_function(
  void * message_memory, rosidl_runtime_cpp::MessageInitialization _init)
{
  new (message_memory) tf2_msgs::msg::TF2Error(_init);
}

void TF2Error_fini_function(void * message_memory)
{
  auto typed_message = static_cast<tf2_msgs::msg::TF2Error *>(message_memory);
  typed_message->~TF2Error();
}

static const ::rosidl_typesupport_introspection_cpp::MessageMember TF2Error_message_member_array[2] = {
  {
    "error",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_UINT8,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(tf2_msgs::msg::TF2Error, error),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "error_string",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_STRING,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(tf2_msgs::msg::TF2Error, error_string),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  }
};

static const ::rosidl_typesupport_introspection_cpp::MessageMembers TF2Error_message_members = {
  "tf2_msgs::msg",  // message namespace
  "TF2Error",  // message name
  2,  // number of fields
  sizeof(tf2_msgs::msg::TF2Error),
  false,  // has_any_key_member_
  TF2Error_message_member_array,  // message members
  TF2Error_init_function,  // function to initialize message memory (memory has to be allocated)
  TF2Error_fini_function  // function to terminate message instance (will not free memory)
};

static const rosidl_message_type_support_t TF2Error_message_type_support_handle = {
  ::rosidl_typesupport_introspection_cpp::typesupport_identifier,
  &TF2Error_message_members,
  get_message_typesupport_handle_function,
  &tf2_msgs__msg__TF2Error__get_type_hash,
  &tf2_msgs__msg__TF2Error__get_type_description,
  &tf2_msgs__msg__TF2Error__get_type_description_sources,
};

}  // namespace rosidl_typesupport_introspection_cpp

}  // namespace msg

}  // namespace tf2_msgs


namespace rosidl_typesupport_introspection_cpp
{

template<>
ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
get_message_type_support_handle<tf2_msgs::msg::TF2Error>()
{
  return &::tf2_msgs::msg::rosidl_typesupport_introspection_cpp::TF2Error_message_type_support_handle;
}

}  // namespace rosidl_typesupport_introspection_cpp

#ifdef __cplusplus
extern "C"
{
#endif

ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_cpp, tf2_msgs, msg, TF2Error)() {
  return &::tf2_msgs::msg::rosidl_typesupport_introspection_cpp::TF2Error_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif
