// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/yaw_moment_demand.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_HPP_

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
# define DEPRECATED__arc_tvc_msgs__msg__YawMomentDemand __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__YawMomentDemand __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct YawMomentDemand_
{
  using Type = YawMomentDemand_<ContainerAllocator>;

  explicit YawMomentDemand_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->delta_mz = 0.0;
      this->fx_demand = 0.0;
    }
  }

  explicit YawMomentDemand_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->delta_mz = 0.0;
      this->fx_demand = 0.0;
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _delta_mz_type =
    double;
  _delta_mz_type delta_mz;
  using _fx_demand_type =
    double;
  _fx_demand_type fx_demand;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__delta_mz(
    const double & _arg)
  {
    this->delta_mz = _arg;
    return *this;
  }
  Type & set__fx_demand(
    const double & _arg)
  {
    this->fx_demand = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__YawMomentDemand
    std::shared_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__YawMomentDemand
    std::shared_ptr<arc_tvc_msgs::msg::YawMomentDemand_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const YawMomentDemand_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->delta_mz != other.delta_mz) {
      return false;
    }
    if (this->fx_demand != other.fx_demand) {
      return false;
    }
    return true;
  }
  bool operator!=(const YawMomentDemand_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct YawMomentDemand_

// alias to use template instance with default allocator
using YawMomentDemand =
  arc_tvc_msgs::msg::YawMomentDemand_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__YAW_MOMENT_DEMAND__STRUCT_HPP_
