// generated from rosidl_generator_cpp/resource/idl__traits.hpp.em
// with input from arc_tvc_msgs:msg/TrajectoryPoint.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/trajectory_point.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__TRAITS_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__TRAITS_HPP_

#include <stdint.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "arc_tvc_msgs/msg/detail/trajectory_point__struct.hpp"
#include "rosidl_runtime_cpp/traits.hpp"

// Include directives for member types
// Member 'time_from_start'
#include "builtin_interfaces/msg/detail/duration__traits.hpp"
// Member 'pose'
#include "geometry_msgs/msg/detail/pose__traits.hpp"

namespace arc_tvc_msgs
{

namespace msg
{

inline void to_flow_style_yaml(
  const TrajectoryPoint & msg,
  std::ostream & out)
{
  out << "{";
  // member: time_from_start
  {
    out << "time_from_start: ";
    to_flow_style_yaml(msg.time_from_start, out);
    out << ", ";
  }

  // member: pose
  {
    out << "pose: ";
    to_flow_style_yaml(msg.pose, out);
    out << ", ";
  }

  // member: longitudinal_velocity_mps
  {
    out << "longitudinal_velocity_mps: ";
    rosidl_generator_traits::value_to_yaml(msg.longitudinal_velocity_mps, out);
    out << ", ";
  }

  // member: lateral_velocity_mps
  {
    out << "lateral_velocity_mps: ";
    rosidl_generator_traits::value_to_yaml(msg.lateral_velocity_mps, out);
    out << ", ";
  }

  // member: acceleration_mps2
  {
    out << "acceleration_mps2: ";
    rosidl_generator_traits::value_to_yaml(msg.acceleration_mps2, out);
    out << ", ";
  }

  // member: heading_rate_rps
  {
    out << "heading_rate_rps: ";
    rosidl_generator_traits::value_to_yaml(msg.heading_rate_rps, out);
    out << ", ";
  }

  // member: front_wheel_angle_rad
  {
    out << "front_wheel_angle_rad: ";
    rosidl_generator_traits::value_to_yaml(msg.front_wheel_angle_rad, out);
    out << ", ";
  }

  // member: rear_wheel_angle_rad
  {
    out << "rear_wheel_angle_rad: ";
    rosidl_generator_traits::value_to_yaml(msg.rear_wheel_angle_rad, out);
  }
  out << "}";
}  // NOLINT(readability/fn_size)

inline void to_block_style_yaml(
  const TrajectoryPoint & msg,
  std::ostream & out, size_t indentation = 0)
{
  // member: time_from_start
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "time_from_start:\n";
    to_block_style_yaml(msg.time_from_start, out, indentation + 2);
  }

  // member: pose
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "pose:\n";
    to_block_style_yaml(msg.pose, out, indentation + 2);
  }

  // member: longitudinal_velocity_mps
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "longitudinal_velocity_mps: ";
    rosidl_generator_traits::value_to_yaml(msg.longitudinal_velocity_mps, out);
    out << "\n";
  }

  // member: lateral_velocity_mps
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "lateral_velocity_mps: ";
    rosidl_generator_traits::value_to_yaml(msg.lateral_velocity_mps, out);
    out << "\n";
  }

  // member: acceleration_mps2
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "acceleration_mps2: ";
    rosidl_generator_traits::value_to_yaml(msg.acceleration_mps2, out);
    out << "\n";
  }

  // member: heading_rate_rps
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "heading_rate_rps: ";
    rosidl_generator_traits::value_to_yaml(msg.heading_rate_rps, out);
    out << "\n";
  }

  // member: front_wheel_angle_rad
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "front_wheel_angle_rad: ";
    rosidl_generator_traits::value_to_yaml(msg.front_wheel_angle_rad, out);
    out << "\n";
  }

  // member: rear_wheel_angle_rad
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "rear_wheel_angle_rad: ";
    rosidl_generator_traits::value_to_yaml(msg.rear_wheel_angle_rad, out);
    out << "\n";
  }
}  // NOLINT(readability/fn_size)

inline std::string to_yaml(const TrajectoryPoint & msg, bool use_flow_style = false)
{
  std::ostringstream out;
  if (use_flow_style) {
    to_flow_style_yaml(msg, out);
  } else {
    to_block_style_yaml(msg, out);
  }
  return out.str();
}

}  // namespace msg

}  // namespace arc_tvc_msgs

namespace rosidl_generator_traits
{

[[deprecated("use arc_tvc_msgs::msg::to_block_style_yaml() instead")]]
inline void to_yaml(
  const arc_tvc_msgs::msg::TrajectoryPoint & msg,
  std::ostream & out, size_t indentation = 0)
{
  arc_tvc_msgs::msg::to_block_style_yaml(msg, out, indentation);
}

[[deprecated("use arc_tvc_msgs::msg::to_yaml() instead")]]
inline std::string to_yaml(const arc_tvc_msgs::msg::TrajectoryPoint & msg)
{
  return arc_tvc_msgs::msg::to_yaml(msg);
}

template<>
inline const char * data_type<arc_tvc_msgs::msg::TrajectoryPoint>()
{
  return "arc_tvc_msgs::msg::TrajectoryPoint";
}

template<>
inline const char * name<arc_tvc_msgs::msg::TrajectoryPoint>()
{
  return "arc_tvc_msgs/msg/TrajectoryPoint";
}

template<>
struct has_fixed_size<arc_tvc_msgs::msg::TrajectoryPoint>
  : std::integral_constant<bool, has_fixed_size<builtin_interfaces::msg::Duration>::value && has_fixed_size<geometry_msgs::msg::Pose>::value> {};

template<>
struct has_bounded_size<arc_tvc_msgs::msg::TrajectoryPoint>
  : std::integral_constant<bool, has_bounded_size<builtin_interfaces::msg::Duration>::value && has_bounded_size<geometry_msgs::msg::Pose>::value> {};

template<>
struct is_message<arc_tvc_msgs::msg::TrajectoryPoint>
  : std::true_type {};

}  // namespace rosidl_generator_traits

#endif  // ARC_TVC_MSGS__MSG__DETAIL__TRAJECTORY_POINT__TRAITS_HPP_
