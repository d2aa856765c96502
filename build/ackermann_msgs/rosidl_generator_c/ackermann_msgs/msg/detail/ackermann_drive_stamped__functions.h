// generated from rosidl_generator_c/resource/idl__functions.h.em
// with input from ackermann_msgs:msg/AckermannDriveStamped.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "ackermann_msgs/msg/ackermann_drive_stamped.h"


#ifndef ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__FUNCTIONS_H_
#define ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__FUNCTIONS_H_

#ifdef __cplusplus
extern "C"
{
#endif

#include <stdbool.h>
#include <stdlib.h>

#include "rosidl_runtime_c/action_type_support_struct.h"
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "rosidl_runtime_c/service_type_support_struct.h"
#include "rosidl_runtime_c/type_description/type_description__struct.h"
#include "rosidl_runtime_c/type_description/type_source__struct.h"
#include "rosidl_runtime_c/type_hash.h"
#include "rosidl_runtime_c/visibility_control.h"
#include "ackermann_msgs/msg/rosidl_generator_c__visibility_control.h"

#include "ackermann_msgs/msg/detail/ackermann_drive_stamped__struct.h"

/// Initialize msg/AckermannDriveStamped message.
/**
 * If the init function is called twice for the same message without
 * calling fini inbetween previously allocated memory will be leaked.
 * \param[in,out] msg The previously allocated message pointer.
 * Fields without a default value will not be initialized by this function.
 * You might want to call memset(msg, 0, sizeof(
 * ackermann_msgs__msg__AckermannDriveStamped
 * )) before or use
 * ackermann_msgs__msg__AckermannDriveStamped__create()
 * to allocate and initialize the message.
 * \return true if initialization was successful, otherwise false
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__init(ackermann_msgs__msg__AckermannDriveStamped * msg);

/// Finalize msg/AckermannDriveStamped message.
/**
 * \param[in,out] msg The allocated message pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
void
ackermann_msgs__msg__AckermannDriveStamped__fini(ackermann_msgs__msg__AckermannDriveStamped * msg);

/// Create msg/AckermannDriveStamped message.
/**
 * It allocates the memory for the message, sets the memory to zero, and
 * calls
 * ackermann_msgs__msg__AckermannDriveStamped__init().
 * \return The pointer to the initialized message if successful,
 * otherwise NULL
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
ackermann_msgs__msg__AckermannDriveStamped *
ackermann_msgs__msg__AckermannDriveStamped__create(void);

/// Destroy msg/AckermannDriveStamped message.
/**
 * It calls
 * ackermann_msgs__msg__AckermannDriveStamped__fini()
 * and frees the memory of the message.
 * \param[in,out] msg The allocated message pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
void
ackermann_msgs__msg__AckermannDriveStamped__destroy(ackermann_msgs__msg__AckermannDriveStamped * msg);

/// Check for msg/AckermannDriveStamped message equality.
/**
 * \param[in] lhs The message on the left hand size of the equality operator.
 * \param[in] rhs The message on the right hand size of the equality operator.
 * \return true if messages are equal, otherwise false.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__are_equal(const ackermann_msgs__msg__AckermannDriveStamped * lhs, const ackermann_msgs__msg__AckermannDriveStamped * rhs);

/// Copy a msg/AckermannDriveStamped message.
/**
 * This functions performs a deep copy, as opposed to the shallow copy that
 * plain assignment yields.
 *
 * \param[in] input The source message pointer.
 * \param[out] output The target message pointer, which must
 *   have been initialized before calling this function.
 * \return true if successful, or false if either pointer is null
 *   or memory allocation fails.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__copy(
  const ackermann_msgs__msg__AckermannDriveStamped * input,
  ackermann_msgs__msg__AckermannDriveStamped * output);

/// Retrieve pointer to the hash of the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
const rosidl_type_hash_t *
ackermann_msgs__msg__AckermannDriveStamped__get_type_hash(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
const rosidl_runtime_c__type_description__TypeDescription *
ackermann_msgs__msg__AckermannDriveStamped__get_type_description(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the single raw source text that defined this type.
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
const rosidl_runtime_c__type_description__TypeSource *
ackermann_msgs__msg__AckermannDriveStamped__get_individual_type_description_source(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the recursive raw sources that defined the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
const rosidl_runtime_c__type_description__TypeSource__Sequence *
ackermann_msgs__msg__AckermannDriveStamped__get_type_description_sources(
  const rosidl_message_type_support_t * type_support);

/// Initialize array of msg/AckermannDriveStamped messages.
/**
 * It allocates the memory for the number of elements and calls
 * ackermann_msgs__msg__AckermannDriveStamped__init()
 * for each element of the array.
 * \param[in,out] array The allocated array pointer.
 * \param[in] size The size / capacity of the array.
 * \return true if initialization was successful, otherwise false
 * If the array pointer is valid and the size is zero it is guaranteed
 # to return true.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__Sequence__init(ackermann_msgs__msg__AckermannDriveStamped__Sequence * array, size_t size);

/// Finalize array of msg/AckermannDriveStamped messages.
/**
 * It calls
 * ackermann_msgs__msg__AckermannDriveStamped__fini()
 * for each element of the array and frees the memory for the number of
 * elements.
 * \param[in,out] array The initialized array pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
void
ackermann_msgs__msg__AckermannDriveStamped__Sequence__fini(ackermann_msgs__msg__AckermannDriveStamped__Sequence * array);

/// Create array of msg/AckermannDriveStamped messages.
/**
 * It allocates the memory for the array and calls
 * ackermann_msgs__msg__AckermannDriveStamped__Sequence__init().
 * \param[in] size The size / capacity of the array.
 * \return The pointer to the initialized array if successful, otherwise NULL
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
ackermann_msgs__msg__AckermannDriveStamped__Sequence *
ackermann_msgs__msg__AckermannDriveStamped__Sequence__create(size_t size);

/// Destroy array of msg/AckermannDriveStamped messages.
/**
 * It calls
 * ackermann_msgs__msg__AckermannDriveStamped__Sequence__fini()
 * on the array,
 * and frees the memory of the array.
 * \param[in,out] array The initialized array pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
void
ackermann_msgs__msg__AckermannDriveStamped__Sequence__destroy(ackermann_msgs__msg__AckermannDriveStamped__Sequence * array);

/// Check for msg/AckermannDriveStamped message array equality.
/**
 * \param[in] lhs The message array on the left hand size of the equality operator.
 * \param[in] rhs The message array on the right hand size of the equality operator.
 * \return true if message arrays are equal in size and content, otherwise false.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__Sequence__are_equal(const ackermann_msgs__msg__AckermannDriveStamped__Sequence * lhs, const ackermann_msgs__msg__AckermannDriveStamped__Sequence * rhs);

/// Copy an array of msg/AckermannDriveStamped messages.
/**
 * This functions performs a deep copy, as opposed to the shallow copy that
 * plain assignment yields.
 *
 * \param[in] input The source array pointer.
 * \param[out] output The target array pointer, which must
 *   have been initialized before calling this function.
 * \return true if successful, or false if either pointer
 *   is null or memory allocation fails.
 */
ROSIDL_GENERATOR_C_PUBLIC_ackermann_msgs
bool
ackermann_msgs__msg__AckermannDriveStamped__Sequence__copy(
  const ackermann_msgs__msg__AckermannDriveStamped__Sequence * input,
  ackermann_msgs__msg__AckermannDriveStamped__Sequence * output);

#ifdef __cplusplus
}
#endif

#endif  // ACKERMANN_MSGS__MSG__DETAIL__ACKERMANN_DRIVE_STAMPED__FUNCTIONS_H_
