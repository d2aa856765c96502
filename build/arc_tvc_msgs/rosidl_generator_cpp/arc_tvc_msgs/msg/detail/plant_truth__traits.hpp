// generated from rosidl_generator_cpp/resource/idl__traits.hpp.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/plant_truth.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__TRAITS_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__TRAITS_HPP_

#include <stdint.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "arc_tvc_msgs/msg/detail/plant_truth__struct.hpp"
#include "rosidl_runtime_cpp/traits.hpp"

// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__traits.hpp"

namespace arc_tvc_msgs
{

namespace msg
{

inline void to_flow_style_yaml(
  const PlantTruth & msg,
  std::ostream & out)
{
  out << "{";
  // member: header
  {
    out << "header: ";
    to_flow_style_yaml(msg.header, out);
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

  // member: fy
  {
    if (msg.fy.size() == 0) {
      out << "fy: []";
    } else {
      out << "fy: [";
      size_t pending_items = msg.fy.size();
      for (auto item : msg.fy) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: fz
  {
    if (msg.fz.size() == 0) {
      out << "fz: []";
    } else {
      out << "fz: [";
      size_t pending_items = msg.fz.size();
      for (auto item : msg.fz) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: slip_angle
  {
    if (msg.slip_angle.size() == 0) {
      out << "slip_angle: []";
    } else {
      out << "slip_angle: [";
      size_t pending_items = msg.slip_angle.size();
      for (auto item : msg.slip_angle) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: slip_ratio
  {
    if (msg.slip_ratio.size() == 0) {
      out << "slip_ratio: []";
    } else {
      out << "slip_ratio: [";
      size_t pending_items = msg.slip_ratio.size();
      for (auto item : msg.slip_ratio) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: camber
  {
    if (msg.camber.size() == 0) {
      out << "camber: []";
    } else {
      out << "camber: [";
      size_t pending_items = msg.camber.size();
      for (auto item : msg.camber) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: roll
  {
    out << "roll: ";
    rosidl_generator_traits::value_to_yaml(msg.roll, out);
    out << ", ";
  }

  // member: roll_rate
  {
    out << "roll_rate: ";
    rosidl_generator_traits::value_to_yaml(msg.roll_rate, out);
    out << ", ";
  }

  // member: motor_torque
  {
    if (msg.motor_torque.size() == 0) {
      out << "motor_torque: []";
    } else {
      out << "motor_torque: [";
      size_t pending_items = msg.motor_torque.size();
      for (auto item : msg.motor_torque) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: motor_torque_limit
  {
    if (msg.motor_torque_limit.size() == 0) {
      out << "motor_torque_limit: []";
    } else {
      out << "motor_torque_limit: [";
      size_t pending_items = msg.motor_torque_limit.size();
      for (auto item : msg.motor_torque_limit) {
        rosidl_generator_traits::value_to_yaml(item, out);
        if (--pending_items > 0) {
          out << ", ";
        }
      }
      out << "]";
    }
    out << ", ";
  }

  // member: delta_cmd
  {
    out << "delta_cmd: ";
    rosidl_generator_traits::value_to_yaml(msg.delta_cmd, out);
    out << ", ";
  }

  // member: gamma_cmd
  {
    out << "gamma_cmd: ";
    rosidl_generator_traits::value_to_yaml(msg.gamma_cmd, out);
    out << ", ";
  }

  // member: torque_cmd
  {
    if (msg.torque_cmd.size() == 0) {
      out << "torque_cmd: []";
    } else {
      out << "torque_cmd: [";
      size_t pending_items = msg.torque_cmd.size();
      for (auto item : msg.torque_cmd) {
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
  const PlantTruth & msg,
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

  // member: fy
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.fy.size() == 0) {
      out << "fy: []\n";
    } else {
      out << "fy:\n";
      for (auto item : msg.fy) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: fz
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.fz.size() == 0) {
      out << "fz: []\n";
    } else {
      out << "fz:\n";
      for (auto item : msg.fz) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: slip_angle
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.slip_angle.size() == 0) {
      out << "slip_angle: []\n";
    } else {
      out << "slip_angle:\n";
      for (auto item : msg.slip_angle) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: slip_ratio
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.slip_ratio.size() == 0) {
      out << "slip_ratio: []\n";
    } else {
      out << "slip_ratio:\n";
      for (auto item : msg.slip_ratio) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: camber
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.camber.size() == 0) {
      out << "camber: []\n";
    } else {
      out << "camber:\n";
      for (auto item : msg.camber) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: roll
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "roll: ";
    rosidl_generator_traits::value_to_yaml(msg.roll, out);
    out << "\n";
  }

  // member: roll_rate
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "roll_rate: ";
    rosidl_generator_traits::value_to_yaml(msg.roll_rate, out);
    out << "\n";
  }

  // member: motor_torque
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.motor_torque.size() == 0) {
      out << "motor_torque: []\n";
    } else {
      out << "motor_torque:\n";
      for (auto item : msg.motor_torque) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: motor_torque_limit
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.motor_torque_limit.size() == 0) {
      out << "motor_torque_limit: []\n";
    } else {
      out << "motor_torque_limit:\n";
      for (auto item : msg.motor_torque_limit) {
        if (indentation > 0) {
          out << std::string(indentation, ' ');
        }
        out << "- ";
        rosidl_generator_traits::value_to_yaml(item, out);
        out << "\n";
      }
    }
  }

  // member: delta_cmd
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "delta_cmd: ";
    rosidl_generator_traits::value_to_yaml(msg.delta_cmd, out);
    out << "\n";
  }

  // member: gamma_cmd
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    out << "gamma_cmd: ";
    rosidl_generator_traits::value_to_yaml(msg.gamma_cmd, out);
    out << "\n";
  }

  // member: torque_cmd
  {
    if (indentation > 0) {
      out << std::string(indentation, ' ');
    }
    if (msg.torque_cmd.size() == 0) {
      out << "torque_cmd: []\n";
    } else {
      out << "torque_cmd:\n";
      for (auto item : msg.torque_cmd) {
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

inline std::string to_yaml(const PlantTruth & msg, bool use_flow_style = false)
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
  const arc_tvc_msgs::msg::PlantTruth & msg,
  std::ostream & out, size_t indentation = 0)
{
  arc_tvc_msgs::msg::to_block_style_yaml(msg, out, indentation);
}

[[deprecated("use arc_tvc_msgs::msg::to_yaml() instead")]]
inline std::string to_yaml(const arc_tvc_msgs::msg::PlantTruth & msg)
{
  return arc_tvc_msgs::msg::to_yaml(msg);
}

template<>
inline const char * data_type<arc_tvc_msgs::msg::PlantTruth>()
{
  return "arc_tvc_msgs::msg::PlantTruth";
}

template<>
inline const char * name<arc_tvc_msgs::msg::PlantTruth>()
{
  return "arc_tvc_msgs/msg/PlantTruth";
}

template<>
struct has_fixed_size<arc_tvc_msgs::msg::PlantTruth>
  : std::integral_constant<bool, has_fixed_size<std_msgs::msg::Header>::value> {};

template<>
struct has_bounded_size<arc_tvc_msgs::msg::PlantTruth>
  : std::integral_constant<bool, has_bounded_size<std_msgs::msg::Header>::value> {};

template<>
struct is_message<arc_tvc_msgs::msg::PlantTruth>
  : std::true_type {};

}  // namespace rosidl_generator_traits

#endif  // ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__TRAITS_HPP_
