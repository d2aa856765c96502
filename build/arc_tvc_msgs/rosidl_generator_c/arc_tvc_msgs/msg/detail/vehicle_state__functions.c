// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/vehicle_state__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"

bool
arc_tvc_msgs__msg__VehicleState__init(arc_tvc_msgs__msg__VehicleState * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__VehicleState__fini(msg);
    return false;
  }
  // x
  // y
  // psi
  // vx
  // vy
  // r
  // beta
  // ax
  // ay
  // omega
  // delta_f
  // gamma_r
  // mu_estimate
  return true;
}

void
arc_tvc_msgs__msg__VehicleState__fini(arc_tvc_msgs__msg__VehicleState * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // x
  // y
  // psi
  // vx
  // vy
  // r
  // beta
  // ax
  // ay
  // omega
  // delta_f
  // gamma_r
  // mu_estimate
}

bool
arc_tvc_msgs__msg__VehicleState__are_equal(const arc_tvc_msgs__msg__VehicleState * lhs, const arc_tvc_msgs__msg__VehicleState * rhs)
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
  // x
  if (lhs->x != rhs->x) {
    return false;
  }
  // y
  if (lhs->y != rhs->y) {
    return false;
  }
  // psi
  if (lhs->psi != rhs->psi) {
    return false;
  }
  // vx
  if (lhs->vx != rhs->vx) {
    return false;
  }
  // vy
  if (lhs->vy != rhs->vy) {
    return false;
  }
  // r
  if (lhs->r != rhs->r) {
    return false;
  }
  // beta
  if (lhs->beta != rhs->beta) {
    return false;
  }
  // ax
  if (lhs->ax != rhs->ax) {
    return false;
  }
  // ay
  if (lhs->ay != rhs->ay) {
    return false;
  }
  // omega
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->omega[i] != rhs->omega[i]) {
      return false;
    }
  }
  // delta_f
  if (lhs->delta_f != rhs->delta_f) {
    return false;
  }
  // gamma_r
  if (lhs->gamma_r != rhs->gamma_r) {
    return false;
  }
  // mu_estimate
  if (lhs->mu_estimate != rhs->mu_estimate) {
    return false;
  }
  return true;
}

bool
arc_tvc_msgs__msg__VehicleState__copy(
  const arc_tvc_msgs__msg__VehicleState * input,
  arc_tvc_msgs__msg__VehicleState * output)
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
  // x
  output->x = input->x;
  // y
  output->y = input->y;
  // psi
  output->psi = input->psi;
  // vx
  output->vx = input->vx;
  // vy
  output->vy = input->vy;
  // r
  output->r = input->r;
  // beta
  output->beta = input->beta;
  // ax
  output->ax = input->ax;
  // ay
  output->ay = input->ay;
  // omega
  for (size_t i = 0; i < 4; ++i) {
    output->omega[i] = input->omega[i];
  }
  // delta_f
  output->delta_f = input->delta_f;
  // gamma_r
  output->gamma_r = input->gamma_r;
  // mu_estimate
  output->mu_estimate = input->mu_estimate;
  return true;
}

arc_tvc_msgs__msg__VehicleState *
arc_tvc_msgs__msg__VehicleState__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__VehicleState * msg = (arc_tvc_msgs__msg__VehicleState *)allocator.allocate(sizeof(arc_tvc_msgs__msg__VehicleState), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__VehicleState));
  bool success = arc_tvc_msgs__msg__VehicleState__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__VehicleState__destroy(arc_tvc_msgs__msg__VehicleState * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__VehicleState__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__VehicleState__Sequence__init(arc_tvc_msgs__msg__VehicleState__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__VehicleState * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__VehicleState *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__VehicleState), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__VehicleState__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__VehicleState__fini(&data[i - 1]);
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
arc_tvc_msgs__msg__VehicleState__Sequence__fini(arc_tvc_msgs__msg__VehicleState__Sequence * array)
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
      arc_tvc_msgs__msg__VehicleState__fini(&array->data[i]);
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

arc_tvc_msgs__msg__VehicleState__Sequence *
arc_tvc_msgs__msg__VehicleState__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__VehicleState__Sequence * array = (arc_tvc_msgs__msg__VehicleState__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__VehicleState__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__VehicleState__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__VehicleState__Sequence__destroy(arc_tvc_msgs__msg__VehicleState__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__VehicleState__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__VehicleState__Sequence__are_equal(const arc_tvc_msgs__msg__VehicleState__Sequence * lhs, const arc_tvc_msgs__msg__VehicleState__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__VehicleState__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__VehicleState__Sequence__copy(
  const arc_tvc_msgs__msg__VehicleState__Sequence * input,
  arc_tvc_msgs__msg__VehicleState__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__VehicleState);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__VehicleState * data =
      (arc_tvc_msgs__msg__VehicleState *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__VehicleState__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__VehicleState__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__VehicleState__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
