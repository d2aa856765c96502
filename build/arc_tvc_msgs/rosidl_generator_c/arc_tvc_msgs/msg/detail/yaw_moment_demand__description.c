// generated from rosidl_generator_c/resource/idl__description.c.em
// with input from arc_tvc_msgs:msg/YawMomentDemand.idl
// generated code does not contain a copyright notice

#include "arc_tvc_msgs/msg/detail/yaw_moment_demand__functions.h"

ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_type_hash_t *
arc_tvc_msgs__msg__YawMomentDemand__get_type_hash(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_type_hash_t hash = {1, {
      0x43, 0xb5, 0x95, 0xe4, 0xb2, 0x4a, 0xe3, 0xbc,
      0xd0, 0x3b, 0xb4, 0xe4, 0x4e, 0x6e, 0xca, 0xdd,
      0xda, 0x14, 0x83, 0x4d, 0x1f, 0xa8, 0xb6, 0x10,
      0xc6, 0x03, 0x69, 0x0d, 0x86, 0x51, 0xe8, 0x4d,
    }};
  return &hash;
}

#include <assert.h>
#include <string.h>

// Include directives for referenced types
#include "builtin_interfaces/msg/detail/time__functions.h"
#include "std_msgs/msg/detail/header__functions.h"

// Hashes for external referenced types
#ifndef NDEBUG
static const rosidl_type_hash_t builtin_interfaces__msg__Time__EXPECTED_HASH = {1, {
    0xb1, 0x06, 0x23, 0x5e, 0x25, 0xa4, 0xc5, 0xed,
    0x35, 0x09, 0x8a, 0xa0, 0xa6, 0x1a, 0x3e, 0xe9,
    0xc9, 0xb1, 0x8d, 0x19, 0x7f, 0x39, 0x8b, 0x0e,
    0x42, 0x06, 0xce, 0xa9, 0xac, 0xf9, 0xc1, 0x97,
  }};
static const rosidl_type_hash_t std_msgs__msg__Header__EXPECTED_HASH = {1, {
    0xf4, 0x9f, 0xb3, 0xae, 0x2c, 0xf0, 0x70, 0xf7,
    0x93, 0x64, 0x5f, 0xf7, 0x49, 0x68, 0x3a, 0xc6,
    0xb0, 0x62, 0x03, 0xe4, 0x1c, 0x89, 0x1e, 0x17,
    0x70, 0x1b, 0x1c, 0xb5, 0x97, 0xce, 0x6a, 0x01,
  }};
#endif

static char arc_tvc_msgs__msg__YawMomentDemand__TYPE_NAME[] = "arc_tvc_msgs/msg/YawMomentDemand";
static char builtin_interfaces__msg__Time__TYPE_NAME[] = "builtin_interfaces/msg/Time";
static char std_msgs__msg__Header__TYPE_NAME[] = "std_msgs/msg/Header";

// Define type names, field names, and default values
static char arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__header[] = "header";
static char arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__delta_mz[] = "delta_mz";
static char arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__fx_demand[] = "fx_demand";

static rosidl_runtime_c__type_description__Field arc_tvc_msgs__msg__YawMomentDemand__FIELDS[] = {
  {
    {arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__header, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_NESTED_TYPE,
      0,
      0,
      {std_msgs__msg__Header__TYPE_NAME, 19, 19},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__delta_mz, 8, 8},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__YawMomentDemand__FIELD_NAME__fx_demand, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
};

static rosidl_runtime_c__type_description__IndividualTypeDescription arc_tvc_msgs__msg__YawMomentDemand__REFERENCED_TYPE_DESCRIPTIONS[] = {
  {
    {builtin_interfaces__msg__Time__TYPE_NAME, 27, 27},
    {NULL, 0, 0},
  },
  {
    {std_msgs__msg__Header__TYPE_NAME, 19, 19},
    {NULL, 0, 0},
  },
};

const rosidl_runtime_c__type_description__TypeDescription *
arc_tvc_msgs__msg__YawMomentDemand__get_type_description(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static bool constructed = false;
  static const rosidl_runtime_c__type_description__TypeDescription description = {
    {
      {arc_tvc_msgs__msg__YawMomentDemand__TYPE_NAME, 32, 32},
      {arc_tvc_msgs__msg__YawMomentDemand__FIELDS, 3, 3},
    },
    {arc_tvc_msgs__msg__YawMomentDemand__REFERENCED_TYPE_DESCRIPTIONS, 2, 2},
  };
  if (!constructed) {
    assert(0 == memcmp(&builtin_interfaces__msg__Time__EXPECTED_HASH, builtin_interfaces__msg__Time__get_type_hash(NULL), sizeof(rosidl_type_hash_t)));
    description.referenced_type_descriptions.data[0].fields = builtin_interfaces__msg__Time__get_type_description(NULL)->type_description.fields;
    assert(0 == memcmp(&std_msgs__msg__Header__EXPECTED_HASH, std_msgs__msg__Header__get_type_hash(NULL), sizeof(rosidl_type_hash_t)));
    description.referenced_type_descriptions.data[1].fields = std_msgs__msg__Header__get_type_description(NULL)->type_description.fields;
    constructed = true;
  }
  return &description;
}

static char toplevel_type_raw_source[] =
  "# Upper-level demand to the torque allocator.\n"
  "# header.stamp: the control period this demand is for; header.frame_id: base_link.\n"
  "std_msgs/Header header\n"
  "\n"
  "# Corrective yaw moment about z [N*m], positive = counter-clockwise seen from above.\n"
  "float64 delta_mz\n"
  "# Total longitudinal force demand along body x [N] (speed control), positive = forward.\n"
  "float64 fx_demand";

static char msg_encoding[] = "msg";

// Define all individual source functions

const rosidl_runtime_c__type_description__TypeSource *
arc_tvc_msgs__msg__YawMomentDemand__get_individual_type_description_source(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static const rosidl_runtime_c__type_description__TypeSource source = {
    {arc_tvc_msgs__msg__YawMomentDemand__TYPE_NAME, 32, 32},
    {msg_encoding, 3, 3},
    {toplevel_type_raw_source, 361, 361},
  };
  return &source;
}

const rosidl_runtime_c__type_description__TypeSource__Sequence *
arc_tvc_msgs__msg__YawMomentDemand__get_type_description_sources(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_runtime_c__type_description__TypeSource sources[3];
  static const rosidl_runtime_c__type_description__TypeSource__Sequence source_sequence = {sources, 3, 3};
  static bool constructed = false;
  if (!constructed) {
    sources[0] = *arc_tvc_msgs__msg__YawMomentDemand__get_individual_type_description_source(NULL),
    sources[1] = *builtin_interfaces__msg__Time__get_individual_type_description_source(NULL);
    sources[2] = *std_msgs__msg__Header__get_individual_type_description_source(NULL);
    constructed = true;
  }
  return &source_sequence;
}
