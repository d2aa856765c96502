// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/CamberCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/camber_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/camber_command__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_CamberCommand_gamma_r
{
public:
  explicit Init_CamberCommand_gamma_r(::arc_tvc_msgs::msg::CamberCommand & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::CamberCommand gamma_r(::arc_tvc_msgs::msg::CamberCommand::_gamma_r_type arg)
  {
    msg_.gamma_r = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::CamberCommand msg_;
};

class Init_CamberCommand_header
{
public:
  Init_CamberCommand_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_CamberCommand_gamma_r header(::arc_tvc_msgs::msg::CamberCommand::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_CamberCommand_gamma_r(msg_);
  }

private:
  ::arc_tvc_msgs::msg::CamberCommand msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::CamberCommand>()
{
  return arc_tvc_msgs::msg::builder::Init_CamberCommand_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__BUILDER_HPP_
