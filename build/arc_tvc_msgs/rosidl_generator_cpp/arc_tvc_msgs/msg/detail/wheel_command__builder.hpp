// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/wheel_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/wheel_command__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_WheelCommand_solver_status
{
public:
  explicit Init_WheelCommand_solver_status(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::WheelCommand solver_status(::arc_tvc_msgs::msg::WheelCommand::_solver_status_type arg)
  {
    msg_.solver_status = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_fallback
{
public:
  explicit Init_WheelCommand_fallback(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_solver_status fallback(::arc_tvc_msgs::msg::WheelCommand::_fallback_type arg)
  {
    msg_.fallback = std::move(arg);
    return Init_WheelCommand_solver_status(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_equality_relaxed
{
public:
  explicit Init_WheelCommand_equality_relaxed(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_fallback equality_relaxed(::arc_tvc_msgs::msg::WheelCommand::_equality_relaxed_type arg)
  {
    msg_.equality_relaxed = std::move(arg);
    return Init_WheelCommand_fallback(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_failed
{
public:
  explicit Init_WheelCommand_failed(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_equality_relaxed failed(::arc_tvc_msgs::msg::WheelCommand::_failed_type arg)
  {
    msg_.failed = std::move(arg);
    return Init_WheelCommand_equality_relaxed(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_saturated
{
public:
  explicit Init_WheelCommand_saturated(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_failed saturated(::arc_tvc_msgs::msg::WheelCommand::_saturated_type arg)
  {
    msg_.saturated = std::move(arg);
    return Init_WheelCommand_failed(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_fx_achieved
{
public:
  explicit Init_WheelCommand_fx_achieved(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_saturated fx_achieved(::arc_tvc_msgs::msg::WheelCommand::_fx_achieved_type arg)
  {
    msg_.fx_achieved = std::move(arg);
    return Init_WheelCommand_saturated(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_fx_demand
{
public:
  explicit Init_WheelCommand_fx_demand(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_fx_achieved fx_demand(::arc_tvc_msgs::msg::WheelCommand::_fx_demand_type arg)
  {
    msg_.fx_demand = std::move(arg);
    return Init_WheelCommand_fx_achieved(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_mz_achieved
{
public:
  explicit Init_WheelCommand_mz_achieved(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_fx_demand mz_achieved(::arc_tvc_msgs::msg::WheelCommand::_mz_achieved_type arg)
  {
    msg_.mz_achieved = std::move(arg);
    return Init_WheelCommand_fx_demand(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_delta_mz
{
public:
  explicit Init_WheelCommand_delta_mz(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_mz_achieved delta_mz(::arc_tvc_msgs::msg::WheelCommand::_delta_mz_type arg)
  {
    msg_.delta_mz = std::move(arg);
    return Init_WheelCommand_mz_achieved(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_stability_index
{
public:
  explicit Init_WheelCommand_stability_index(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_delta_mz stability_index(::arc_tvc_msgs::msg::WheelCommand::_stability_index_type arg)
  {
    msg_.stability_index = std::move(arg);
    return Init_WheelCommand_delta_mz(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_mode
{
public:
  explicit Init_WheelCommand_mode(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_stability_index mode(::arc_tvc_msgs::msg::WheelCommand::_mode_type arg)
  {
    msg_.mode = std::move(arg);
    return Init_WheelCommand_stability_index(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_fx
{
public:
  explicit Init_WheelCommand_fx(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_mode fx(::arc_tvc_msgs::msg::WheelCommand::_fx_type arg)
  {
    msg_.fx = std::move(arg);
    return Init_WheelCommand_mode(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_torque
{
public:
  explicit Init_WheelCommand_torque(::arc_tvc_msgs::msg::WheelCommand & msg)
  : msg_(msg)
  {}
  Init_WheelCommand_fx torque(::arc_tvc_msgs::msg::WheelCommand::_torque_type arg)
  {
    msg_.torque = std::move(arg);
    return Init_WheelCommand_fx(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

class Init_WheelCommand_header
{
public:
  Init_WheelCommand_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_WheelCommand_torque header(::arc_tvc_msgs::msg::WheelCommand::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_WheelCommand_torque(msg_);
  }

private:
  ::arc_tvc_msgs::msg::WheelCommand msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::WheelCommand>()
{
  return arc_tvc_msgs::msg::builder::Init_WheelCommand_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__BUILDER_HPP_
