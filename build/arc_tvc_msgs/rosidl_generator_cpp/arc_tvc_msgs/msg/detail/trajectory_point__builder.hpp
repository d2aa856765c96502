// generated from rosidl_generator_cpp/resource/idl__builder.hpp.em
// with input from arc_tvc_msgs:msg/TrajectoryPoint.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/trajectory_point.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__BUILDER_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__BUILDER_HPP_

#include <algorithm>
#include <utility>

#include "arc_tvc_msgs/msg/detail/trajectory_point__struct.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


namespace arc_tvc_msgs
{

namespace msg
{

namespace builder
{

class Init_TrajectoryPoint_rear_wheel_angle_rad
{
public:
  explicit Init_TrajectoryPoint_rear_wheel_angle_rad(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  ::arc_tvc_msgs::msg::TrajectoryPoint rear_wheel_angle_rad(::arc_tvc_msgs::msg::TrajectoryPoint::_rear_wheel_angle_rad_type arg)
  {
    msg_.rear_wheel_angle_rad = std::move(arg);
    return std::move(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_front_wheel_angle_rad
{
public:
  explicit Init_TrajectoryPoint_front_wheel_angle_rad(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_rear_wheel_angle_rad front_wheel_angle_rad(::arc_tvc_msgs::msg::TrajectoryPoint::_front_wheel_angle_rad_type arg)
  {
    msg_.front_wheel_angle_rad = std::move(arg);
    return Init_TrajectoryPoint_rear_wheel_angle_rad(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_heading_rate_rps
{
public:
  explicit Init_TrajectoryPoint_heading_rate_rps(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_front_wheel_angle_rad heading_rate_rps(::arc_tvc_msgs::msg::TrajectoryPoint::_heading_rate_rps_type arg)
  {
    msg_.heading_rate_rps = std::move(arg);
    return Init_TrajectoryPoint_front_wheel_angle_rad(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_acceleration_mps2
{
public:
  explicit Init_TrajectoryPoint_acceleration_mps2(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_heading_rate_rps acceleration_mps2(::arc_tvc_msgs::msg::TrajectoryPoint::_acceleration_mps2_type arg)
  {
    msg_.acceleration_mps2 = std::move(arg);
    return Init_TrajectoryPoint_heading_rate_rps(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_lateral_velocity_mps
{
public:
  explicit Init_TrajectoryPoint_lateral_velocity_mps(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_acceleration_mps2 lateral_velocity_mps(::arc_tvc_msgs::msg::TrajectoryPoint::_lateral_velocity_mps_type arg)
  {
    msg_.lateral_velocity_mps = std::move(arg);
    return Init_TrajectoryPoint_acceleration_mps2(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_longitudinal_velocity_mps
{
public:
  explicit Init_TrajectoryPoint_longitudinal_velocity_mps(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_lateral_velocity_mps longitudinal_velocity_mps(::arc_tvc_msgs::msg::TrajectoryPoint::_longitudinal_velocity_mps_type arg)
  {
    msg_.longitudinal_velocity_mps = std::move(arg);
    return Init_TrajectoryPoint_lateral_velocity_mps(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_pose
{
public:
  explicit Init_TrajectoryPoint_pose(::arc_tvc_msgs::msg::TrajectoryPoint & msg)
  : msg_(msg)
  {}
  Init_TrajectoryPoint_longitudinal_velocity_mps pose(::arc_tvc_msgs::msg::TrajectoryPoint::_pose_type arg)
  {
    msg_.pose = std::move(arg);
    return Init_TrajectoryPoint_longitudinal_velocity_mps(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

class Init_TrajectoryPoint_time_from_start
{
public:
  Init_TrajectoryPoint_time_from_start()
  : msg_(::rosidl_runtime_cpp::MessageInitialization::SKIP)
  {}
  Init_TrajectoryPoint_pose time_from_start(::arc_tvc_msgs::msg::TrajectoryPoint::_time_from_start_type arg)
  {
    msg_.time_from_start = std::move(arg);
    return Init_TrajectoryPoint_pose(msg_);
  }

private:
  ::arc_tvc_msgs::msg::TrajectoryPoint msg_;
};

}  // namespace builder

}  // namespace msg

template<typename MessageType>
auto build();

template<>
inline
auto build<::arc_tvc_msgs::msg::TrajectoryPoint>()
{
  return arc_tvc_msgs::msg::builder::Init_TrajectoryPoint_time_from_start();
}

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__BUILDER_HPP_
