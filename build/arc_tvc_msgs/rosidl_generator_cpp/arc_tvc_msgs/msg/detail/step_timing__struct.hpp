// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/StepTiming.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/step_timing.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_HPP_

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
# define DEPRECATED__arc_tvc_msgs__msg__StepTiming __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__StepTiming __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct StepTiming_
{
  using Type = StepTiming_<ContainerAllocator>;

  explicit StepTiming_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->node = "";
      this->step = 0ull;
      this->compute_time = 0.0;
      this->period = 0.0;
      this->deadline_met = false;
    }
  }

  explicit StepTiming_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init),
    node(_alloc)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->node = "";
      this->step = 0ull;
      this->compute_time = 0.0;
      this->period = 0.0;
      this->deadline_met = false;
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _node_type =
    std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>>;
  _node_type node;
  using _step_type =
    uint64_t;
  _step_type step;
  using _compute_time_type =
    double;
  _compute_time_type compute_time;
  using _period_type =
    double;
  _period_type period;
  using _deadline_met_type =
    bool;
  _deadline_met_type deadline_met;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__node(
    const std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>> & _arg)
  {
    this->node = _arg;
    return *this;
  }
  Type & set__step(
    const uint64_t & _arg)
  {
    this->step = _arg;
    return *this;
  }
  Type & set__compute_time(
    const double & _arg)
  {
    this->compute_time = _arg;
    return *this;
  }
  Type & set__period(
    const double & _arg)
  {
    this->period = _arg;
    return *this;
  }
  Type & set__deadline_met(
    const bool & _arg)
  {
    this->deadline_met = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__StepTiming
    std::shared_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__StepTiming
    std::shared_ptr<arc_tvc_msgs::msg::StepTiming_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const StepTiming_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->node != other.node) {
      return false;
    }
    if (this->step != other.step) {
      return false;
    }
    if (this->compute_time != other.compute_time) {
      return false;
    }
    if (this->period != other.period) {
      return false;
    }
    if (this->deadline_met != other.deadline_met) {
      return false;
    }
    return true;
  }
  bool operator!=(const StepTiming_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct StepTiming_

// alias to use template instance with default allocator
using StepTiming =
  arc_tvc_msgs::msg::StepTiming_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEP_TIMING__STRUCT_HPP_
