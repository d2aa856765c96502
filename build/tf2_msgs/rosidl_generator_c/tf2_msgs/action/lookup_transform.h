// generated from rosidl_generator_c/resource/idl.h.em
// with input from tf2_msgs:action/LookupTransform.idl
// generated code does not contain a copyright notice

#ifndef TF2_MSGS__ACTION__LOOKUP_TRANSFORM_H_
#define TF2_MSGS__ACTION__LOOKUP_TRANSFORM_H_

#include "tf2_msgs/action/detail/lookup_transform__struct.h"
#include "tf2_msgs/action/detail/lookup_transform__functions.h"
#include "tf2_msgs/action/detail/lookup_transform__type_support.h"

#endif  // TF2_MSGS__ACTION__LOOKUP_TRANSFORM_H_
