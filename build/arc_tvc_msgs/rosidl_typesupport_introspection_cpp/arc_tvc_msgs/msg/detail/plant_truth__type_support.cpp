// generated from rosidl_typesupport_introspection_cpp/resource/idl__type_support.cpp.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

#include "array"
#include "cstddef"
#include "string"
#include "vector"
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_typesupport_cpp/message_type_support.hpp"
#include "rosidl_typesupport_interface/macros.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"
#include "arc_tvc_msgs/msg/detail/plant_truth__struct.hpp"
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

void PlantTruth_init_function(
  void * message_memory, rosidl_runtime_cpp::MessageInitialization _init)
{
  new (message_memory) arc_tvc_msgs::msg::PlantTruth(_init);
}

void PlantTruth_fini_function(void * message_memory)
{
  auto typed_message = static_cast<arc_tvc_msgs::msg::PlantTruth *>(message_memory);
  typed_message->~PlantTruth();
}

size_t size_function__PlantTruth__fx(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__fx(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__fx(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__fx(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__fx(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__fx(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__fx(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__fy(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__fy(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__fy(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__fy(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__fy(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__fy(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__fy(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__fz(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__fz(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__fz(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__fz(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__fz(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__fz(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__fz(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__slip_angle(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__slip_angle(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__slip_angle(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__slip_angle(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__slip_angle(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__slip_angle(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__slip_angle(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__slip_ratio(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__slip_ratio(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__slip_ratio(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__slip_ratio(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__slip_ratio(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__slip_ratio(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__slip_ratio(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__camber(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__camber(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__camber(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__camber(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__camber(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__camber(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__camber(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__motor_torque(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__motor_torque(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__motor_torque(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__motor_torque(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__motor_torque(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__motor_torque(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__motor_torque(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__motor_torque_limit(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__motor_torque_limit(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__motor_torque_limit(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__motor_torque_limit(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__motor_torque_limit(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__motor_torque_limit(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__motor_torque_limit(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

size_t size_function__PlantTruth__torque_cmd(const void * untyped_member)
{
  (void)untyped_member;
  return 4;
}

const void * get_const_function__PlantTruth__torque_cmd(const void * untyped_member, size_t index)
{
  const auto & member =
    *reinterpret_cast<const std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void * get_function__PlantTruth__torque_cmd(void * untyped_member, size_t index)
{
  auto & member =
    *reinterpret_cast<std::array<double, 4> *>(untyped_member);
  return &member[index];
}

void fetch_function__PlantTruth__torque_cmd(
  const void * untyped_member, size_t index, void * untyped_value)
{
  const auto & item = *reinterpret_cast<const double *>(
    get_const_function__PlantTruth__torque_cmd(untyped_member, index));
  auto & value = *reinterpret_cast<double *>(untyped_value);
  value = item;
}

void assign_function__PlantTruth__torque_cmd(
  void * untyped_member, size_t index, const void * untyped_value)
{
  auto & item = *reinterpret_cast<double *>(
    get_function__PlantTruth__torque_cmd(untyped_member, index));
  const auto & value = *reinterpret_cast<const double *>(untyped_value);
  item = value;
}

static const ::rosidl_typesupport_introspection_cpp::MessageMember PlantTruth_message_member_array[14] = {
  {
    "header",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_MESSAGE,  // type
    0,  // upper bound of string
    ::rosidl_typesupport_introspection_cpp::get_message_type_support_handle<std_msgs::msg::Header>(),  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, header),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "fx",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, fx),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__fx,  // size() function pointer
    get_const_function__PlantTruth__fx,  // get_const(index) function pointer
    get_function__PlantTruth__fx,  // get(index) function pointer
    fetch_function__PlantTruth__fx,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__fx,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "fy",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, fy),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__fy,  // size() function pointer
    get_const_function__PlantTruth__fy,  // get_const(index) function pointer
    get_function__PlantTruth__fy,  // get(index) function pointer
    fetch_function__PlantTruth__fy,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__fy,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "fz",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, fz),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__fz,  // size() function pointer
    get_const_function__PlantTruth__fz,  // get_const(index) function pointer
    get_function__PlantTruth__fz,  // get(index) function pointer
    fetch_function__PlantTruth__fz,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__fz,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "slip_angle",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, slip_angle),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__slip_angle,  // size() function pointer
    get_const_function__PlantTruth__slip_angle,  // get_const(index) function pointer
    get_function__PlantTruth__slip_angle,  // get(index) function pointer
    fetch_function__PlantTruth__slip_angle,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__slip_angle,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "slip_ratio",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, slip_ratio),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__slip_ratio,  // size() function pointer
    get_const_function__PlantTruth__slip_ratio,  // get_const(index) function pointer
    get_function__PlantTruth__slip_ratio,  // get(index) function pointer
    fetch_function__PlantTruth__slip_ratio,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__slip_ratio,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "camber",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, camber),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__camber,  // size() function pointer
    get_const_function__PlantTruth__camber,  // get_const(index) function pointer
    get_function__PlantTruth__camber,  // get(index) function pointer
    fetch_function__PlantTruth__camber,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__camber,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "roll",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, roll),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "roll_rate",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, roll_rate),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "motor_torque",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, motor_torque),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__motor_torque,  // size() function pointer
    get_const_function__PlantTruth__motor_torque,  // get_const(index) function pointer
    get_function__PlantTruth__motor_torque,  // get(index) function pointer
    fetch_function__PlantTruth__motor_torque,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__motor_torque,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "motor_torque_limit",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, motor_torque_limit),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__motor_torque_limit,  // size() function pointer
    get_const_function__PlantTruth__motor_torque_limit,  // get_const(index) function pointer
    get_function__PlantTruth__motor_torque_limit,  // get(index) function pointer
    fetch_function__PlantTruth__motor_torque_limit,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__motor_torque_limit,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "delta_cmd",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, delta_cmd),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "gamma_cmd",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    false,  // is array
    0,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, gamma_cmd),  // bytes offset in struct
    nullptr,  // default value
    nullptr,  // size() function pointer
    nullptr,  // get_const(index) function pointer
    nullptr,  // get(index) function pointer
    nullptr,  // fetch(index, &value) function pointer
    nullptr,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  },
  {
    "torque_cmd",  // name
    ::rosidl_typesupport_introspection_cpp::ROS_TYPE_DOUBLE,  // type
    0,  // upper bound of string
    nullptr,  // members of sub message
    false,  // is key
    true,  // is array
    4,  // array size
    false,  // is upper bound
    offsetof(arc_tvc_msgs::msg::PlantTruth, torque_cmd),  // bytes offset in struct
    nullptr,  // default value
    size_function__PlantTruth__torque_cmd,  // size() function pointer
    get_const_function__PlantTruth__torque_cmd,  // get_const(index) function pointer
    get_function__PlantTruth__torque_cmd,  // get(index) function pointer
    fetch_function__PlantTruth__torque_cmd,  // fetch(index, &value) function pointer
    assign_function__PlantTruth__torque_cmd,  // assign(index, value) function pointer
    nullptr  // resize(index) function pointer
  }
};

static const ::rosidl_typesupport_introspection_cpp::MessageMembers PlantTruth_message_members = {
  "arc_tvc_msgs::msg",  // message namespace
  "PlantTruth",  // message name
  14,  // number of fields
  sizeof(arc_tvc_msgs::msg::PlantTruth),
  false,  // has_any_key_member_
  PlantTruth_message_member_array,  // message members
  PlantTruth_init_function,  // function to initialize message memory (memory has to be allocated)
  PlantTruth_fini_function  // function to terminate message instance (will not free memory)
};

static const rosidl_message_type_support_t PlantTruth_message_type_support_handle = {
  ::rosidl_typesupport_introspection_cpp::typesupport_identifier,
  &PlantTruth_message_members,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__PlantTruth__get_type_hash,
  &arc_tvc_msgs__msg__PlantTruth__get_type_description,
  &arc_tvc_msgs__msg__PlantTruth__get_type_description_sources,
};

}  // namespace rosidl_typesupport_introspection_cpp

}  // namespace msg

}  // namespace arc_tvc_msgs


namespace rosidl_typesupport_introspection_cpp
{

template<>
ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
get_message_type_support_handle<arc_tvc_msgs::msg::PlantTruth>()
{
  return &::arc_tvc_msgs::msg::rosidl_typesupport_introspection_cpp::PlantTruth_message_type_support_handle;
}

}  // namespace rosidl_typesupport_introspection_cpp

#ifdef __cplusplus
extern "C"
{
#endif

ROSIDL_TYPESUPPORT_INTROSPECTION_CPP_PUBLIC
const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_cpp, arc_tvc_msgs, msg, PlantTruth)() {
  return &::arc_tvc_msgs::msg::rosidl_typesupport_introspection_cpp::PlantTruth_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif
