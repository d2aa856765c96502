// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/steering_command__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"

bool
arc_tvc_msgs__msg__SteeringCommand__init(arc_tvc_msgs__msg__SteeringCommand * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__SteeringCommand__fini(msg);
    return false;
  }
  // delta_f
  return true;
}

void
arc_tvc_msgs__msg__SteeringCommand__fini(arc_tvc_msgs__msg__SteeringCommand * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // delta_f
}

bool
arc_tvc_msgs__msg__SteeringCommand__are_equal(const arc_tvc_msgs__msg__SteeringCommand * lhs, const arc_tvc_msgs__msg__SteeringCommand * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__are_equal(
      &(lhs->header), &(rhs->header)))
  {
    return false;
  }
  // delta_f
  if (lhs->delta_f != rhs->delta_f) {
    return false;
  }
  return true;
}

bool
arc_tvc_msgs__msg__SteeringCommand__copy(
  const arc_tvc_msgs__msg__SteeringCommand * input,
  arc_tvc_msgs__msg__SteeringCommand * output)
{
  if (!input || !output) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__copy(
      &(input->header), &(output->header)))
  {
    return false;
  }
  // delta_f
  output->delta_f = input->delta_f;
  return true;
}

arc_tvc_msgs__msg__SteeringCommand *
arc_tvc_msgs__msg__SteeringCommand__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__SteeringCommand * msg = (arc_tvc_msgs__msg__SteeringCommand *)allocator.allocate(sizeof(arc_tvc_msgs__msg__SteeringCommand), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__SteeringCommand));
  bool success = arc_tvc_msgs__msg__SteeringCommand__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__SteeringCommand__destroy(arc_tvc_msgs__msg__SteeringCommand * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__SteeringCommand__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__init(arc_tvc_msgs__msg__SteeringCommand__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__SteeringCommand * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__SteeringCommand *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__SteeringCommand), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__SteeringCommand__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__SteeringCommand__fini(&data[i - 1]);
      }
      allocator.deallocate(data, allocator.state);
      return false;
    }
  }
  array->data = data;
  array->size = size;
  array->capacity = size;
  return true;
}

void
arc_tvc_msgs__msg__SteeringCommand__Sequence__fini(arc_tvc_msgs__msg__SteeringCommand__Sequence * array)
{
  if (!array) {
    return;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();

  if (array->data) {
    // ensure that data and capacity values are consistent
    assert(array->capacity > 0);
    // finalize all array elements
    for (size_t i = 0; i < array->capacity; ++i) {
      arc_tvc_msgs__msg__SteeringCommand__fini(&array->data[i]);
    }
    allocator.deallocate(array->data, allocator.state);
    array->data = NULL;
    array->size = 0;
    array->capacity = 0;
  } else {
    // ensure that data, size, and capacity values are consistent
    assert(0 == array->size);
    assert(0 == array->capacity);
  }
}

arc_tvc_msgs__msg__SteeringCommand__Sequence *
arc_tvc_msgs__msg__SteeringCommand__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__SteeringCommand__Sequence * array = (arc_tvc_msgs__msg__SteeringCommand__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__SteeringCommand__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__SteeringCommand__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__SteeringCommand__Sequence__destroy(arc_tvc_msgs__msg__SteeringCommand__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__SteeringCommand__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__are_equal(const arc_tvc_msgs__msg__SteeringCommand__Sequence * lhs, const arc_tvc_msgs__msg__SteeringCommand__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__SteeringCommand__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__SteeringCommand__Sequence__copy(
  const arc_tvc_msgs__msg__SteeringCommand__Sequence * input,
  arc_tvc_msgs__msg__SteeringCommand__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__SteeringCommand);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__SteeringCommand * data =
      (arc_tvc_msgs__msg__SteeringCommand *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__SteeringCommand__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__SteeringCommand__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__SteeringCommand__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
