// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/wheel_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_HPP_

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rosidl_runtime_cpp/bounded_vector.hpp"
#include "rosidl_runtime_cpp/message_initialization.hpp"


// Include directives for member types
// Member 'header'
#include "std_msgs/msg/detail/header__struct.hpp"

#ifndef _WIN32
# define DEPRECATED__arc_tvc_msgs__msg__WheelCommand __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__WheelCommand __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct WheelCommand_
{
  using Type = WheelCommand_<ContainerAllocator>;

  explicit WheelCommand_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      std::fill<typename std::array<double, 4>::iterator, double>(this->torque.begin(), this->torque.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fx.begin(), this->fx.end(), 0.0);
      this->mode = 0;
      this->stability_index = 0.0;
      this->delta_mz = 0.0;
      this->mz_achieved = 0.0;
      this->fx_demand = 0.0;
      this->fx_achieved = 0.0;
      std::fill<typename std::array<bool, 4>::iterator, bool>(this->saturated.begin(), this->saturated.end(), false);
      std::fill<typename std::array<bool, 4>::iterator, bool>(this->failed.begin(), this->failed.end(), false);
      this->equality_relaxed = false;
      this->fallback = false;
      this->solver_status = "";
    }
  }

  explicit WheelCommand_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init),
    torque(_alloc),
    fx(_alloc),
    saturated(_alloc),
    failed(_alloc),
    solver_status(_alloc)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      std::fill<typename std::array<double, 4>::iterator, double>(this->torque.begin(), this->torque.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fx.begin(), this->fx.end(), 0.0);
      this->mode = 0;
      this->stability_index = 0.0;
      this->delta_mz = 0.0;
      this->mz_achieved = 0.0;
      this->fx_demand = 0.0;
      this->fx_achieved = 0.0;
      std::fill<typename std::array<bool, 4>::iterator, bool>(this->saturated.begin(), this->saturated.end(), false);
      std::fill<typename std::array<bool, 4>::iterator, bool>(this->failed.begin(), this->failed.end(), false);
      this->equality_relaxed = false;
      this->fallback = false;
      this->solver_status = "";
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _torque_type =
    std::array<double, 4>;
  _torque_type torque;
  using _fx_type =
    std::array<double, 4>;
  _fx_type fx;
  using _mode_type =
    uint8_t;
  _mode_type mode;
  using _stability_index_type =
    double;
  _stability_index_type stability_index;
  using _delta_mz_type =
    double;
  _delta_mz_type delta_mz;
  using _mz_achieved_type =
    double;
  _mz_achieved_type mz_achieved;
  using _fx_demand_type =
    double;
  _fx_demand_type fx_demand;
  using _fx_achieved_type =
    double;
  _fx_achieved_type fx_achieved;
  using _saturated_type =
    std::array<bool, 4>;
  _saturated_type saturated;
  using _failed_type =
    std::array<bool, 4>;
  _failed_type failed;
  using _equality_relaxed_type =
    bool;
  _equality_relaxed_type equality_relaxed;
  using _fallback_type =
    bool;
  _fallback_type fallback;
  using _solver_status_type =
    std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>>;
  _solver_status_type solver_status;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__torque(
    const std::array<double, 4> & _arg)
  {
    this->torque = _arg;
    return *this;
  }
  Type & set__fx(
    const std::array<double, 4> & _arg)
  {
    this->fx = _arg;
    return *this;
  }
  Type & set__mode(
    const uint8_t & _arg)
  {
    this->mode = _arg;
    return *this;
  }
  Type & set__stability_index(
    const double & _arg)
  {
    this->stability_index = _arg;
    return *this;
  }
  Type & set__delta_mz(
    const double & _arg)
  {
    this->delta_mz = _arg;
    return *this;
  }
  Type & set__mz_achieved(
    const double & _arg)
  {
    this->mz_achieved = _arg;
    return *this;
  }
  Type & set__fx_demand(
    const double & _arg)
  {
    this->fx_demand = _arg;
    return *this;
  }
  Type & set__fx_achieved(
    const double & _arg)
  {
    this->fx_achieved = _arg;
    return *this;
  }
  Type & set__saturated(
    const std::array<bool, 4> & _arg)
  {
    this->saturated = _arg;
    return *this;
  }
  Type & set__failed(
    const std::array<bool, 4> & _arg)
  {
    this->failed = _arg;
    return *this;
  }
  Type & set__equality_relaxed(
    const bool & _arg)
  {
    this->equality_relaxed = _arg;
    return *this;
  }
  Type & set__fallback(
    const bool & _arg)
  {
    this->fallback = _arg;
    return *this;
  }
  Type & set__solver_status(
    const std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>> & _arg)
  {
    this->solver_status = _arg;
    return *this;
  }

  // constant declarations
  static constexpr uint8_t MODE_NORMAL =
    1u;
  static constexpr uint8_t MODE_APPROACHING =
    2u;
  static constexpr uint8_t MODE_LIMIT =
    3u;

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__WheelCommand
    std::shared_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__WheelCommand
    std::shared_ptr<arc_tvc_msgs::msg::WheelCommand_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const WheelCommand_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->torque != other.torque) {
      return false;
    }
    if (this->fx != other.fx) {
      return false;
    }
    if (this->mode != other.mode) {
      return false;
    }
    if (this->stability_index != other.stability_index) {
      return false;
    }
    if (this->delta_mz != other.delta_mz) {
      return false;
    }
    if (this->mz_achieved != other.mz_achieved) {
      return false;
    }
    if (this->fx_demand != other.fx_demand) {
      return false;
    }
    if (this->fx_achieved != other.fx_achieved) {
      return false;
    }
    if (this->saturated != other.saturated) {
      return false;
    }
    if (this->failed != other.failed) {
      return false;
    }
    if (this->equality_relaxed != other.equality_relaxed) {
      return false;
    }
    if (this->fallback != other.fallback) {
      return false;
    }
    if (this->solver_status != other.solver_status) {
      return false;
    }
    return true;
  }
  bool operator!=(const WheelCommand_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct WheelCommand_

// alias to use template instance with default allocator
using WheelCommand =
  arc_tvc_msgs::msg::WheelCommand_<std::allocator<void>>;

// constant definitions
#if __cplusplus < 201703L
// static constexpr member variable definitions are only needed in C++14 and below, deprecated in C++17
template<typename ContainerAllocator>
constexpr uint8_t WheelCommand_<ContainerAllocator>::MODE_NORMAL;
#endif  // __cplusplus < 201703L
#if __cplusplus < 201703L
// static constexpr member variable definitions are only needed in C++14 and below, deprecated in C++17
template<typename ContainerAllocator>
constexpr uint8_t WheelCommand_<ContainerAllocator>::MODE_APPROACHING;
#endif  // __cplusplus < 201703L
#if __cplusplus < 201703L
// static constexpr member variable definitions are only needed in C++14 and below, deprecated in C++17
template<typename ContainerAllocator>
constexpr uint8_t WheelCommand_<ContainerAllocator>::MODE_LIMIT;
#endif  // __cplusplus < 201703L

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__WHEEL_COMMAND__STRUCT_HPP_
