// generated from rosidl_generator_c/resource/idl.h.em
// with input from tf2_msgs:srv/FrameGraph.idl
// generated code does not contain a copyright notice

#ifndef TF2_MSGS__SRV__FRAME_GRAPH_H_
#define TF2_MSGS__SRV__FRAME_GRAPH_H_

#include "tf2_msgs/srv/detail/frame_graph__struct.h"
#include "tf2_msgs/srv/detail/frame_graph__functions.h"
#include "tf2_msgs/srv/detail/frame_graph__type_support.h"

#endif  // TF2_MSGS__SRV__FRAME_GRAPH_H_
