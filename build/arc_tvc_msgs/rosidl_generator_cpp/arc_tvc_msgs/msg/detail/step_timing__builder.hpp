// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/StepTiming.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/step_timing.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/step_timing__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_StepTiming_deadline_met
{
public:
  explicit Init_StepTiming_deadline_met(::arc_tvc_msgs::msg::StepTiming & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::StepTiming deadline_met(::arc_tvc_msgs::msg::StepTiming::_deadline_met_type arg)
  {
    msg_.deadline_met = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

class Init_StepTiming_period
{
public:
  explicit Init_StepTiming_period(::arc_tvc_msgs::msg::StepTiming & msg)
  : msg_(msg)
  {}
  Init_StepTiming_deadline_met period(::arc_tvc_msgs::msg::StepTiming::_period_type arg)
  {
    msg_.period = std::move(arg);
    return Init_StepTiming_deadline_met(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

class Init_StepTiming_compute_time
{
public:
  explicit Init_StepTiming_compute_time(::arc_tvc_msgs::msg::StepTiming & msg)
  : msg_(msg)
  {}
  Init_StepTiming_period compute_time(::arc_tvc_msgs::msg::StepTiming::_compute_time_type arg)
  {
    msg_.compute_time = std::move(arg);
    return Init_StepTiming_period(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

class Init_StepTiming_step
{
public:
  explicit Init_StepTiming_step(::arc_tvc_msgs::msg::StepTiming & msg)
  : msg_(msg)
  {}
  Init_StepTiming_compute_time step(::arc_tvc_msgs::msg::StepTiming::_step_type arg)
  {
    msg_.step = std::move(arg);
    return Init_StepTiming_compute_time(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

class Init_StepTiming_node
{
public:
  explicit Init_StepTiming_node(::arc_tvc_msgs::msg::StepTiming & msg)
  : msg_(msg)
  {}
  Init_StepTiming_step node(::arc_tvc_msgs::msg::StepTiming::_node_type arg)
  {
    msg_.node = std::move(arg);
    return Init_StepTiming_step(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

class Init_StepTiming_header
{
public:
  Init_StepTiming_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_StepTiming_node header(::arc_tvc_msgs::msg::StepTiming::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_StepTiming_node(msg_);
  }

private:
  ::arc_tvc_msgs::msg::StepTiming msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::StepTiming>()
{
  return arc_tvc_msgs::msg::builder::Init_StepTiming_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__BUILDER_HPP_
