// generated from rosidl_generator_cpp/resource/idl__traits.hpp.em
// with input from arc_tvc_msgs:msg/StepTiming.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/step_timing.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__TRAITS_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__TRAITS_HPP_

#include <stdint.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "arc_tvc_msgs/msg/detail/step_timing__struct.hpp"
#include "rosidl_runtime_cpp/traits.hpp"

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__traits.hpp"

namespace arc_tvc_msgs
{

namespace msg
{

inline void to_flow_style_yaml(
  const StepTiming & msg,
  std::ostream & out)
{
  out << "{";
  // member: header
  {
    out << "header: ";
    to_flow_style_yaml(msg.header, out);
    out << ", ";
  }

  // member: node
  {
    out << "node: ";
    rosidl_generator_traits::value_to_yaml(msg.node, out);
    out << ", ";
  }

  // member: step
  {
    out << "step: ";
    rosidl_generator_traits::value_to_yaml(msg.step, out);
    out << ", ";
  }

  // member: compute_time
  {
    out << "compute_time: ";
    rosidl_generator_traits::value_to_yaml(msg.compute_time, out);
    out << ", ";
  }

  // member: period
  {
    out << "period: ";
    rosidl_generator_traits::value_to_yaml(msg.period, out);
    out << ", ";
  }

  // member: deadline_met
  {
    out << "deadline_met: ";
    rosidl_generator_traits::value_to_yaml(msg.deadline_met, out);
  }
  out << "}";
}  // NOLINT(readability/fn_size)

inline void to_block_style_yaml(
  const StepTiming & msg,
  std::ostream & out, size_t indentation = 0)
{
  // member: header
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "header:\n";
    to_block_style_yaml(msg.header, out, indentation + 2);
  }

  // member: node
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "node: ";
    rosidl_generator_traits::value_to_yaml(msg.node, out);
    out << "\n";
  }

  // member: step
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "step: ";
    rosidl_generator_traits::value_to_yaml(msg.step, out);
    out << "\n";
  }

  // member: compute_time
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "compute_time: ";
    rosidl_generator_traits::value_to_yaml(msg.compute_time, out);
    out << "\n";
  }

  // member: period
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "period: ";
    rosidl_generator_traits::value_to_yaml(msg.period, out);
    out << "\n";
  }

  // member: deadline_met
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "deadline_met: ";
    rosidl_generator_traits::value_to_yaml(msg.deadline_met, out);
    out << "\n";
  }
}  // NOLINT(readability/fn_size)

inline std::string to_yaml(const StepTiming & msg, bool use_flow_style = false)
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
  const arc_tvc_msgs::msg::StepTiming & msg,
  std::ostream & out, size_t indentation = 0)
{
  arc_tvc_msgs::msg::to_block_style_yaml(msg, out, indentation);
}

[[deprecated("use arc_tvc_msgs::msg::to_yaml() instead")]]
inline std::string to_yaml(const arc_tvc_msgs::msg::StepTiming & msg)
{
  return arc_tvc_msgs::msg::to_yaml(msg);
}

template<>
inline const char * data_type<arc_tvc_msgs::msg::StepTiming>()
{
  return "arc_tvc_msgs::msg::StepTiming";
}

template<>
inline const char * name<arc_tvc_msgs::msg::StepTiming>()
{
  return "arc_tvc_msgs/msg/StepTiming";
}

template<>
struct has_fixed_size<arc_tvc_msgs::msg::StepTiming>
  : std::integral_constant<bool, false> {};

template<>
struct has_bounded_size<arc_tvc_msgs::msg::StepTiming>
  : std::integral_constant<bool, false> {};

template<>
struct is_message<arc_tvc_msgs::msg::StepTiming>
  : std::true_type {};

}  // namespace rosidl_generator_traits

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__TRAITS_HPP_
