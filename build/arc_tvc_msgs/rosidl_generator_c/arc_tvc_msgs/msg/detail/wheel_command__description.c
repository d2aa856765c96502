// generated from rosidl_generator_c/resource/idl__description.c.em
// with input from arc_tvc_msgs:msg/WheelCommand.idl
// generated code does not contain a copyright notice

#include "arc_tvc_msgs/msg/detail/wheel_command__functions.h"

ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_type_hash_t *
arc_tvc_msgs__msg__WheelCommand__get_type_hash(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_type_hash_t hash = {1, {
      0xfe, 0xed, 0x7d, 0x04, 0x15, 0x64, 0x6a, 0xfe,
      0xd8, 0x53, 0x19, 0xe9, 0x40, 0x36, 0xaf, 0xeb,
      0xd2, 0xab, 0x94, 0xae, 0x68, 0x48, 0xb6, 0xed,
      0xeb, 0x8c, 0x96, 0x7e, 0xf9, 0x81, 0xde, 0xf9,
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

static char arc_tvc_msgs__msg__WheelCommand__TYPE_NAME[] = "arc_tvc_msgs/msg/WheelCommand";
static char builtin_interfaces__msg__Time__TYPE_NAME[] = "builtin_interfaces/msg/Time";
static char std_msgs__msg__Header__TYPE_NAME[] = "std_msgs/msg/Header";

// Define type names, field names, and default values
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__header[] = "header";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__torque[] = "torque";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx[] = "fx";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__mode[] = "mode";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__stability_index[] = "stability_index";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__delta_mz[] = "delta_mz";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__mz_achieved[] = "mz_achieved";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx_demand[] = "fx_demand";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx_achieved[] = "fx_achieved";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__saturated[] = "saturated";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__failed[] = "failed";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__equality_relaxed[] = "equality_relaxed";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fallback[] = "fallback";
static char arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__solver_status[] = "solver_status";

static rosidl_runtime_c__type_description__Field arc_tvc_msgs__msg__WheelCommand__FIELDS[] = {
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__header, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_NESTED_TYPE,
      0,
      0,
      {std_msgs__msg__Header__TYPE_NAME, 19, 19},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__torque, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx, 2, 2},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__mode, 4, 4},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_UINT8,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__stability_index, 15, 15},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__delta_mz, 8, 8},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__mz_achieved, 11, 11},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx_demand, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fx_achieved, 11, 11},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__saturated, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_BOOLEAN_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__failed, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_BOOLEAN_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__equality_relaxed, 16, 16},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_BOOLEAN,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__fallback, 8, 8},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_BOOLEAN,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__WheelCommand__FIELD_NAME__solver_status, 13, 13},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_STRING,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
};

static rosidl_runtime_c__type_description__IndividualTypeDescription arc_tvc_msgs__msg__WheelCommand__REFERENCED_TYPE_DESCRIPTIONS[] = {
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
arc_tvc_msgs__msg__WheelCommand__get_type_description(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static bool constructed = false;
  static const rosidl_runtime_c__type_description__TypeDescription description = {
    {
      {arc_tvc_msgs__msg__WheelCommand__TYPE_NAME, 29, 29},
      {arc_tvc_msgs__msg__WheelCommand__FIELDS, 14, 14},
    },
    {arc_tvc_msgs__msg__WheelCommand__REFERENCED_TYPE_DESCRIPTIONS, 2, 2},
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
  "# Per-wheel in-wheel-motor command from the allocator. Arrays in wheel order FL, FR, RL, RR.\n"
  "# header.stamp: the control period this command is for; header.frame_id: base_link.\n"
  "std_msgs/Header header\n"
  "\n"
  "uint8 MODE_NORMAL = 1        # Mode I: force and yaw moment as equalities\n"
  "uint8 MODE_APPROACHING = 2   # Mode II: yaw moment equality, force soft\n"
  "uint8 MODE_LIMIT = 3         # Mode III: both soft\n"
  "\n"
  "# Motor torque command [N*m], positive = driving forward.\n"
  "float64[4] torque\n"
  "# Longitudinal tire force the torque is meant to produce, wheel frame [N].\n"
  "float64[4] fx\n"
  "# Allocation mode selected from the stability index and saturation (MODE_* above); a failed\n"
  "# QP is flagged by `fallback`, not by the mode.\n"
  "uint8 mode\n"
  "# Phase-plane stability index of eq. 27 [-].\n"
  "float64 stability_index\n"
  "# Yaw moment demanded and achieved by the longitudinal forces [N*m], CCW positive.\n"
  "float64 delta_mz\n"
  "float64 mz_achieved\n"
  "# Longitudinal force demanded and achieved along body x [N].\n"
  "float64 fx_demand\n"
  "float64 fx_achieved\n"
  "# Tire at its friction limit (saturation flag of section 3.2.1).\n"
  "bool[4] saturated\n"
  "# Motor marked failed (bounded to zero torque).\n"
  "bool[4] failed\n"
  "# True when the mode's equalities could not be met inside the bounds and were solved soft.\n"
  "bool equality_relaxed\n"
  "# True when the QP failed and the fallback allocation was sent.\n"
  "bool fallback\n"
  "# QP solver status ('solved', 'max_iter', ...; 'interior' when no bound was active).\n"
  "string solver_status";

static char msg_encoding[] = "msg";

// Define all individual source functions

const rosidl_runtime_c__type_description__TypeSource *
arc_tvc_msgs__msg__WheelCommand__get_individual_type_description_source(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static const rosidl_runtime_c__type_description__TypeSource source = {
    {arc_tvc_msgs__msg__WheelCommand__TYPE_NAME, 29, 29},
    {msg_encoding, 3, 3},
    {toplevel_type_raw_source, 1446, 1446},
  };
  return &source;
}

const rosidl_runtime_c__type_description__TypeSource__Sequence *
arc_tvc_msgs__msg__WheelCommand__get_type_description_sources(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_runtime_c__type_description__TypeSource sources[3];
  static const rosidl_runtime_c__type_description__TypeSource__Sequence source_sequence = {sources, 3, 3};
  static bool constructed = false;
  if (!constructed) {
    sources[0] = *arc_tvc_msgs__msg__WheelCommand__get_individual_type_description_source(NULL),
    sources[1] = *builtin_interfaces__msg__Time__get_individual_type_description_source(NULL);
    sources[2] = *std_msgs__msg__Header__get_individual_type_description_source(NULL);
    constructed = true;
  }
  return &source_sequence;
}
