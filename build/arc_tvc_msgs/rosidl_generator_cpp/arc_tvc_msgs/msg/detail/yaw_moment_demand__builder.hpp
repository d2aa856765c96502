// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/yaw_moment_demand.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_YawMomentDemand_fx_demand
{
public:
  explicit Init_YawMomentDemand_fx_demand(::arc_tvc_msgs::msg::YawMomentDemand & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::YawMomentDemand fx_demand(::arc_tvc_msgs::msg::YawMomentDemand::_fx_demand_type arg)
  {
    msg_.fx_demand = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::YawMomentDemand msg_;
};

class Init_YawMomentDemand_delta_mz
{
public:
  explicit Init_YawMomentDemand_delta_mz(::arc_tvc_msgs::msg::YawMomentDemand & msg)
  : msg_(msg)
  {}
  Init_YawMomentDemand_fx_demand delta_mz(::arc_tvc_msgs::msg::YawMomentDemand::_delta_mz_type arg)
  {
    msg_.delta_mz = std::move(arg);
    return Init_YawMomentDemand_fx_demand(msg_);
  }

private:
  ::arc_tvc_msgs::msg::YawMomentDemand msg_;
};

class Init_YawMomentDemand_header
{
public:
  Init_YawMomentDemand_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_YawMomentDemand_delta_mz header(::arc_tvc_msgs::msg::YawMomentDemand::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_YawMomentDemand_delta_mz(msg_);
  }

private:
  ::arc_tvc_msgs::msg::YawMomentDemand msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::YawMomentDemand>()
{
  return arc_tvc_msgs::msg::builder::Init_YawMomentDemand_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__BUILDER_HPP_
