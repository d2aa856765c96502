// generated from rosidl_typesupport_introspection_cpp/resource/idl__type_support.cpp.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

#include "array"
#include "cstddef"
#include "string"
#include "vector"
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_cpp/message_type_support.hpp"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__functions.h"
#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__struct.hpp"
#include "rosidl_typesupport_introspection_cpp/field_types.hpp"
#include "rosidl_typesupport_introspection_cpp/identifier.hpp"
#include "rosidl_typesupport_introspection_cpp/message_introspection.hpp"
#include "rosidl_typesupport_introspection_cpp/message_type_support_decl.hpp"
#include "rosidl_typesupport_introspection_cpp/visibility_control.h"

namespace arc_tvc_msgs
{

namespace msg
{

namespace rosidl_typesupport_introspection_cpp
{

void YawMomentDemand_init_function(
  void * message_memory, rosidl_runtime_cpp::MessageInitialization _init)
{
  new (message_memory) arc_tvc_msgs::msg::YawMomentDemand(_init);
}

void YawMomentDemand_fini_function(void * message_memory)
{
  auto typed_message = static_cast<arc_tvc_msgs::msg::YawMomentDemand *>(message_memory);
  typed_message->~YawMomentDemand();
}

static const ::rosidl_typesupport_introspection_cpp::MessageMember YawMomentDemand_message_member_array[3] = {
  {
    "header",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    ::rosidl_typesupport_introspection_cpp::get_message_type_support_handle<std_msgs::msg::Header>(),  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::YawMomentDemand, header),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "delta_mz",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::YawMomentDemand, delta_mz),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "fx_demand",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::YawMomentDemand, fx_demand),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  }
};

static const ::rosidl_typesupport_introspection_cpp::MessageMembers YawMomentDemand_message_members = {
  "arc_tvc_msgs::msg",  // message namespace
  "YawMomentDemand",  // message name
  3,  // number of fields
  sizeof(arc_tvc_msgs::msg::YawMomentDemand),
  false,  // has_any_key_member_
  YawMomentDemand_message_member_array,  // message members
  YawMomentDemand_init_function,  // function to initialize message memory (memory has to be allocated)
  YawMomentDemand_fini_function  // function to terminate message instance (will not free memory)
};

static const rosidl_message_type_support_t YawMomentDemand_message_type_support_handle = {
  ::rosidl_typesupport_introspection_cpp::typesupport_identifier,
  &YawMomentDemand_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__YawMomentDemand__get_type_hash,
  &arc_tvc_msgs__msg__YawMomentDemand__get_type_description,
  &arc_tvc_msgs__msg__YawMomentDemand__get_type_description_sources,
};

}  // namespace rosidl_typesupport_introspection_cpp

}  // namespace msg

}  // namespace arc_tvc_msgs


namespace rosidl_typesupport_introspection_cpp
{

template<>
ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
get_message_type_support_handle<arc_tvc_msgs::msg::YawMomentDemand>()
{
  return &::arc_tvc_msgs::msg::rosidl_typesupport_introspection_cpp::YawMomentDemand_message_type_support_handle;
}

}  // namespace rosidl_typesupport_introspection_cpp

#ifdef __cplusplus
extern "C"
{
#endif

ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_cpp, arc_tvc_msgs, msg, YawMomentDemand)() {
  return &::arc_tvc_msgs::msg::rosidl_typesupport_introspection_cpp::YawMomentDemand_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif
