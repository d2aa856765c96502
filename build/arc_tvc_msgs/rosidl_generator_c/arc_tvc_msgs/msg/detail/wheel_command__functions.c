// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/wheel_command__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"
// Member `solver_status`
#include "rosidl_runtime_c/string_functions.h"

bool
arc_tvc_msgs__msg__WheelCommand__init(arc_tvc_msgs__msg__WheelCommand * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__WheelCommand__fini(msg);
    return false;
  }
  // torque
  // fx
  // mode
  // stability_index
  // delta_mz
  // mz_achieved
  // fx_demand
  // fx_achieved
  // saturated
  // failed
  // equality_relaxed
  // fallback
  // solver_status
  if (!rosidl_runtime_c__String__init(&msg->solver_status)) {
    arc_tvc_msgs__msg__WheelCommand__fini(msg);
    return false;
  }
  return true;
}

void
arc_tvc_msgs__msg__WheelCommand__fini(arc_tvc_msgs__msg__WheelCommand * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // torque
  // fx
  // mode
  // stability_index
  // delta_mz
  // mz_achieved
  // fx_demand
  // fx_achieved
  // saturated
  // failed
  // equality_relaxed
  // fallback
  // solver_status
  rosidl_runtime_c__String__fini(&msg->solver_status);
}

bool
arc_tvc_msgs__msg__WheelCommand__are_equal(const arc_tvc_msgs__msg__WheelCommand * lhs, const arc_tvc_msgs__msg__WheelCommand * rhs)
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
  // torque
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->torque[i] != rhs->torque[i]) {
      return false;
    }
  }
  // fx
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->fx[i] != rhs->fx[i]) {
      return false;
    }
  }
  // mode
  if (lhs->mode != rhs->mode) {
    return false;
  }
  // stability_index
  if (lhs->stability_index != rhs->stability_index) {
    return false;
  }
  // delta_mz
  if (lhs->delta_mz != rhs->delta_mz) {
    return false;
  }
  // mz_achieved
  if (lhs->mz_achieved != rhs->mz_achieved) {
    return false;
  }
  // fx_demand
  if (lhs->fx_demand != rhs->fx_demand) {
    return false;
  }
  // fx_achieved
  if (lhs->fx_achieved != rhs->fx_achieved) {
    return false;
  }
  // saturated
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->saturated[i] != rhs->saturated[i]) {
      return false;
    }
  }
  // failed
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->failed[i] != rhs->failed[i]) {
      return false;
    }
  }
  // equality_relaxed
  if (lhs->equality_relaxed != rhs->equality_relaxed) {
    return false;
  }
  // fallback
  if (lhs->fallback != rhs->fallback) {
    return false;
  }
  // solver_status
  if (!rosidl_runtime_c__String__are_equal(
      &(lhs->solver_status), &(rhs->solver_status)))
  {
    return false;
  }
  return true;
}

bool
arc_tvc_msgs__msg__WheelCommand__copy(
  const arc_tvc_msgs__msg__WheelCommand * input,
  arc_tvc_msgs__msg__WheelCommand * output)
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
  // torque
  for (size_t i = 0; i < 4; ++i) {
    output->torque[i] = input->torque[i];
  }
  // fx
  for (size_t i = 0; i < 4; ++i) {
    output->fx[i] = input->fx[i];
  }
  // mode
  output->mode = input->mode;
  // stability_index
  output->stability_index = input->stability_index;
  // delta_mz
  output->delta_mz = input->delta_mz;
  // mz_achieved
  output->mz_achieved = input->mz_achieved;
  // fx_demand
  output->fx_demand = input->fx_demand;
  // fx_achieved
  output->fx_achieved = input->fx_achieved;
  // saturated
  for (size_t i = 0; i < 4; ++i) {
    output->saturated[i] = input->saturated[i];
  }
  // failed
  for (size_t i = 0; i < 4; ++i) {
    output->failed[i] = input->failed[i];
  }
  // equality_relaxed
  output->equality_relaxed = input->equality_relaxed;
  // fallback
  output->fallback = input->fallback;
  // solver_status
  if (!rosidl_runtime_c__String__copy(
      &(input->solver_status), &(output->solver_status)))
  {
    return false;
  }
  return true;
}

arc_tvc_msgs__msg__WheelCommand *
arc_tvc_msgs__msg__WheelCommand__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__WheelCommand * msg = (arc_tvc_msgs__msg__WheelCommand *)allocator.allocate(sizeof(arc_tvc_msgs__msg__WheelCommand), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__WheelCommand));
  bool success = arc_tvc_msgs__msg__WheelCommand__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__WheelCommand__destroy(arc_tvc_msgs__msg__WheelCommand * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__WheelCommand__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__WheelCommand__Sequence__init(arc_tvc_msgs__msg__WheelCommand__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__WheelCommand * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__WheelCommand *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__WheelCommand), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__WheelCommand__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__WheelCommand__fini(&data[i - 1]);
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
arc_tvc_msgs__msg__WheelCommand__Sequence__fini(arc_tvc_msgs__msg__WheelCommand__Sequence * array)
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
      arc_tvc_msgs__msg__WheelCommand__fini(&array->data[i]);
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

arc_tvc_msgs__msg__WheelCommand__Sequence *
arc_tvc_msgs__msg__WheelCommand__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__WheelCommand__Sequence * array = (arc_tvc_msgs__msg__WheelCommand__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__WheelCommand__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__WheelCommand__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__WheelCommand__Sequence__destroy(arc_tvc_msgs__msg__WheelCommand__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__WheelCommand__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__WheelCommand__Sequence__are_equal(const arc_tvc_msgs__msg__WheelCommand__Sequence * lhs, const arc_tvc_msgs__msg__WheelCommand__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__WheelCommand__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__WheelCommand__Sequence__copy(
  const arc_tvc_msgs__msg__WheelCommand__Sequence * input,
  arc_tvc_msgs__msg__WheelCommand__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__WheelCommand);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__WheelCommand * data =
      (arc_tvc_msgs__msg__WheelCommand *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__WheelCommand__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__WheelCommand__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__WheelCommand__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
