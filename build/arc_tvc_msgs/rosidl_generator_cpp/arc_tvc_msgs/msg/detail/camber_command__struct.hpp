// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/CamberCommand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/camber_command.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_HPP_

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
# define DEPRECATED__arc_tvc_msgs__msg__CamberCommand __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__CamberCommand __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct CamberCommand_
{
  using Type = CamberCommand_<ContainerAllocator>;

  explicit CamberCommand_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->gamma_r = 0.0;
    }
  }

  explicit CamberCommand_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->gamma_r = 0.0;
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _gamma_r_type =
    double;
  _gamma_r_type gamma_r;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__gamma_r(
    const double & _arg)
  {
    this->gamma_r = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__CamberCommand
    std::shared_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__CamberCommand
    std::shared_ptr<arc_tvc_msgs::msg::CamberCommand_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const CamberCommand_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->gamma_r != other.gamma_r) {
      return false;
    }
    return true;
  }
  bool operator!=(const CamberCommand_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct CamberCommand_

// alias to use template instance with default allocator
using CamberCommand =
  arc_tvc_msgs::msg::CamberCommand_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__CAMBER_COMMAND__STRUCT_HPP_
