// generated from rosidl_generator_c/resource/idl__functions.h.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/steering_command.h"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__FUNCTIONS_H_
#define ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__FUNCTIONS_H_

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
#include "arc_tvc_msgs/msg/rosidl_generator_c__visibility_control.h"

#include "arc_tvc_msgs/msg/detail/steering_command__struct.h"

/// Initialize msg/SteeringCommand message.
/**
 * If the init function is called twice for the same message without
 * calling fini inbetween previously allocated memory will be leaked.
 * \param[in,out] msg The previously allocated message pointer.
 * Fields without a default value will not be initialized by this function.
 * You might want to call memset(msg, 0, sizeof(
 * arc_tvc_msgs__msg__SteeringCommand
 * )) before or use
 * arc_tvc_msgs__msg__SteeringCommand__create()
 * to allocate and initialize the message.
 * \return true if initialization was successful, otherwise false
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__init(arc_tvc_msgs__msg__SteeringCommand * msg);

/// Finalize msg/SteeringCommand message.
/**
 * \param[in,out] msg The allocated message pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
void
arc_tvc_msgs__msg__SteeringCommand__fini(arc_tvc_msgs__msg__SteeringCommand * msg);

/// Create msg/SteeringCommand message.
/**
 * It allocates the memory for the message, sets the memory to zero, and
 * calls
 * arc_tvc_msgs__msg__SteeringCommand__init().
 * \return The pointer to the initialized message if successful,
 * otherwise NULL
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
arc_tvc_msgs__msg__SteeringCommand *
arc_tvc_msgs__msg__SteeringCommand__create(void);

/// Destroy msg/SteeringCommand message.
/**
 * It calls
 * arc_tvc_msgs__msg__SteeringCommand__fini()
 * and frees the memory of the message.
 * \param[in,out] msg The allocated message pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
void
arc_tvc_msgs__msg__SteeringCommand__destroy(arc_tvc_msgs__msg__SteeringCommand * msg);

/// Check for msg/SteeringCommand message equality.
/**
 * \param[in] lhs The message on the left hand size of the equality operator.
 * \param[in] rhs The message on the right hand size of the equality operator.
 * \return true if messages are equal, otherwise false.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__are_equal(const arc_tvc_msgs__msg__SteeringCommand * lhs, const arc_tvc_msgs__msg__SteeringCommand * rhs);

/// Copy a msg/SteeringCommand message.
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
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__copy(
  const arc_tvc_msgs__msg__SteeringCommand * input,
  arc_tvc_msgs__msg__SteeringCommand * output);

/// Retrieve pointer to the hash of the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_type_hash_t *
arc_tvc_msgs__msg__SteeringCommand__get_type_hash(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_runtime_c__type_description__TypeDescription *
arc_tvc_msgs__msg__SteeringCommand__get_type_description(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the single raw source text that defined this type.
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_runtime_c__type_description__TypeSource *
arc_tvc_msgs__msg__SteeringCommand__get_individual_type_description_source(
  const rosidl_message_type_support_t * type_support);

/// Retrieve pointer to the recursive raw sources that defined the description of this type.
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_runtime_c__type_description__TypeSource__Sequence *
arc_tvc_msgs__msg__SteeringCommand__get_type_description_sources(
  const rosidl_message_type_support_t * type_support);

/// Initialize array of msg/SteeringCommand messages.
/**
 * It allocates the memory for the number of elements and calls
 * arc_tvc_msgs__msg__SteeringCommand__init()
 * for each element of the array.
 * \param[in,out] array The allocated array pointer.
 * \param[in] size The size / capacity of the array.
 * \return true if initialization was successful, otherwise false
 * If the array pointer is valid and the size is zero it is guaranteed
 # to return true.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__init(arc_tvc_msgs__msg__SteeringCommand__Sequence * array, size_t size);

/// Finalize array of msg/SteeringCommand messages.
/**
 * It calls
 * arc_tvc_msgs__msg__SteeringCommand__fini()
 * for each element of the array and frees the memory for the number of
 * elements.
 * \param[in,out] array The initialized array pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
void
arc_tvc_msgs__msg__SteeringCommand__Sequence__fini(arc_tvc_msgs__msg__SteeringCommand__Sequence * array);

/// Create array of msg/SteeringCommand messages.
/**
 * It allocates the memory for the array and calls
 * arc_tvc_msgs__msg__SteeringCommand__Sequence__init().
 * \param[in] size The size / capacity of the array.
 * \return The pointer to the initialized array if successful, otherwise NULL
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
arc_tvc_msgs__msg__SteeringCommand__Sequence *
arc_tvc_msgs__msg__SteeringCommand__Sequence__create(size_t size);

/// Destroy array of msg/SteeringCommand messages.
/**
 * It calls
 * arc_tvc_msgs__msg__SteeringCommand__Sequence__fini()
 * on the array,
 * and frees the memory of the array.
 * \param[in,out] array The initialized array pointer.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
void
arc_tvc_msgs__msg__SteeringCommand__Sequence__destroy(arc_tvc_msgs__msg__SteeringCommand__Sequence * array);

/// Check for msg/SteeringCommand message array equality.
/**
 * \param[in] lhs The message array on the left hand size of the equality operator.
 * \param[in] rhs The message array on the right hand size of the equality operator.
 * \return true if message arrays are equal in size and content, otherwise false.
 */
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__are_equal(const arc_tvc_msgs__msg__SteeringCommand__Sequence * lhs, const arc_tvc_msgs__msg__SteeringCommand__Sequence * rhs);

/// Copy an array of msg/SteeringCommand messages.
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
ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__copy(
  const arc_tvc_msgs__msg__SteeringCommand__Sequence * input,
  arc_tvc_msgs__msg__SteeringCommand__Sequence * output);

#ifdef __cplusplus
}
#endif

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__FUNCTIONS_H_
