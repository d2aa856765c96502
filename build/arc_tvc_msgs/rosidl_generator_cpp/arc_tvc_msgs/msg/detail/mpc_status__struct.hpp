// generated from rosidl_generator_cpp/resource/idl__struct.hpp.em
// with input from arc_tvc_msgs:msg/MpcStatus.idl
// generated code does not contain a copyright notice

// IWYU pragma: private, include "arc_tvc_msgs/msg/mpc_status.hpp"


#ifndef ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_HPP_
#define ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_HPP_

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
// Member 'predicted_path'
#include "nav_msgs/msg/detail/path__struct.hpp"

#ifndef _WIN32
# define DEPRECATED__arc_tvc_msgs__msg__MpcStatus __attribute__((deprecated))
#else
# define DEPRECATED__arc_tvc_msgs__msg__MpcStatus __declspec(deprecated)
#endif

namespace arc_tvc_msgs
{

namespace msg
{

// message struct
template<class ContainerAllocator>
struct MpcStatus_
{
  using Type = MpcStatus_<ContainerAllocator>;

  explicit MpcStatus_(rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_init),
    predicted_path(_init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->config = "";
      this->solver_status = "";
      this->solved = false;
      this->fallback = false;
      this->iterations = 0l;
      this->solve_time = 0.0;
      this->slack = 0.0;
      this->beta_bound = 0.0;
      this->e_y = 0.0;
      this->e_psi = 0.0;
    }
  }

  explicit MpcStatus_(const ContainerAllocator & _alloc, rosidl_runtime_cpp::MessageInitialization _init = rosidl_runtime_cpp::MessageInitialization::ALL)
  : header(_alloc, _init),
    config(_alloc),
    solver_status(_alloc),
    predicted_path(_alloc, _init)
  {
    if (rosidl_runtime_cpp::MessageInitialization::ALL == _init ||
      rosidl_runtime_cpp::MessageInitialization::ZERO == _init)
    {
      this->config = "";
      this->solver_status = "";
      this->solved = false;
      this->fallback = false;
      this->iterations = 0l;
      this->solve_time = 0.0;
      this->slack = 0.0;
      this->beta_bound = 0.0;
      this->e_y = 0.0;
      this->e_psi = 0.0;
    }
  }

  // field types and members
  using _header_type =
    std_msgs::msg::Header_<ContainerAllocator>;
  _header_type header;
  using _config_type =
    std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>>;
  _config_type config;
  using _solver_status_type =
    std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>>;
  _solver_status_type solver_status;
  using _solved_type =
    bool;
  _solved_type solved;
  using _fallback_type =
    bool;
  _fallback_type fallback;
  using _iterations_type =
    int32_t;
  _iterations_type iterations;
  using _solve_time_type =
    double;
  _solve_time_type solve_time;
  using _slack_type =
    double;
  _slack_type slack;
  using _beta_bound_type =
    double;
  _beta_bound_type beta_bound;
  using _e_y_type =
    double;
  _e_y_type e_y;
  using _e_psi_type =
    double;
  _e_psi_type e_psi;
  using _predicted_path_type =
    nav_msgs::msg::Path_<ContainerAllocator>;
  _predicted_path_type predicted_path;
  using _predicted_beta_type =
    std::vector<double, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<double>>;
  _predicted_beta_type predicted_beta;
  using _predicted_r_type =
    std::vector<double, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<double>>;
  _predicted_r_type predicted_r;

  // setters for named parameter idiom
  Type & set__header(
    const std_msgs::msg::Header_<ContainerAllocator> & _arg)
  {
    this->header = _arg;
    return *this;
  }
  Type & set__config(
    const std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>> & _arg)
  {
    this->config = _arg;
    return *this;
  }
  Type & set__solver_status(
    const std::basic_string<char, std::char_traits<char>, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<char>> & _arg)
  {
    this->solver_status = _arg;
    return *this;
  }
  Type & set__solved(
    const bool & _arg)
  {
    this->solved = _arg;
    return *this;
  }
  Type & set__fallback(
    const bool & _arg)
  {
    this->fallback = _arg;
    return *this;
  }
  Type & set__iterations(
    const int32_t & _arg)
  {
    this->iterations = _arg;
    return *this;
  }
  Type & set__solve_time(
    const double & _arg)
  {
    this->solve_time = _arg;
    return *this;
  }
  Type & set__slack(
    const double & _arg)
  {
    this->slack = _arg;
    return *this;
  }
  Type & set__beta_bound(
    const double & _arg)
  {
    this->beta_bound = _arg;
    return *this;
  }
  Type & set__e_y(
    const double & _arg)
  {
    this->e_y = _arg;
    return *this;
  }
  Type & set__e_psi(
    const double & _arg)
  {
    this->e_psi = _arg;
    return *this;
  }
  Type & set__predicted_path(
    const nav_msgs::msg::Path_<ContainerAllocator> & _arg)
  {
    this->predicted_path = _arg;
    return *this;
  }
  Type & set__predicted_beta(
    const std::vector<double, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<double>> & _arg)
  {
    this->predicted_beta = _arg;
    return *this;
  }
  Type & set__predicted_r(
    const std::vector<double, typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<double>> & _arg)
  {
    this->predicted_r = _arg;
    return *this;
  }

  // constant declarations

  // pointer types
  using RawPtr =
    arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> *;
  using ConstRawPtr =
    const arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> *;
  using SharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>>;
  using ConstSharedPtr =
    std::shared_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> const>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>>>
  using UniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>, Deleter>;

  using UniquePtr = UniquePtrWithDeleter<>;

  template<typename Deleter = std::default_delete<
      arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>>>
  using ConstUniquePtrWithDeleter =
    std::unique_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> const, Deleter>;
  using ConstUniquePtr = ConstUniquePtrWithDeleter<>;

  using WeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>>;
  using ConstWeakPtr =
    std::weak_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> const>;

  // pointer types similar to ROS 1, use SharedPtr / ConstSharedPtr instead
  // NOTE: Can't use 'using' here because GNU C++ can't parse attributes properly
  typedef DEPRECATED__arc_tvc_msgs__msg__MpcStatus
    std::shared_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator>>
    Ptr;
  typedef DEPRECATED__arc_tvc_msgs__msg__MpcStatus
    std::shared_ptr<arc_tvc_msgs::msg::MpcStatus_<ContainerAllocator> const>
    ConstPtr;

  // comparison operators
  bool operator==(const MpcStatus_ & other) const
  {
    if (this->header != other.header) {
      return false;
    }
    if (this->config != other.config) {
      return false;
    }
    if (this->solver_status != other.solver_status) {
      return false;
    }
    if (this->solved != other.solved) {
      return false;
    }
    if (this->fallback != other.fallback) {
      return false;
    }
    if (this->iterations != other.iterations) {
      return false;
    }
    if (this->solve_time != other.solve_time) {
      return false;
    }
    if (this->slack != other.slack) {
      return false;
    }
    if (this->beta_bound != other.beta_bound) {
      return false;
    }
    if (this->e_y != other.e_y) {
      return false;
    }
    if (this->e_psi != other.e_psi) {
      return false;
    }
    if (this->predicted_path != other.predicted_path) {
      return false;
    }
    if (this->predicted_beta != other.predicted_beta) {
      return false;
    }
    if (this->predicted_r != other.predicted_r) {
      return false;
    }
    return true;
  }
  bool operator!=(const MpcStatus_ & other) const
  {
    return !this->operator==(other);
  }
};  // struct MpcStatus_

// alias to use template instance with default allocator
using MpcStatus =
  arc_tvc_msgs::msg::MpcStatus_<std::allocator<void>>;

// constant definitions

}  // namespace msg

}  // namespace arc_tvc_msgs

#endif  // ARC_TVC_MSGS__MSG__DETAIL__MPC_STATUS__STRUCT_HPP_
