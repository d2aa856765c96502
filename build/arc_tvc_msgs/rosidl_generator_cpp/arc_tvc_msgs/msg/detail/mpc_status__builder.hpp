// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/mpc_status.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/mpc_status__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_MpcStatus_predicted_r
{
public:
  explicit Init_MpcStatus_predicted_r(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::MpcStatus predicted_r(::arc_tvc_msgs::msg::MpcStatus::_predicted_r_type arg)
  {
    msg_.predicted_r = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_predicted_beta
{
public:
  explicit Init_MpcStatus_predicted_beta(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_predicted_r predicted_beta(::arc_tvc_msgs::msg::MpcStatus::_predicted_beta_type arg)
  {
    msg_.predicted_beta = std::move(arg);
    return Init_MpcStatus_predicted_r(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_predicted_path
{
public:
  explicit Init_MpcStatus_predicted_path(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_predicted_beta predicted_path(::arc_tvc_msgs::msg::MpcStatus::_predicted_path_type arg)
  {
    msg_.predicted_path = std::move(arg);
    return Init_MpcStatus_predicted_beta(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_e_psi
{
public:
  explicit Init_MpcStatus_e_psi(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_predicted_path e_psi(::arc_tvc_msgs::msg::MpcStatus::_e_psi_type arg)
  {
    msg_.e_psi = std::move(arg);
    return Init_MpcStatus_predicted_path(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_e_y
{
public:
  explicit Init_MpcStatus_e_y(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_e_psi e_y(::arc_tvc_msgs::msg::MpcStatus::_e_y_type arg)
  {
    msg_.e_y = std::move(arg);
    return Init_MpcStatus_e_psi(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_beta_bound
{
public:
  explicit Init_MpcStatus_beta_bound(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_e_y beta_bound(::arc_tvc_msgs::msg::MpcStatus::_beta_bound_type arg)
  {
    msg_.beta_bound = std::move(arg);
    return Init_MpcStatus_e_y(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_slack
{
public:
  explicit Init_MpcStatus_slack(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_beta_bound slack(::arc_tvc_msgs::msg::MpcStatus::_slack_type arg)
  {
    msg_.slack = std::move(arg);
    return Init_MpcStatus_beta_bound(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_solve_time
{
public:
  explicit Init_MpcStatus_solve_time(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_slack solve_time(::arc_tvc_msgs::msg::MpcStatus::_solve_time_type arg)
  {
    msg_.solve_time = std::move(arg);
    return Init_MpcStatus_slack(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_iterations
{
public:
  explicit Init_MpcStatus_iterations(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_solve_time iterations(::arc_tvc_msgs::msg::MpcStatus::_iterations_type arg)
  {
    msg_.iterations = std::move(arg);
    return Init_MpcStatus_solve_time(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_fallback
{
public:
  explicit Init_MpcStatus_fallback(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_iterations fallback(::arc_tvc_msgs::msg::MpcStatus::_fallback_type arg)
  {
    msg_.fallback = std::move(arg);
    return Init_MpcStatus_iterations(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_solved
{
public:
  explicit Init_MpcStatus_solved(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_fallback solved(::arc_tvc_msgs::msg::MpcStatus::_solved_type arg)
  {
    msg_.solved = std::move(arg);
    return Init_MpcStatus_fallback(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_solver_status
{
public:
  explicit Init_MpcStatus_solver_status(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_solved solver_status(::arc_tvc_msgs::msg::MpcStatus::_solver_status_type arg)
  {
    msg_.solver_status = std::move(arg);
    return Init_MpcStatus_solved(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_config
{
public:
  explicit Init_MpcStatus_config(::arc_tvc_msgs::msg::MpcStatus & msg)
  : msg_(msg)
  {}
  Init_MpcStatus_solver_status config(::arc_tvc_msgs::msg::MpcStatus::_config_type arg)
  {
    msg_.config = std::move(arg);
    return Init_MpcStatus_solver_status(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

class Init_MpcStatus_header
{
public:
  Init_MpcStatus_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_MpcStatus_config header(::arc_tvc_msgs::msg::MpcStatus::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_MpcStatus_config(msg_);
  }

private:
  ::arc_tvc_msgs::msg::MpcStatus msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::MpcStatus>()
{
  return arc_tvc_msgs::msg::builder::Init_MpcStatus_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__BUILDER_HPP_
