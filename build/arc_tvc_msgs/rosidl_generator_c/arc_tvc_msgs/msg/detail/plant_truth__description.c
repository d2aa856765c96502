// generated from rosidl_generator_c/resource/idl__description.c.em
// with input from arc_tvc_msgs:msg/PlantTruth.idl
// generated code does not contain a copyright notice

#include "arc_tvc_msgs/msg/detail/plant_truth__functions.h"

ROSIDL_GENERATOR_C_PUBLIC_arc_tvc_msgs
const rosidl_type_hash_t *
arc_tvc_msgs__msg__PlantTruth__get_type_hash(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_type_hash_t hash = {1, {
      0xca, 0x84, 0x72, 0x86, 0x9a, 0xbb, 0x59, 0x39,
      0x34, 0xbd, 0x58, 0xcd, 0xfa, 0xce, 0xc1, 0xd2,
      0x5d, 0xba, 0x74, 0x84, 0x02, 0x5a, 0x92, 0x33,
      0x2e, 0xdb, 0x38, 0x81, 0x80, 0xb0, 0xcf, 0x3a,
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

static char arc_tvc_msgs__msg__PlantTruth__TYPE_NAME[] = "arc_tvc_msgs/msg/PlantTruth";
static char builtin_interfaces__msg__Time__TYPE_NAME[] = "builtin_interfaces/msg/Time";
static char std_msgs__msg__Header__TYPE_NAME[] = "std_msgs/msg/Header";

// Define type names, field names, and default values
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__header[] = "header";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fx[] = "fx";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fy[] = "fy";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fz[] = "fz";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__slip_angle[] = "slip_angle";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__slip_ratio[] = "slip_ratio";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__camber[] = "camber";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__roll[] = "roll";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__roll_rate[] = "roll_rate";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__motor_torque[] = "motor_torque";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__motor_torque_limit[] = "motor_torque_limit";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__delta_cmd[] = "delta_cmd";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__gamma_cmd[] = "gamma_cmd";
static char arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__torque_cmd[] = "torque_cmd";

static rosidl_runtime_c__type_description__Field arc_tvc_msgs__msg__PlantTruth__FIELDS[] = {
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__header, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_NESTED_TYPE,
      0,
      0,
      {std_msgs__msg__Header__TYPE_NAME, 19, 19},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fx, 2, 2},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fy, 2, 2},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__fz, 2, 2},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__slip_angle, 10, 10},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__slip_ratio, 10, 10},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__camber, 6, 6},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__roll, 4, 4},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__roll_rate, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__motor_torque, 12, 12},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__motor_torque_limit, 18, 18},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__delta_cmd, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__gamma_cmd, 9, 9},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE,
      0,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
  {
    {arc_tvc_msgs__msg__PlantTruth__FIELD_NAME__torque_cmd, 10, 10},
    {
      rosidl_runtime_c__type_description__FieldType__FIELD_TYPE_DOUBLE_ARRAY,
      4,
      0,
      {NULL, 0, 0},
    },
    {NULL, 0, 0},
  },
};

static rosidl_runtime_c__type_description__IndividualTypeDescription arc_tvc_msgs__msg__PlantTruth__REFERENCED_TYPE_DESCRIPTIONS[] = {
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
arc_tvc_msgs__msg__PlantTruth__get_type_description(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static bool constructed = false;
  static const rosidl_runtime_c__type_description__TypeDescription description = {
    {
      {arc_tvc_msgs__msg__PlantTruth__TYPE_NAME, 27, 27},
      {arc_tvc_msgs__msg__PlantTruth__FIELDS, 14, 14},
    },
    {arc_tvc_msgs__msg__PlantTruth__REFERENCED_TYPE_DESCRIPTIONS, 2, 2},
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
  "# Plant-truth quantities of the simulator, for logging and analysis only (topic vehicle/truth).\n"
  "# Controllers must not use them: a car cannot measure them.\n"
  "# header.stamp: the simulation time of the VehicleState it belongs to; header.frame_id: base_link.\n"
  "# Arrays in wheel order FL, FR, RL, RR; tire forces in each wheel's own frame.\n"
  "std_msgs/Header header\n"
  "# Longitudinal and lateral tire forces [N] and vertical loads [N].\n"
  "float64[4] fx\n"
  "float64[4] fy\n"
  "float64[4] fz\n"
  "# Slip angle [rad] (ISO: positive when the contact point moves to the left of the wheel\n"
  "# heading) and longitudinal slip ratio [-].\n"
  "float64[4] slip_angle\n"
  "float64[4] slip_ratio\n"
  "# Wheel inclination (camber) angle [rad], ISO sign.\n"
  "float64[4] camber\n"
  "# Body roll angle [rad] and rate [rad/s], positive = right side down.\n"
  "float64 roll\n"
  "float64 roll_rate\n"
  "# Motor torque delivered [N*m] and the envelope limit at the current speed [N*m].\n"
  "float64[4] motor_torque\n"
  "float64[4] motor_torque_limit\n"
  "# The commands the plant applies over the tick that starts here, after amplitude clipping,\n"
  "# the motor envelope and actuator faults: steer [rad], camber [rad], motor torques [N*m].\n"
  "float64 delta_cmd\n"
  "float64 gamma_cmd\n"
  "float64[4] torque_cmd";

static char msg_encoding[] = "msg";

// Define all individual source functions

const rosidl_runtime_c__type_description__TypeSource *
arc_tvc_msgs__msg__PlantTruth__get_individual_type_description_source(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static const rosidl_runtime_c__type_description__TypeSource source = {
    {arc_tvc_msgs__msg__PlantTruth__TYPE_NAME, 27, 27},
    {msg_encoding, 3, 3},
    {toplevel_type_raw_source, 1188, 1188},
  };
  return &source;
}

const rosidl_runtime_c__type_description__TypeSource__Sequence *
arc_tvc_msgs__msg__PlantTruth__get_type_description_sources(
  const rosidl_message_type_support_t * type_support)
{
  (void)type_support;
  static rosidl_runtime_c__type_description__TypeSource sources[3];
  static const rosidl_runtime_c__type_description__TypeSource__Sequence source_sequence = {sources, 3, 3};
  static bool constructed = false;
  if (!constructed) {
    sources[0] = *arc_tvc_msgs__msg__PlantTruth__get_individual_type_description_source(NULL),
    sources[1] = *builtin_interfaces__msg__Time__get_individual_type_description_source(NULL);
    sources[2] = *std_msgs__msg__Header__get_individual_type_description_source(NULL);
    constructed = true;
  }
  return &source_sequence;
}
