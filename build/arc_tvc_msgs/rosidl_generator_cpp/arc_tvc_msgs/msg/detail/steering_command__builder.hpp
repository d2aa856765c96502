// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/steering_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/steering_command__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_SteeringCommand_delta_f
{
public:
  explicit Init_SteeringCommand_delta_f(::arc_tvc_msgs::msg::SteeringCommand & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::SteeringCommand delta_f(::arc_tvc_msgs::msg::SteeringCommand::_delta_f_type arg)
  {
    msg_.delta_f = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::SteeringCommand msg_;
};

class Init_SteeringCommand_header
{
public:
  Init_SteeringCommand_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_SteeringCommand_delta_f header(::arc_tvc_msgs::msg::SteeringCommand::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_SteeringCommand_delta_f(msg_);
  }

private:
  ::arc_tvc_msgs::msg::SteeringCommand msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::SteeringCommand>()
{
  return arc_tvc_msgs::msg::builder::Init_SteeringCommand_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__BUILDER_HPP_
