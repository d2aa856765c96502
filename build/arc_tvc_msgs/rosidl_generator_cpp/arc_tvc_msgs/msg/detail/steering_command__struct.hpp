// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/SteeringCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/steering_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_HPP_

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
# define DEPRECATED__arc_tvc_msgs__msg__SteeringCommand __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__SteeringCommand __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct SteeringCommand_
{
  using Type = SteeringCommand_<ContainerAllocator>;

  explicit SteeringCommand_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->delta_f = 0.0;
    }
  }

  explicit SteeringCommand_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->delta_f = 0.0;
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _delta_f_type =
    double;
  _delta_f_type delta_f;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__delta_f(
    const double & _arg)
  {
    this->delta_f = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__SteeringCommand
    std::shared_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__SteeringCommand
    std::shared_ptr<arc_tvc_msgs::msg::SteeringCommand_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const SteeringCommand_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->delta_f != other.delta_f) {
      return false;
    }
    return true;
  }
  bool operator!=(const SteeringCommand_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct SteeringCommand_

// alias to use template instance with default allocator
using SteeringCommand =
  arc_tvc_msgs::msg::SteeringCommand_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__STEERING_COMMAND__STRUCT_HPP_
