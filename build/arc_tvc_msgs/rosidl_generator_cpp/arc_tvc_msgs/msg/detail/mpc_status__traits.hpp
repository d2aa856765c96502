// generated from rosidl_generator_cpp/resource/idl__traits.hpp.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/mpc_status.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TRAITS_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TRAITS_HPP_

#include <stdint.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "arc_tvc_msgs/msg/detail/mpc_status__struct.hpp"
#include "rosidl_runtime_cpp/traits.hpp"

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__traits.hpp"
// Member 'predicted_path'
#include "nav_msgs/msg/detail/path__traits.hpp"

namespace arc_tvc_msgs
{

namespace msg
{

inline void to_flow_style_yaml(
  const MpcStatus & msg,
  std::ostream & out)
{
  out << "{";
  // member: header
  {
    out << "header: ";
    to_flow_style_yaml(msg.header, out);
    out << ", ";
  }

  // member: config
  {
    out << "config: ";
    rosidl_generator_traits::value_to_yaml(msg.config, out);
    out << ", ";
  }

  // member: solver_status
  {
    out << "solver_status: ";
    rosidl_generator_traits::value_to_yaml(msg.solver_status, out);
    out << ", ";
  }

  // member: solved
  {
    out << "solved: ";
    rosidl_generator_traits::value_to_yaml(msg.solved, out);
    out << ", ";
  }

  // member: fallback
  {
    out << "fallback: ";
    rosidl_generator_traits::value_to_yaml(msg.fallback, out);
    out << ", ";
  }

  // member: iterations
  {
    out << "iterations: ";
    rosidl_generator_traits::value_to_yaml(msg.iterations, out);
    out << ", ";
  }

  // member: solve_time
  {
    out << "solve_time: ";
    rosidl_generator_traits::value_to_yaml(msg.solve_time, out);
    out << ", ";
  }

  // member: slack
  {
    out << "slack: ";
    rosidl_generator_traits::value_to_yaml(msg.slack, out);
    out << ", ";
  }

  // member: beta_bound
  {
    out << "beta_bound: ";
    rosidl_generator_traits::value_to_yaml(msg.beta_bound, out);
    out << ", ";
  }

  // member: e_y
  {
    out << "e_y: ";
    rosidl_generator_traits::value_to_yaml(msg.e_y, out);
    out << ", ";
  }

  // member: e_psi
  {
    out << "e_psi: ";
    rosidl_generator_traits::value_to_yaml(msg.e_psi, out);
    out << ", ";
  }

  // member: predicted_path
  {
    out << "predicted_path: ";
    to_flow_style_yaml(msg.predicted_path, out);
    out << ", ";
  }

  // member: predicted_beta
  {
    if (msg.predicted_beta.size() == 0) {
      out << "predicted_beta: []";
    } else {
      out << "predicted_beta: [";
      size_t pending_items = msg.predicted_beta.size();
      for (auto item : msg.predicted_beta) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: predicted_r
  {
    if (msg.predicted_r.size() == 0) {
      out << "predicted_r: []";
    } else {
      out << "predicted_r: [";
      size_t pending_items = msg.predicted_r.size();
      for (auto item : msg.predicted_r) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
  }
  out << "}";
}  // NOLINT(readability/fn_size)

inline void to_block_style_yaml(
  const MpcStatus & msg,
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

  // member: config
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "config: ";
    rosidl_generator_traits::value_to_yaml(msg.config, out);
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

  // member: solved
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "solved: ";
    rosidl_generator_traits::value_to_yaml(msg.solved, out);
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

  // member: iterations
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "iterations: ";
    rosidl_generator_traits::value_to_yaml(msg.iterations, out);
    out << "\n";
  }

  // member: solve_time
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "solve_time: ";
    rosidl_generator_traits::value_to_yaml(msg.solve_time, out);
    out << "\n";
  }

  // member: slack
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "slack: ";
    rosidl_generator_traits::value_to_yaml(msg.slack, out);
    out << "\n";
  }

  // member: beta_bound
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "beta_bound: ";
    rosidl_generator_traits::value_to_yaml(msg.beta_bound, out);
    out << "\n";
  }

  // member: e_y
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "e_y: ";
    rosidl_generator_traits::value_to_yaml(msg.e_y, out);
    out << "\n";
  }

  // member: e_psi
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "e_psi: ";
    rosidl_generator_traits::value_to_yaml(msg.e_psi, out);
    out << "\n";
  }

  // member: predicted_path
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "predicted_path:\n";
    to_block_style_yaml(msg.predicted_path, out, indentation + 2);
  }

  // member: predicted_beta
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.predicted_beta.size() == 0) {
      out << "predicted_beta: []\n";
    } else {
      out << "predicted_beta:\n";
      for (auto item : msg.predicted_beta) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: predicted_r
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.predicted_r.size() == 0) {
      out << "predicted_r: []\n";
    } else {
      out << "predicted_r:\n";
      for (auto item : msg.predicted_r) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }
}  // NOLINT(readability/fn_size)

inline std::string to_yaml(const MpcStatus & msg, bool use_flow_style = false)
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
  const arc_tvc_msgs::msg::MpcStatus & msg,
  std::ostream & out, size_t indentation = 0)
{
  arc_tvc_msgs::msg::to_block_style_yaml(msg, out, indentation);
}

[[deprecated("use arc_tvc_msgs::msg::to_yaml() instead")]]
inline std::string to_yaml(const arc_tvc_msgs::msg::MpcStatus & msg)
{
  return arc_tvc_msgs::msg::to_yaml(msg);
}

template<>
inline const char * data_type<arc_tvc_msgs::msg::MpcStatus>()
{
  return "arc_tvc_msgs::msg::MpcStatus";
}

template<>
inline const char * name<arc_tvc_msgs::msg::MpcStatus>()
{
  return "arc_tvc_msgs/msg/MpcStatus";
}

template<>
struct has_fixed_size<arc_tvc_msgs::msg::MpcStatus>
  : std::integral_constant<bool, false> {};

template<>
struct has_bounded_size<arc_tvc_msgs::msg::MpcStatus>
  : std::integral_constant<bool, false> {};

template<>
struct is_message<arc_tvc_msgs::msg::MpcStatus>
  : std::true_type {};

}  // namespace rosidl_generator_traits

#endif  // ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__TRAITS_HPP_
