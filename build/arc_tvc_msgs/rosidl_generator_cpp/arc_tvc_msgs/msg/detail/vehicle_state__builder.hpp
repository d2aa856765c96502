// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/VehicleState.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/vehicle_state.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/vehicle_state__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_VehicleState_mu_estimate
{
public:
  explicit Init_VehicleState_mu_estimate(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::VehicleState mu_estimate(::arc_tvc_msgs::msg::VehicleState::_mu_estimate_type arg)
  {
    msg_.mu_estimate = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_gamma_r
{
public:
  explicit Init_VehicleState_gamma_r(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_mu_estimate gamma_r(::arc_tvc_msgs::msg::VehicleState::_gamma_r_type arg)
  {
    msg_.gamma_r = std::move(arg);
    return Init_VehicleState_mu_estimate(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_delta_f
{
public:
  explicit Init_VehicleState_delta_f(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_gamma_r delta_f(::arc_tvc_msgs::msg::VehicleState::_delta_f_type arg)
  {
    msg_.delta_f = std::move(arg);
    return Init_VehicleState_gamma_r(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_omega
{
public:
  explicit Init_VehicleState_omega(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_delta_f omega(::arc_tvc_msgs::msg::VehicleState::_omega_type arg)
  {
    msg_.omega = std::move(arg);
    return Init_VehicleState_delta_f(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_ay
{
public:
  explicit Init_VehicleState_ay(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_omega ay(::arc_tvc_msgs::msg::VehicleState::_ay_type arg)
  {
    msg_.ay = std::move(arg);
    return Init_VehicleState_omega(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_ax
{
public:
  explicit Init_VehicleState_ax(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_ay ax(::arc_tvc_msgs::msg::VehicleState::_ax_type arg)
  {
    msg_.ax = std::move(arg);
    return Init_VehicleState_ay(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_beta
{
public:
  explicit Init_VehicleState_beta(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_ax beta(::arc_tvc_msgs::msg::VehicleState::_beta_type arg)
  {
    msg_.beta = std::move(arg);
    return Init_VehicleState_ax(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_r
{
public:
  explicit Init_VehicleState_r(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_beta r(::arc_tvc_msgs::msg::VehicleState::_r_type arg)
  {
    msg_.r = std::move(arg);
    return Init_VehicleState_beta(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_vy
{
public:
  explicit Init_VehicleState_vy(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_r vy(::arc_tvc_msgs::msg::VehicleState::_vy_type arg)
  {
    msg_.vy = std::move(arg);
    return Init_VehicleState_r(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_vx
{
public:
  explicit Init_VehicleState_vx(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_vy vx(::arc_tvc_msgs::msg::VehicleState::_vx_type arg)
  {
    msg_.vx = std::move(arg);
    return Init_VehicleState_vy(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_psi
{
public:
  explicit Init_VehicleState_psi(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_vx psi(::arc_tvc_msgs::msg::VehicleState::_psi_type arg)
  {
    msg_.psi = std::move(arg);
    return Init_VehicleState_vx(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_y
{
public:
  explicit Init_VehicleState_y(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_psi y(::arc_tvc_msgs::msg::VehicleState::_y_type arg)
  {
    msg_.y = std::move(arg);
    return Init_VehicleState_psi(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_x
{
public:
  explicit Init_VehicleState_x(::arc_tvc_msgs::msg::VehicleState & msg)
  : msg_(msg)
  {}
  Init_VehicleState_y x(::arc_tvc_msgs::msg::VehicleState::_x_type arg)
  {
    msg_.x = std::move(arg);
    return Init_VehicleState_y(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

class Init_VehicleState_header
{
public:
  Init_VehicleState_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_VehicleState_x header(::arc_tvc_msgs::msg::VehicleState::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_VehicleState_x(msg_);
  }

private:
  ::arc_tvc_msgs::msg::VehicleState msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::VehicleState>()
{
  return arc_tvc_msgs::msg::builder::Init_VehicleState_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__VEHICLE_STATE__BUILDER_HPP_
