// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/CamberCommand.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/camber_command__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"

bool
arc_tvc_msgs__msg__CamberCommand__init(arc_tvc_msgs__msg__CamberCommand * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__CamberCommand__fini(msg);
    return false;
  }
  // gamma_r
  return true;
}

void
arc_tvc_msgs__msg__CamberCommand__fini(arc_tvc_msgs__msg__CamberCommand * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // gamma_r
}

bool
arc_tvc_msgs__msg__CamberCommand__are_equal(const arc_tvc_msgs__msg__CamberCommand * lhs, const arc_tvc_msgs__msg__CamberCommand * rhs)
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
  // gamma_r
  if (lhs->gamma_r != rhs->gamma_r) {
    return false;
  }
  return true;
}

bool
arc_tvc_msgs__msg__CamberCommand__copy(
  const arc_tvc_msgs__msg__CamberCommand * input,
  arc_tvc_msgs__msg__CamberCommand * output)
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
  // gamma_r
  output->gamma_r = input->gamma_r;
  return true;
}

arc_tvc_msgs__msg__CamberCommand *
arc_tvc_msgs__msg__CamberCommand__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__CamberCommand * msg = (arc_tvc_msgs__msg__CamberCommand *)allocator.allocate(sizeof(arc_tvc_msgs__msg__CamberCommand), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__CamberCommand));
  bool success = arc_tvc_msgs__msg__CamberCommand__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__CamberCommand__destroy(arc_tvc_msgs__msg__CamberCommand * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__CamberCommand__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__CamberCommand__Sequence__init(arc_tvc_msgs__msg__CamberCommand__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__CamberCommand * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__CamberCommand *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__CamberCommand), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__CamberCommand__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__CamberCommand__fini(&data[i - 1]);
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
arc_tvc_msgs__msg__CamberCommand__Sequence__fini(arc_tvc_msgs__msg__CamberCommand__Sequence * array)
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
      arc_tvc_msgs__msg__CamberCommand__fini(&array->data[i]);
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

arc_tvc_msgs__msg__CamberCommand__Sequence *
arc_tvc_msgs__msg__CamberCommand__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__CamberCommand__Sequence * array = (arc_tvc_msgs__msg__CamberCommand__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__CamberCommand__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__CamberCommand__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__CamberCommand__Sequence__destroy(arc_tvc_msgs__msg__CamberCommand__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__CamberCommand__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__CamberCommand__Sequence__are_equal(const arc_tvc_msgs__msg__CamberCommand__Sequence * lhs, const arc_tvc_msgs__msg__CamberCommand__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__CamberCommand__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__CamberCommand__Sequence__copy(
  const arc_tvc_msgs__msg__CamberCommand__Sequence * input,
  arc_tvc_msgs__msg__CamberCommand__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__CamberCommand);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__CamberCommand * data =
      (arc_tvc_msgs__msg__CamberCommand *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__CamberCommand__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__CamberCommand__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__CamberCommand__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
