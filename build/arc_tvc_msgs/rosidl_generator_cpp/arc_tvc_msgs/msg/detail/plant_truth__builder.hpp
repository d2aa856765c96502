// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/plant_truth.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/plant_truth__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_PlantTruth_torque_cmd
{
public:
  explicit Init_PlantTruth_torque_cmd(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::PlantTruth torque_cmd(::arc_tvc_msgs::msg::PlantTruth::_torque_cmd_type arg)
  {
    msg_.torque_cmd = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_gamma_cmd
{
public:
  explicit Init_PlantTruth_gamma_cmd(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_torque_cmd gamma_cmd(::arc_tvc_msgs::msg::PlantTruth::_gamma_cmd_type arg)
  {
    msg_.gamma_cmd = std::move(arg);
    return Init_PlantTruth_torque_cmd(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_delta_cmd
{
public:
  explicit Init_PlantTruth_delta_cmd(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_gamma_cmd delta_cmd(::arc_tvc_msgs::msg::PlantTruth::_delta_cmd_type arg)
  {
    msg_.delta_cmd = std::move(arg);
    return Init_PlantTruth_gamma_cmd(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_motor_torque_limit
{
public:
  explicit Init_PlantTruth_motor_torque_limit(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_delta_cmd motor_torque_limit(::arc_tvc_msgs::msg::PlantTruth::_motor_torque_limit_type arg)
  {
    msg_.motor_torque_limit = std::move(arg);
    return Init_PlantTruth_delta_cmd(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_motor_torque
{
public:
  explicit Init_PlantTruth_motor_torque(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_motor_torque_limit motor_torque(::arc_tvc_msgs::msg::PlantTruth::_motor_torque_type arg)
  {
    msg_.motor_torque = std::move(arg);
    return Init_PlantTruth_motor_torque_limit(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_roll_rate
{
public:
  explicit Init_PlantTruth_roll_rate(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_motor_torque roll_rate(::arc_tvc_msgs::msg::PlantTruth::_roll_rate_type arg)
  {
    msg_.roll_rate = std::move(arg);
    return Init_PlantTruth_motor_torque(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_roll
{
public:
  explicit Init_PlantTruth_roll(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_roll_rate roll(::arc_tvc_msgs::msg::PlantTruth::_roll_type arg)
  {
    msg_.roll = std::move(arg);
    return Init_PlantTruth_roll_rate(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_camber
{
public:
  explicit Init_PlantTruth_camber(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_roll camber(::arc_tvc_msgs::msg::PlantTruth::_camber_type arg)
  {
    msg_.camber = std::move(arg);
    return Init_PlantTruth_roll(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_slip_ratio
{
public:
  explicit Init_PlantTruth_slip_ratio(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_camber slip_ratio(::arc_tvc_msgs::msg::PlantTruth::_slip_ratio_type arg)
  {
    msg_.slip_ratio = std::move(arg);
    return Init_PlantTruth_camber(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_slip_angle
{
public:
  explicit Init_PlantTruth_slip_angle(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_slip_ratio slip_angle(::arc_tvc_msgs::msg::PlantTruth::_slip_angle_type arg)
  {
    msg_.slip_angle = std::move(arg);
    return Init_PlantTruth_slip_ratio(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_fz
{
public:
  explicit Init_PlantTruth_fz(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_slip_angle fz(::arc_tvc_msgs::msg::PlantTruth::_fz_type arg)
  {
    msg_.fz = std::move(arg);
    return Init_PlantTruth_slip_angle(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_fy
{
public:
  explicit Init_PlantTruth_fy(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_fz fy(::arc_tvc_msgs::msg::PlantTruth::_fy_type arg)
  {
    msg_.fy = std::move(arg);
    return Init_PlantTruth_fz(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_fx
{
public:
  explicit Init_PlantTruth_fx(::arc_tvc_msgs::msg::PlantTruth & msg)
  : msg_(msg)
  {}
  Init_PlantTruth_fy fx(::arc_tvc_msgs::msg::PlantTruth::_fx_type arg)
  {
    msg_.fx = std::move(arg);
    return Init_PlantTruth_fy(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

class Init_PlantTruth_header
{
public:
  Init_PlantTruth_header()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_PlantTruth_fx header(::arc_tvc_msgs::msg::PlantTruth::_header_type arg)
  {
    msg_.header = std::move(arg);
    return Init_PlantTruth_fx(msg_);
  }

private:
  ::arc_tvc_msgs::msg::PlantTruth msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::PlantTruth>()
{
  return arc_tvc_msgs::msg::builder::Init_PlantTruth_header();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__BUILDER_HPP_
