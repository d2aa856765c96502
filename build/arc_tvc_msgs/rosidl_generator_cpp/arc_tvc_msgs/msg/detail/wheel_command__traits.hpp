// generated from rosidl_generator_cpp/resource/idl__traits.hpp.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/wheel_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__TRAITS_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__TRAITS_HPP_

#include <stdint.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "arc_tvc_msgs/msg/detail/wheel_command__struct.hpp"
#include "rosidl_runtime_cpp/traits.hpp"

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__traits.hpp"

namespace arc_tvc_msgs
{

namespace msg
{

inline void to_flow_style_yaml(
  const WheelCommand & msg,
  std::ostream & out)
{
  out << "{";
  // member: header
  {
    out << "header: ";
    to_flow_style_yaml(msg.header, out);
    out << ", ";
  }

  // member: torque
  {
    if (msg.torque.size() == 0) {
      out << "torque: []";
    } else {
      out << "torque: [";
      size_t pending_items = msg.torque.size();
      for (auto item : msg.torque) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: fx
  {
    if (msg.fx.size() == 0) {
      out << "fx: []";
    } else {
      out << "fx: [";
      size_t pending_items = msg.fx.size();
      for (auto item : msg.fx) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: mode
  {
    out << "mode: ";
    rosidl_generator_traits::value_to_yaml(msg.mode, out);
    out << ", ";
  }

  // member: stability_index
  {
    out << "stability_index: ";
    rosidl_generator_traits::value_to_yaml(msg.stability_index, out);
    out << ", ";
  }

  // member: delta_mz
  {
    out << "delta_mz: ";
    rosidl_generator_traits::value_to_yaml(msg.delta_mz, out);
    out << ", ";
  }

  // member: mz_achieved
  {
    out << "mz_achieved: ";
    rosidl_generator_traits::value_to_yaml(msg.mz_achieved, out);
    out << ", ";
  }

  // member: fx_demand
  {
    out << "fx_demand: ";
    rosidl_generator_traits::value_to_yaml(msg.fx_demand, out);
    out << ", ";
  }

  // member: fx_achieved
  {
    out << "fx_achieved: ";
    rosidl_generator_traits::value_to_yaml(msg.fx_achieved, out);
    out << ", ";
  }

  // member: saturated
  {
    if (msg.saturated.size() == 0) {
      out << "saturated: []";
    } else {
      out << "saturated: [";
      size_t pending_items = msg.saturated.size();
      for (auto item : msg.saturated) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: failed
  {
    if (msg.failed.size() == 0) {
      out << "failed: []";
    } else {
      out << "failed: [";
      size_t pending_items = msg.failed.size();
      for (auto item : msg.failed) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: equality_relaxed
  {
    out << "equality_relaxed: ";
    rosidl_generator_traits::value_to_yaml(msg.equality_relaxed, out);
    out << ", ";
  }

  // member: fallback
  {
    out << "fallback: ";
    rosidl_generator_traits::value_to_yaml(msg.fallback, out);
    out << ", ";
  }

  // member: solver_status
  {
    out << "solver_status: ";
    rosidl_generator_traits::value_to_yaml(msg.solver_status, out);
  }
  out << "}";
}  // NOLINT(readability/fn_size)

inline void to_block_style_yaml(
  const WheelCommand & msg,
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

  // member: torque
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.torque.size() == 0) {
      out << "torque: []\n";
    } else {
      out << "torque:\n";
      for (auto item : msg.torque) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: fx
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.fx.size() == 0) {
      out << "fx: []\n";
    } else {
      out << "fx:\n";
      for (auto item : msg.fx) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: mode
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "mode: ";
    rosidl_generator_traits::value_to_yaml(msg.mode, out);
    out << "\n";
  }

  // member: stability_index
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "stability_index: ";
    rosidl_generator_traits::value_to_yaml(msg.stability_index, out);
    out << "\n";
  }

  // member: delta_mz
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "delta_mz: ";
    rosidl_generator_traits::value_to_yaml(msg.delta_mz, out);
    out << "\n";
  }

  // member: mz_achieved
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "mz_achieved: ";
    rosidl_generator_traits::value_to_yaml(msg.mz_achieved, out);
    out << "\n";
  }

  // member: fx_demand
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "fx_demand: ";
    rosidl_generator_traits::value_to_yaml(msg.fx_demand, out);
    out << "\n";
  }

  // member: fx_achieved
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "fx_achieved: ";
    rosidl_generator_traits::value_to_yaml(msg.fx_achieved, out);
    out << "\n";
  }

  // member: saturated
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.saturated.size() == 0) {
      out << "saturated: []\n";
    } else {
      out << "saturated:\n";
      for (auto item : msg.saturated) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: failed
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.failed.size() == 0) {
      out << "failed: []\n";
    } else {
      out << "failed:\n";
      for (auto item : msg.failed) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: equality_relaxed
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "equality_relaxed: ";
    rosidl_generator_traits::value_to_yaml(msg.equality_relaxed, out);
    out << "\n";
  }

  // member: fallback
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "fallback: ";
    rosidl_generator_traits::value_to_yaml(msg.fallback, out);
    out << "\n";
  }

  // member: solver_status
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "solver_status: ";
    rosidl_generator_traits::value_to_yaml(msg.solver_status, out);
    out << "\n";
  }
}  // NOLINT(readability/fn_size)

inline std::string to_yaml(const WheelCommand & msg, bool use_flow_style = false)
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
  const arc_tvc_msgs::msg::WheelCommand & msg,
  std::ostream & out, size_t indentation = 0)
{
  arc_tvc_msgs::msg::to_block_style_yaml(msg, out, indentation);
}

[[deprecated("use arc_tvc_msgs::msg::to_yaml() instead")]]
inline std::string to_yaml(const arc_tvc_msgs::msg::WheelCommand & msg)
{
  return arc_tvc_msgs::msg::to_yaml(msg);
}

template<>
inline const char * data_type<arc_tvc_msgs::msg::WheelCommand>()
{
  return "arc_tvc_msgs::msg::WheelCommand";
}

template<>
inline const char * name<arc_tvc_msgs::msg::WheelCommand>()
{
  return "arc_tvc_msgs/msg/WheelCommand";
}

template<>
struct has_fixed_size<arc_tvc_msgs::msg::WheelCommand>
  : std::integral_constant<bool, false> {};

template<>
struct has_bounded_size<arc_tvc_msgs::msg::WheelCommand>
  : std::integral_constant<bool, false> {};

template<>
struct is_message<arc_tvc_msgs::msg::WheelCommand>
  : std::true_type {};

}  // namespace rosidl_generator_traits

#endif  // ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__TRAITS_HPP_
