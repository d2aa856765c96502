// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/plant_truth.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_HPP_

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
# define DEPRECATED__arc_tvc_msgs__msg__PlantTruth __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__PlantTruth __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct PlantTruth_
{
  using Type = PlantTruth_<ContainerAllocator>;

  explicit PlantTruth_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      std::fill<typename std::array<double, 4>::iterator, double>(this->fx.begin(), this->fx.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fy.begin(), this->fy.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fz.begin(), this->fz.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->slip_angle.begin(), this->slip_angle.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->slip_ratio.begin(), this->slip_ratio.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->camber.begin(), this->camber.end(), 0.0);
      this->roll = 0.0;
      this->roll_rate = 0.0;
      std::fill<typename std::array<double, 4>::iterator, double>(this->motor_torque.begin(), this->motor_torque.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->motor_torque_limit.begin(), this->motor_torque_limit.end(), 0.0);
      this->delta_cmd = 0.0;
      this->gamma_cmd = 0.0;
      std::fill<typename std::array<double, 4>::iterator, double>(this->torque_cmd.begin(), this->torque_cmd.end(), 0.0);
    }
  }

  explicit PlantTruth_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init),
    fx(_alloc),
    fy(_alloc),
    fz(_alloc),
    slip_angle(_alloc),
    slip_ratio(_alloc),
    camber(_alloc),
    motor_torque(_alloc),
    motor_torque_limit(_alloc),
    torque_cmd(_alloc)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      std::fill<typename std::array<double, 4>::iterator, double>(this->fx.begin(), this->fx.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fy.begin(), this->fy.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->fz.begin(), this->fz.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->slip_angle.begin(), this->slip_angle.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->slip_ratio.begin(), this->slip_ratio.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->camber.begin(), this->camber.end(), 0.0);
      this->roll = 0.0;
      this->roll_rate = 0.0;
      std::fill<typename std::array<double, 4>::iterator, double>(this->motor_torque.begin(), this->motor_torque.end(), 0.0);
      std::fill<typename std::array<double, 4>::iterator, double>(this->motor_torque_limit.begin(), this->motor_torque_limit.end(), 0.0);
      this->delta_cmd = 0.0;
      this->gamma_cmd = 0.0;
      std::fill<typename std::array<double, 4>::iterator, double>(this->torque_cmd.begin(), this->torque_cmd.end(), 0.0);
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _fx_type =
    std::array<double, 4>;
  _fx_type fx;
  using _fy_type =
    std::array<double, 4>;
  _fy_type fy;
  using _fz_type =
    std::array<double, 4>;
  _fz_type fz;
  using _slip_angle_type =
    std::array<double, 4>;
  _slip_angle_type slip_angle;
  using _slip_ratio_type =
    std::array<double, 4>;
  _slip_ratio_type slip_ratio;
  using _camber_type =
    std::array<double, 4>;
  _camber_type camber;
  using _roll_type =
    double;
  _roll_type roll;
  using _roll_rate_type =
    double;
  _roll_rate_type roll_rate;
  using _motor_torque_type =
    std::array<double, 4>;
  _motor_torque_type motor_torque;
  using _motor_torque_limit_type =
    std::array<double, 4>;
  _motor_torque_limit_type motor_torque_limit;
  using _delta_cmd_type =
    double;
  _delta_cmd_type delta_cmd;
  using _gamma_cmd_type =
    double;
  _gamma_cmd_type gamma_cmd;
  using _torque_cmd_type =
    std::array<double, 4>;
  _torque_cmd_type torque_cmd;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__fx(
    const std::array<double, 4> & _arg)
  {
    this->fx = _arg;
    return *this;
  }
  Type & set__fy(
    const std::array<double, 4> & _arg)
  {
    this->fy = _arg;
    return *this;
  }
  Type & set__fz(
    const std::array<double, 4> & _arg)
  {
    this->fz = _arg;
    return *this;
  }
  Type & set__slip_angle(
    const std::array<double, 4> & _arg)
  {
    this->slip_angle = _arg;
    return *this;
  }
  Type & set__slip_ratio(
    const std::array<double, 4> & _arg)
  {
    this->slip_ratio = _arg;
    return *this;
  }
  Type & set__camber(
    const std::array<double, 4> & _arg)
  {
    this->camber = _arg;
    return *this;
  }
  Type & set__roll(
    const double & _arg)
  {
    this->roll = _arg;
    return *this;
  }
  Type & set__roll_rate(
    const double & _arg)
  {
    this->roll_rate = _arg;
    return *this;
  }
  Type & set__motor_torque(
    const std::array<double, 4> & _arg)
  {
    this->motor_torque = _arg;
    return *this;
  }
  Type & set__motor_torque_limit(
    const std::array<double, 4> & _arg)
  {
    this->motor_torque_limit = _arg;
    return *this;
  }
  Type & set__delta_cmd(
    const double & _arg)
  {
    this->delta_cmd = _arg;
    return *this;
  }
  Type & set__gamma_cmd(
    const double & _arg)
  {
    this->gamma_cmd = _arg;
    return *this;
  }
  Type & set__torque_cmd(
    const std::array<double, 4> & _arg)
  {
    this->torque_cmd = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__PlantTruth
    std::shared_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__PlantTruth
    std::shared_ptr<arc_tvc_msgs::msg::PlantTruth_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const PlantTruth_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->fx != other.fx) {
      return false;
    }
    if (this->fy != other.fy) {
      return false;
    }
    if (this->fz != other.fz) {
      return false;
    }
    if (this->slip_angle != other.slip_angle) {
      return false;
    }
    if (this->slip_ratio != other.slip_ratio) {
      return false;
    }
    if (this->camber != other.camber) {
      return false;
    }
    if (this->roll != other.roll) {
      return false;
    }
    if (this->roll_rate != other.roll_rate) {
      return false;
    }
    if (this->motor_torque != other.motor_torque) {
      return false;
    }
    if (this->motor_torque_limit != other.motor_torque_limit) {
      return false;
    }
    if (this->delta_cmd != other.delta_cmd) {
      return false;
    }
    if (this->gamma_cmd != other.gamma_cmd) {
      return false;
    }
    if (this->torque_cmd != other.torque_cmd) {
      return false;
    }
    return true;
  }
  bool operator!=(const PlantTruth_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct PlantTruth_

// alias to use template instance with default allocator
using PlantTruth =
  arc_tvc_msgs::msg::PlantTruth_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__PLANT_TRUTH__STRUCT_HPP_
