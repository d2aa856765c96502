// generated from rosidl_typesupport_fastrtps_c/resource/idl__type_support_c.cpp.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/wheel_command__rosidl_typesupport_fastrtps_c.h"


#include <cassert>
#include <cstddef>
#include <limits>
#include <string>
#include "rosidl_typesupport_fastrtps_c/identifier.h"
#include "rosidl_typesupport_fastrtps_c/serialization_helpers.hpp"
#include "rosidl_typesupport_fastrtps_c/wstring_conversion.hpp"
#include "rosidl_typesupport_fastrtps_cpp/message_type_support.h"
#include "arc_tvc_msgs/msg/rosidl_typesupport_fastrtps_c__visibility_control.h"
#include "arc_tvc_msgs/msg/detail/wheel_command__struct.h"
#include "arc_tvc_msgs/msg/detail/wheel_command__functions.h"
#include "fastcdr/Cdr.h"

#ifndef _WIN32
# pragma GCC diagnostic push
# pragma GCC diagnostic ignored "-Wunused-parameter"
# ifdef __clang__
#  pragma clang diagnostic ignored "-Wdeprecated-register"
#  pragma clang diagnostic ignored "-Wreturn-type-c-linkage"
# endif
#endif
#ifndef _WIN32
# pragma GCC diagnostic pop
#endif

// includes and forward declarations of message dependencies and their conversion functions

#if defined(__cplusplus)
extern "C"
{
#endif

#include "rosidl_runtime_c/string.h"  // solver_status
#include "rosidl_runtime_c/string_functions.h"  // solver_status
#include "std_msgs/msg/detail/header__functions.h"  // header

// forward declare type support functions

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
bool cdr_serialize_std_msgs__msg__Header(
  const std_msgs__msg__Header * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
bool cdr_deserialize_std_msgs__msg__Header(
  eprosima::fastcdr::Cdr & cdr,
  std_msgs__msg__Header * ros_message);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
size_t get_serialized_size_std_msgs__msg__Header(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
size_t max_serialized_size_std_msgs__msg__Header(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
bool cdr_serialize_key_std_msgs__msg__Header(
  const std_msgs__msg__Header * ros_message,
  eprosima::fastcdr::Cdr & cdr);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
size_t get_serialized_size_key_std_msgs__msg__Header(
  const void * untyped_ros_message,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
size_t max_serialized_size_key_std_msgs__msg__Header(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment);

ROSIDL_TYPESUPPORT_FASTRTPS_C_IMPORT_arc_tvc_msgs
const rosidl_message_type_support_t *
  ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, std_msgs, msg, Header)();


using _WheelCommand__ros_msg_type = arc_tvc_msgs__msg__WheelCommand;


ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_serialize_arc_tvc_msgs__msg__WheelCommand(
  const arc_tvc_msgs__msg__WheelCommand * ros_message,
  eprosima::fastcdr::Cdr & cdr)
{
  // Field name: header
  {
    cdr_serialize_std_msgs__msg__Header(
      &ros_message->header, cdr);
  }

  // Field name: torque
  {
    size_t size = 4;
    auto array_ptr = ros_message->torque;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: fx
  {
    size_t size = 4;
    auto array_ptr = ros_message->fx;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: mode
  {
    cdr << ros_message->mode;
  }

  // Field name: stability_index
  {
    cdr << ros_message->stability_index;
  }

  // Field name: delta_mz
  {
    cdr << ros_message->delta_mz;
  }

  // Field name: mz_achieved
  {
    cdr << ros_message->mz_achieved;
  }

  // Field name: fx_demand
  {
    cdr << ros_message->fx_demand;
  }

  // Field name: fx_achieved
  {
    cdr << ros_message->fx_achieved;
  }

  // Field name: saturated
  {
    size_t size = 4;
    auto array_ptr = ros_message->saturated;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: failed
  {
    size_t size = 4;
    auto array_ptr = ros_message->failed;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: equality_relaxed
  {
    cdr << (ros_message->equality_relaxed ? true : false);
  }

  // Field name: fallback
  {
    cdr << (ros_message->fallback ? true : false);
  }

  // Field name: solver_status
  {
    const rosidl_runtime_c__String * str = &ros_message->solver_status;
    if (str->capacity == 0 || str->capacity <= str->size) {
      fprintf(stderr, "string capacity not greater than size\n");
      return false;
    }
    if (str->data[str->size] != '\0') {
      fprintf(stderr, "string not null-terminated\n");
      return false;
    }
    cdr << str->data;
  }

  return true;
}

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_deserialize_arc_tvc_msgs__msg__WheelCommand(
  eprosima::fastcdr::Cdr & cdr,
  arc_tvc_msgs__msg__WheelCommand * ros_message)
{
  // Field name: header
  {
    cdr_deserialize_std_msgs__msg__Header(cdr, &ros_message->header);
  }

  // Field name: torque
  {
    size_t size = 4;
    auto array_ptr = ros_message->torque;
    cdr.deserialize_array(array_ptr, size);
  }

  // Field name: fx
  {
    size_t size = 4;
    auto array_ptr = ros_message->fx;
    cdr.deserialize_array(array_ptr, size);
  }

  // Field name: mode
  {
    cdr >> ros_message->mode;
  }

  // Field name: stability_index
  {
    cdr >> ros_message->stability_index;
  }

  // Field name: delta_mz
  {
    cdr >> ros_message->delta_mz;
  }

  // Field name: mz_achieved
  {
    cdr >> ros_message->mz_achieved;
  }

  // Field name: fx_demand
  {
    cdr >> ros_message->fx_demand;
  }

  // Field name: fx_achieved
  {
    cdr >> ros_message->fx_achieved;
  }

  // Field name: saturated
  {
    size_t size = 4;
    auto array_ptr = ros_message->saturated;
    for (size_t i = 0; i < size; ++i) {
      uint8_t tmp;
      cdr >> tmp;
      array_ptr[i] = tmp ? true : false;
    }
  }

  // Field name: failed
  {
    size_t size = 4;
    auto array_ptr = ros_message->failed;
    for (size_t i = 0; i < size; ++i) {
      uint8_t tmp;
      cdr >> tmp;
      array_ptr[i] = tmp ? true : false;
    }
  }

  // Field name: equality_relaxed
  {
    uint8_t tmp;
    cdr >> tmp;
    ros_message->equality_relaxed = tmp ? true : false;
  }

  // Field name: fallback
  {
    uint8_t tmp;
    cdr >> tmp;
    ros_message->fallback = tmp ? true : false;
  }

  // Field name: solver_status
  {
    std::string tmp;
    cdr >> tmp;
    if (!ros_message->solver_status.data) {
      rosidl_runtime_c__String__init(&ros_message->solver_status);
    }
    bool succeeded = rosidl_runtime_c__String__assign(
      &ros_message->solver_status,
      tmp.c_str());
    if (!succeeded) {
      fprintf(stderr, "failed to assign string into field 'solver_status'\n");
      return false;
    }
  }

  return true;
}  // NOLINT(readability/fn_size)


ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t get_serialized_size_arc_tvc_msgs__msg__WheelCommand(
  const void * untyped_ros_message,
  size_t current_alignment)
{
  const _WheelCommand__ros_msg_type * ros_message = static_cast<const _WheelCommand__ros_msg_type *>(untyped_ros_message);
  (void)ros_message;
  size_t initial_alignment = current_alignment;

  const size_t padding = 4;
  const size_t wchar_size = 4;
  (void)padding;
  (void)wchar_size;

  // Field name: header
  current_alignment += get_serialized_size_std_msgs__msg__Header(
    &(ros_message->header), current_alignment);

  // Field name: torque
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->torque;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->fx;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: mode
  {
    size_t item_size = sizeof(ros_message->mode);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: stability_index
  {
    size_t item_size = sizeof(ros_message->stability_index);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: delta_mz
  {
    size_t item_size = sizeof(ros_message->delta_mz);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: mz_achieved
  {
    size_t item_size = sizeof(ros_message->mz_achieved);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx_demand
  {
    size_t item_size = sizeof(ros_message->fx_demand);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx_achieved
  {
    size_t item_size = sizeof(ros_message->fx_achieved);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: saturated
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->saturated;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: failed
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->failed;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: equality_relaxed
  {
    size_t item_size = sizeof(ros_message->equality_relaxed);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fallback
  {
    size_t item_size = sizeof(ros_message->fallback);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: solver_status
  current_alignment += padding +
    eprosima::fastcdr::Cdr::alignment(current_alignment, padding) +
    (ros_message->solver_status.size + 1);

  return current_alignment - initial_alignment;
}


ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t max_serialized_size_arc_tvc_msgs__msg__WheelCommand(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment)
{
  size_t initial_alignment = current_alignment;

  const size_t padding = 4;
  const size_t wchar_size = 4;
  size_t last_member_size = 0;
  (void)last_member_size;
  (void)padding;
  (void)wchar_size;

  full_bounded = true;
  is_plain = true;

  // Field name: header
  {
    size_t array_size = 1;
    last_member_size = 0;
    for (size_t index = 0; index < array_size; ++index) {
      bool inner_full_bounded;
      bool inner_is_plain;
      size_t inner_size;
      inner_size =
        max_serialized_size_std_msgs__msg__Header(
        inner_full_bounded, inner_is_plain, current_alignment);
      last_member_size += inner_size;
      current_alignment += inner_size;
      full_bounded &= inner_full_bounded;
      is_plain &= inner_is_plain;
    }
  }

  // Field name: torque
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: mode
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: stability_index
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: delta_mz
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: mz_achieved
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx_demand
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx_achieved
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: saturated
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: failed
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: equality_relaxed
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: fallback
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: solver_status
  {
    size_t array_size = 1;
    full_bounded = false;
    is_plain = false;
    for (size_t index = 0; index < array_size; ++index) {
      current_alignment += padding +
        eprosima::fastcdr::Cdr::alignment(current_alignment, padding) +
        1;
    }
  }


  size_t ret_val = current_alignment - initial_alignment;
  if (is_plain) {
    // All members are plain, and type is not empty.
    // We still need to check that the in-memory alignment
    // is the same as the CDR mandated alignment.
    using DataType = arc_tvc_msgs__msg__WheelCommand;
    is_plain =
      (
      offsetof(DataType, solver_status) +
      last_member_size
      ) == ret_val;
  }
  return ret_val;
}

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
bool cdr_serialize_key_arc_tvc_msgs__msg__WheelCommand(
  const arc_tvc_msgs__msg__WheelCommand * ros_message,
  eprosima::fastcdr::Cdr & cdr)
{
  // Field name: header
  {
    cdr_serialize_key_std_msgs__msg__Header(
      &ros_message->header, cdr);
  }

  // Field name: torque
  {
    size_t size = 4;
    auto array_ptr = ros_message->torque;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: fx
  {
    size_t size = 4;
    auto array_ptr = ros_message->fx;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: mode
  {
    cdr << ros_message->mode;
  }

  // Field name: stability_index
  {
    cdr << ros_message->stability_index;
  }

  // Field name: delta_mz
  {
    cdr << ros_message->delta_mz;
  }

  // Field name: mz_achieved
  {
    cdr << ros_message->mz_achieved;
  }

  // Field name: fx_demand
  {
    cdr << ros_message->fx_demand;
  }

  // Field name: fx_achieved
  {
    cdr << ros_message->fx_achieved;
  }

  // Field name: saturated
  {
    size_t size = 4;
    auto array_ptr = ros_message->saturated;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: failed
  {
    size_t size = 4;
    auto array_ptr = ros_message->failed;
    cdr.serialize_array(array_ptr, size);
  }

  // Field name: equality_relaxed
  {
    cdr << (ros_message->equality_relaxed ? true : false);
  }

  // Field name: fallback
  {
    cdr << (ros_message->fallback ? true : false);
  }

  // Field name: solver_status
  {
    const rosidl_runtime_c__String * str = &ros_message->solver_status;
    if (str->capacity == 0 || str->capacity <= str->size) {
      fprintf(stderr, "string capacity not greater than size\n");
      return false;
    }
    if (str->data[str->size] != '\0') {
      fprintf(stderr, "string not null-terminated\n");
      return false;
    }
    cdr << str->data;
  }

  return true;
}

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t get_serialized_size_key_arc_tvc_msgs__msg__WheelCommand(
  const void * untyped_ros_message,
  size_t current_alignment)
{
  const _WheelCommand__ros_msg_type * ros_message = static_cast<const _WheelCommand__ros_msg_type *>(untyped_ros_message);
  (void)ros_message;

  size_t initial_alignment = current_alignment;

  const size_t padding = 4;
  const size_t wchar_size = 4;
  (void)padding;
  (void)wchar_size;

  // Field name: header
  current_alignment += get_serialized_size_key_std_msgs__msg__Header(
    &(ros_message->header), current_alignment);

  // Field name: torque
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->torque;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->fx;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: mode
  {
    size_t item_size = sizeof(ros_message->mode);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: stability_index
  {
    size_t item_size = sizeof(ros_message->stability_index);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: delta_mz
  {
    size_t item_size = sizeof(ros_message->delta_mz);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: mz_achieved
  {
    size_t item_size = sizeof(ros_message->mz_achieved);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx_demand
  {
    size_t item_size = sizeof(ros_message->fx_demand);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fx_achieved
  {
    size_t item_size = sizeof(ros_message->fx_achieved);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: saturated
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->saturated;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: failed
  {
    size_t array_size = 4;
    auto array_ptr = ros_message->failed;
    (void)array_ptr;
    size_t item_size = sizeof(array_ptr[0]);
    current_alignment += array_size * item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: equality_relaxed
  {
    size_t item_size = sizeof(ros_message->equality_relaxed);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: fallback
  {
    size_t item_size = sizeof(ros_message->fallback);
    current_alignment += item_size +
      eprosima::fastcdr::Cdr::alignment(current_alignment, item_size);
  }

  // Field name: solver_status
  current_alignment += padding +
    eprosima::fastcdr::Cdr::alignment(current_alignment, padding) +
    (ros_message->solver_status.size + 1);

  return current_alignment - initial_alignment;
}

ROSIDL_TYPESUPPORT_FASTRTPS_C_PUBLIC_arc_tvc_msgs
size_t max_serialized_size_key_arc_tvc_msgs__msg__WheelCommand(
  bool & full_bounded,
  bool & is_plain,
  size_t current_alignment)
{
  size_t initial_alignment = current_alignment;

  const size_t padding = 4;
  const size_t wchar_size = 4;
  size_t last_member_size = 0;
  (void)last_member_size;
  (void)padding;
  (void)wchar_size;

  full_bounded = true;
  is_plain = true;
  // Field name: header
  {
    size_t array_size = 1;
    last_member_size = 0;
    for (size_t index = 0; index < array_size; ++index) {
      bool inner_full_bounded;
      bool inner_is_plain;
      size_t inner_size;
      inner_size =
        max_serialized_size_key_std_msgs__msg__Header(
        inner_full_bounded, inner_is_plain, current_alignment);
      last_member_size += inner_size;
      current_alignment += inner_size;
      full_bounded &= inner_full_bounded;
      is_plain &= inner_is_plain;
    }
  }

  // Field name: torque
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: mode
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: stability_index
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: delta_mz
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: mz_achieved
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx_demand
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: fx_achieved
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint64_t);
    current_alignment += array_size * sizeof(uint64_t) +
      eprosima::fastcdr::Cdr::alignment(current_alignment, sizeof(uint64_t));
  }

  // Field name: saturated
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: failed
  {
    size_t array_size = 4;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: equality_relaxed
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: fallback
  {
    size_t array_size = 1;
    last_member_size = array_size * sizeof(uint8_t);
    current_alignment += array_size * sizeof(uint8_t);
  }

  // Field name: solver_status
  {
    size_t array_size = 1;
    full_bounded = false;
    is_plain = false;
    for (size_t index = 0; index < array_size; ++index) {
      current_alignment += padding +
        eprosima::fastcdr::Cdr::alignment(current_alignment, padding) +
        1;
    }
  }

  size_t ret_val = current_alignment - initial_alignment;
  if (is_plain) {
    // All members are plain, and type is not empty.
    // We still need to check that the in-memory alignment
    // is the same as the CDR mandated alignment.
    using DataType = arc_tvc_msgs__msg__WheelCommand;
    is_plain =
      (
      offsetof(DataType, solver_status) +
      last_member_size
      ) == ret_val;
  }
  return ret_val;
}


static bool _WheelCommand__cdr_serialize(
  const void * untyped_ros_message,
  eprosima::fastcdr::Cdr & cdr)
{
  if (!untyped_ros_message) {
    fprintf(stderr, "ros message handle is null\n");
    return false;
  }
  const arc_tvc_msgs__msg__WheelCommand * ros_message = static_cast<const arc_tvc_msgs__msg__WheelCommand *>(untyped_ros_message);
  (void)ros_message;
  return cdr_serialize_arc_tvc_msgs__msg__WheelCommand(ros_message, cdr);
}

static bool _WheelCommand__cdr_deserialize(
  eprosima::fastcdr::Cdr & cdr,
  void * untyped_ros_message)
{
  if (!untyped_ros_message) {
    fprintf(stderr, "ros message handle is null\n");
    return false;
  }
  arc_tvc_msgs__msg__WheelCommand * ros_message = static_cast<arc_tvc_msgs__msg__WheelCommand *>(untyped_ros_message);
  (void)ros_message;
  return cdr_deserialize_arc_tvc_msgs__msg__WheelCommand(cdr, ros_message);
}

static uint32_t _WheelCommand__get_serialized_size(const void * untyped_ros_message)
{
  return static_cast<uint32_t>(
    get_serialized_size_arc_tvc_msgs__msg__WheelCommand(
      untyped_ros_message, 0));
}

static size_t _WheelCommand__max_serialized_size(char & bounds_info)
{
  bool full_bounded;
  bool is_plain;
  size_t ret_val;

  ret_val = max_serialized_size_arc_tvc_msgs__msg__WheelCommand(
    full_bounded, is_plain, 0);

  bounds_info =
    is_plain ? ROSIDL_TYPESUPPORT_FASTRTPS_PLAIN_TYPE :
    full_bounded ? ROSIDL_TYPESUPPORT_FASTRTPS_BOUNDED_TYPE : ROSIDL_TYPESUPPORT_FASTRTPS_UNBOUNDED_TYPE;
  return ret_val;
}


static message_type_support_callbacks_t __callbacks_WheelCommand = {
  "arc_tvc_msgs::msg",
  "WheelCommand",
  _WheelCommand__cdr_serialize,
  _WheelCommand__cdr_deserialize,
  _WheelCommand__get_serialized_size,
  _WheelCommand__max_serialized_size,
  nullptr
};

static rosidl_message_type_support_t _WheelCommand__type_support = {
  rosidl_typesupport_fastrtps_c__identifier,
  &__callbacks_WheelCommand,
  get_message_typesupport_handle_function,
  &arc_tvc_msgs__msg__WheelCommand__get_type_hash,
  &arc_tvc_msgs__msg__WheelCommand__get_type_description,
  &arc_tvc_msgs__msg__WheelCommand__get_type_description_sources,
};

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, arc_tvc_msgs, msg, WheelCommand)() {
  return &_WheelCommand__type_support;
}

#if defined(__cplusplus)
}
#endif
