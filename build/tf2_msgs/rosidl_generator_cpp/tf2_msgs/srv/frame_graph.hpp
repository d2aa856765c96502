// generated from rosidl_generator_cpp/resource/idl.hpp.em
// generated code does not contain a copyright notice

#ifndef TF2_MSGS__SRV__FRAME_GRAPH_HPP_
#define TF2_MSGS__SRV__FRAME_GRAPH_HPP_

#include "tf2_msgs/srv/detail/frame_graph__struct.hpp"
#include "tf2_msgs/srv/detail/frame_graph__builder.hpp"
#include "tf2_msgs/srv/detail/frame_graph__traits.hpp"
#include "tf2_msgs/srv/detail/frame_graph__type_support.hpp"

#endif  // TF2_MSGS__SRV__FRAME_GRAPH_HPP_
