// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/mpc_status__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"
// Member `config`
// Member `solver_status`
#include "rosidl_runtime_c/string_functions.h"
// Member `predicted_path`
#include "nav_msgs/msg/detail/path__functions.h"
// Member `predicted_beta`
// Member `predicted_r`
#include "rosidl_runtime_c/primitives_sequence_functions.h"

bool
arc_tvc_msgs__msg__MpcStatus__init(arc_tvc_msgs__msg__MpcStatus * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  // config
  if (!rosidl_runtime_c__String__init(&msg->config)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  // solver_status
  if (!rosidl_runtime_c__String__init(&msg->solver_status)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  // solved
  // fallback
  // iterations
  // solve_time
  // slack
  // beta_bound
  // e_y
  // e_psi
  // predicted_path
  if (!nav_msgs__msg__Path__init(&msg->predicted_path)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  // predicted_beta
  if (!rosidl_runtime_c__double__Sequence__init(&msg->predicted_beta, 0)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  // predicted_r
  if (!rosidl_runtime_c__double__Sequence__init(&msg->predicted_r, 0)) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
    return false;
  }
  return true;
}

void
arc_tvc_msgs__msg__MpcStatus__fini(arc_tvc_msgs__msg__MpcStatus * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // config
  rosidl_runtime_c__String__fini(&msg->config);
  // solver_status
  rosidl_runtime_c__String__fini(&msg->solver_status);
  // solved
  // fallback
  // iterations
  // solve_time
  // slack
  // beta_bound
  // e_y
  // e_psi
  // predicted_path
  nav_msgs__msg__Path__fini(&msg->predicted_path);
  // predicted_beta
  rosidl_runtime_c__double__Sequence__fini(&msg->predicted_beta);
  // predicted_r
  rosidl_runtime_c__double__Sequence__fini(&msg->predicted_r);
}

bool
arc_tvc_msgs__msg__MpcStatus__are_equal(const arc_tvc_msgs__msg__MpcStatus * lhs, const arc_tvc_msgs__msg__MpcStatus * rhs)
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
  // config
  if (!rosidl_runtime_c__String__are_equal(
      &(lhs->config), &(rhs->config)))
  {
    return false;
  }
  // solver_status
  if (!rosidl_runtime_c__String__are_equal(
      &(lhs->solver_status), &(rhs->solver_status)))
  {
    return false;
  }
  // solved
  if (lhs->solved != rhs->solved) {
    return false;
  }
  // fallback
  if (lhs->fallback != rhs->fallback) {
    return false;
  }
  // iterations
  if (lhs->iterations != rhs->iterations) {
    return false;
  }
  // solve_time
  if (lhs->solve_time != rhs->solve_time) {
    return false;
  }
  // slack
  if (lhs->slack != rhs->slack) {
    return false;
  }
  // beta_bound
  if (lhs->beta_bound != rhs->beta_bound) {
    return false;
  }
  // e_y
  if (lhs->e_y != rhs->e_y) {
    return false;
  }
  // e_psi
  if (lhs->e_psi != rhs->e_psi) {
    return false;
  }
  // predicted_path
  if (!nav_msgs__msg__Path__are_equal(
      &(lhs->predicted_path), &(rhs->predicted_path)))
  {
    return false;
  }
  // predicted_beta
  if (!rosidl_runtime_c__double__Sequence__are_equal(
      &(lhs->predicted_beta), &(rhs->predicted_beta)))
  {
    return false;
  }
  // predicted_r
  if (!rosidl_runtime_c__double__Sequence__are_equal(
      &(lhs->predicted_r), &(rhs->predicted_r)))
  {
    return false;
  }
  return true;
}

bool
arc_tvc_msgs__msg__MpcStatus__copy(
  const arc_tvc_msgs__msg__MpcStatus * input,
  arc_tvc_msgs__msg__MpcStatus * output)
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
  // config
  if (!rosidl_runtime_c__String__copy(
      &(input->config), &(output->config)))
  {
    return false;
  }
  // solver_status
  if (!rosidl_runtime_c__String__copy(
      &(input->solver_status), &(output->solver_status)))
  {
    return false;
  }
  // solved
  output->solved = input->solved;
  // fallback
  output->fallback = input->fallback;
  // iterations
  output->iterations = input->iterations;
  // solve_time
  output->solve_time = input->solve_time;
  // slack
  output->slack = input->slack;
  // beta_bound
  output->beta_bound = input->beta_bound;
  // e_y
  output->e_y = input->e_y;
  // e_psi
  output->e_psi = input->e_psi;
  // predicted_path
  if (!nav_msgs__msg__Path__copy(
      &(input->predicted_path), &(output->predicted_path)))
  {
    return false;
  }
  // predicted_beta
  if (!rosidl_runtime_c__double__Sequence__copy(
      &(input->predicted_beta), &(output->predicted_beta)))
  {
    return false;
  }
  // predicted_r
  if (!rosidl_runtime_c__double__Sequence__copy(
      &(input->predicted_r), &(output->predicted_r)))
  {
    return false;
  }
  return true;
}

arc_tvc_msgs__msg__MpcStatus *
arc_tvc_msgs__msg__MpcStatus__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__MpcStatus * msg = (arc_tvc_msgs__msg__MpcStatus *)allocator.allocate(sizeof(arc_tvc_msgs__msg__MpcStatus), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__MpcStatus));
  bool success = arc_tvc_msgs__msg__MpcStatus__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__MpcStatus__destroy(arc_tvc_msgs__msg__MpcStatus * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__MpcStatus__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__MpcStatus__Sequence__init(arc_tvc_msgs__msg__MpcStatus__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__MpcStatus * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__MpcStatus *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__MpcStatus), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__MpcStatus__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__MpcStatus__fini(&data[i - 1]);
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
arc_tvc_msgs__msg__MpcStatus__Sequence__fini(arc_tvc_msgs__msg__MpcStatus__Sequence * array)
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
      arc_tvc_msgs__msg__MpcStatus__fini(&array->data[i]);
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

arc_tvc_msgs__msg__MpcStatus__Sequence *
arc_tvc_msgs__msg__MpcStatus__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__MpcStatus__Sequence * array = (arc_tvc_msgs__msg__MpcStatus__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__MpcStatus__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__MpcStatus__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__MpcStatus__Sequence__destroy(arc_tvc_msgs__msg__MpcStatus__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__MpcStatus__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__MpcStatus__Sequence__are_equal(const arc_tvc_msgs__msg__MpcStatus__Sequence * lhs, const arc_tvc_msgs__msg__MpcStatus__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__MpcStatus__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__MpcStatus__Sequence__copy(
  const arc_tvc_msgs__msg__MpcStatus__Sequence * input,
  arc_tvc_msgs__msg__MpcStatus__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__MpcStatus);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__MpcStatus * data =
      (arc_tvc_msgs__msg__MpcStatus *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__MpcStatus__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__MpcStatus__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__MpcStatus__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
