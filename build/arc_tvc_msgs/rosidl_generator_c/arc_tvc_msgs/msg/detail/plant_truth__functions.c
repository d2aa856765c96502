// generated from rosidl_generator_c/resource/idl__functions.c.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice
#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"

#include <assert.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rcutils/allocator.h"


// Include directives for member types
// Member `header`
#include "std_msgs/msg/detail/header__functions.h"

bool
arc_tvc_msgs__msg__PlantTruth__init(arc_tvc_msgs__msg__PlantTruth * msg)
{
  if (!msg) {
    return false;
  }
  // header
  if (!std_msgs__msg__Header__init(&msg->header)) {
    arc_tvc_msgs__msg__PlantTruth__fini(msg);
    return false;
  }
  // fx
  // fy
  // fz
  // slip_angle
  // slip_ratio
  // camber
  // roll
  // roll_rate
  // motor_torque
  // motor_torque_limit
  // delta_cmd
  // gamma_cmd
  // torque_cmd
  return true;
}

void
arc_tvc_msgs__msg__PlantTruth__fini(arc_tvc_msgs__msg__PlantTruth * msg)
{
  if (!msg) {
    return;
  }
  // header
  std_msgs__msg__Header__fini(&msg->header);
  // fx
  // fy
  // fz
  // slip_angle
  // slip_ratio
  // camber
  // roll
  // roll_rate
  // motor_torque
  // motor_torque_limit
  // delta_cmd
  // gamma_cmd
  // torque_cmd
}

bool
arc_tvc_msgs__msg__PlantTruth__are_equal(const arc_tvc_msgs__msg__PlantTruth * lhs, const arc_tvc_msgs__msg__PlantTruth * rhs)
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
  // fx
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->fx[i] != rhs->fx[i]) {
      return false;
    }
  }
  // fy
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->fy[i] != rhs->fy[i]) {
      return false;
    }
  }
  // fz
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->fz[i] != rhs->fz[i]) {
      return false;
    }
  }
  // slip_angle
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->slip_angle[i] != rhs->slip_angle[i]) {
      return false;
    }
  }
  // slip_ratio
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->slip_ratio[i] != rhs->slip_ratio[i]) {
      return false;
    }
  }
  // camber
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->camber[i] != rhs->camber[i]) {
      return false;
    }
  }
  // roll
  if (lhs->roll != rhs->roll) {
    return false;
  }
  // roll_rate
  if (lhs->roll_rate != rhs->roll_rate) {
    return false;
  }
  // motor_torque
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->motor_torque[i] != rhs->motor_torque[i]) {
      return false;
    }
  }
  // motor_torque_limit
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->motor_torque_limit[i] != rhs->motor_torque_limit[i]) {
      return false;
    }
  }
  // delta_cmd
  if (lhs->delta_cmd != rhs->delta_cmd) {
    return false;
  }
  // gamma_cmd
  if (lhs->gamma_cmd != rhs->gamma_cmd) {
    return false;
  }
  // torque_cmd
  for (size_t i = 0; i < 4; ++i) {
    if (lhs->torque_cmd[i] != rhs->torque_cmd[i]) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__PlantTruth__copy(
  const arc_tvc_msgs__msg__PlantTruth * input,
  arc_tvc_msgs__msg__PlantTruth * output)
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
  // fx
  for (size_t i = 0; i < 4; ++i) {
    output->fx[i] = input->fx[i];
  }
  // fy
  for (size_t i = 0; i < 4; ++i) {
    output->fy[i] = input->fy[i];
  }
  // fz
  for (size_t i = 0; i < 4; ++i) {
    output->fz[i] = input->fz[i];
  }
  // slip_angle
  for (size_t i = 0; i < 4; ++i) {
    output->slip_angle[i] = input->slip_angle[i];
  }
  // slip_ratio
  for (size_t i = 0; i < 4; ++i) {
    output->slip_ratio[i] = input->slip_ratio[i];
  }
  // camber
  for (size_t i = 0; i < 4; ++i) {
    output->camber[i] = input->camber[i];
  }
  // roll
  output->roll = input->roll;
  // roll_rate
  output->roll_rate = input->roll_rate;
  // motor_torque
  for (size_t i = 0; i < 4; ++i) {
    output->motor_torque[i] = input->motor_torque[i];
  }
  // motor_torque_limit
  for (size_t i = 0; i < 4; ++i) {
    output->motor_torque_limit[i] = input->motor_torque_limit[i];
  }
  // delta_cmd
  output->delta_cmd = input->delta_cmd;
  // gamma_cmd
  output->gamma_cmd = input->gamma_cmd;
  // torque_cmd
  for (size_t i = 0; i < 4; ++i) {
    output->torque_cmd[i] = input->torque_cmd[i];
  }
  return true;
}

arc_tvc_msgs__msg__PlantTruth *
arc_tvc_msgs__msg__PlantTruth__create(void)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__PlantTruth * msg = (arc_tvc_msgs__msg__PlantTruth *)allocator.allocate(sizeof(arc_tvc_msgs__msg__PlantTruth), allocator.state);
  if (!msg) {
    return NULL;
  }
  memset(msg, 0, sizeof(arc_tvc_msgs__msg__PlantTruth));
  bool success = arc_tvc_msgs__msg__PlantTruth__init(msg);
  if (!success) {
    allocator.deallocate(msg, allocator.state);
    return NULL;
  }
  return msg;
}

void
arc_tvc_msgs__msg__PlantTruth__destroy(arc_tvc_msgs__msg__PlantTruth * msg)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (msg) {
    arc_tvc_msgs__msg__PlantTruth__fini(msg);
  }
  allocator.deallocate(msg, allocator.state);
}


bool
arc_tvc_msgs__msg__PlantTruth__Sequence__init(arc_tvc_msgs__msg__PlantTruth__Sequence * array, size_t size)
{
  if (!array) {
    return false;
  }
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__PlantTruth * data = NULL;

  if (size) {
    data = (arc_tvc_msgs__msg__PlantTruth *)allocator.zero_allocate(size, sizeof(arc_tvc_msgs__msg__PlantTruth), allocator.state);
    if (!data) {
      return false;
    }
    // initialize all array elements
    size_t i;
    for (i = 0; i < size; ++i) {
      bool success = arc_tvc_msgs__msg__PlantTruth__init(&data[i]);
      if (!success) {
        break;
      }
    }
    if (i < size) {
      // if initialization failed finalize the already initialized array elements
      for (; i > 0; --i) {
        arc_tvc_msgs__msg__PlantTruth__fini(&data[i - 1]);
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
arc_tvc_msgs__msg__PlantTruth__Sequence__fini(arc_tvc_msgs__msg__PlantTruth__Sequence * array)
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
      arc_tvc_msgs__msg__PlantTruth__fini(&array->data[i]);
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

arc_tvc_msgs__msg__PlantTruth__Sequence *
arc_tvc_msgs__msg__PlantTruth__Sequence__create(size_t size)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  arc_tvc_msgs__msg__PlantTruth__Sequence * array = (arc_tvc_msgs__msg__PlantTruth__Sequence *)allocator.allocate(sizeof(arc_tvc_msgs__msg__PlantTruth__Sequence), allocator.state);
  if (!array) {
    return NULL;
  }
  bool success = arc_tvc_msgs__msg__PlantTruth__Sequence__init(array, size);
  if (!success) {
    allocator.deallocate(array, allocator.state);
    return NULL;
  }
  return array;
}

void
arc_tvc_msgs__msg__PlantTruth__Sequence__destroy(arc_tvc_msgs__msg__PlantTruth__Sequence * array)
{
  rcutils_allocator_t allocator = rcutils_get_default_allocator();
  if (array) {
    arc_tvc_msgs__msg__PlantTruth__Sequence__fini(array);
  }
  allocator.deallocate(array, allocator.state);
}

bool
arc_tvc_msgs__msg__PlantTruth__Sequence__are_equal(const arc_tvc_msgs__msg__PlantTruth__Sequence * lhs, const arc_tvc_msgs__msg__PlantTruth__Sequence * rhs)
{
  if (!lhs || !rhs) {
    return false;
  }
  if (lhs->size != rhs->size) {
    return false;
  }
  for (size_t i = 0; i < lhs->size; ++i) {
    if (!arc_tvc_msgs__msg__PlantTruth__are_equal(&(lhs->data[i]), &(rhs->data[i]))) {
      return false;
    }
  }
  return true;
}

bool
arc_tvc_msgs__msg__PlantTruth__Sequence__copy(
  const arc_tvc_msgs__msg__PlantTruth__Sequence * input,
  arc_tvc_msgs__msg__PlantTruth__Sequence * output)
{
  if (!input || !output) {
    return false;
  }
  if (output->capacity < input->size) {
    const size_t allocation_size =
      input->size * sizeof(arc_tvc_msgs__msg__PlantTruth);
    rcutils_allocator_t allocator = rcutils_get_default_allocator();
    arc_tvc_msgs__msg__PlantTruth * data =
      (arc_tvc_msgs__msg__PlantTruth *)allocator.reallocate(
      output->data, allocation_size, allocator.state);
    if (!data) {
      return false;
    }
    // If reallocation succeeded, memory may or may not have been moved
    // to fulfill the allocation request, invalidating output->data.
    output->data = data;
    for (size_t i = output->capacity; i < input->size; ++i) {
      if (!arc_tvc_msgs__msg__PlantTruth__init(&output->data[i])) {
        // If initialization of any new item fails, roll back
        // all previously initialized items. Existing items
        // in output are to be left unmodified.
        for (; i-- > output->capacity; ) {
          arc_tvc_msgs__msg__PlantTruth__fini(&output->data[i]);
        }
        return false;
      }
    }
    output->capacity = input->size;
  }
  output->size = input->size;
  for (size_t i = 0; i < input->size; ++i) {
    if (!arc_tvc_msgs__msg__PlantTruth__copy(
        &(input->data[i]), &(output->data[i])))
    {
      return false;
    }
  }
  return true;
}
