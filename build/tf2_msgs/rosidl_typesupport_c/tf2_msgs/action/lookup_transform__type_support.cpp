// generated from rosidl_typesupport_c/resource/idl__type_support.cpp.em
// with input from tf2_msgs:action/LookupTransform.idl
// generated code does not contain a copyright notice

#include "cstddef"
#include "rosidl_runtime_c/message_type_support_struct.h"
#include "tf2_msgs/action/detail/lookup_transform__struct.h"
#include "tf2_msgs/action/detail/lookup_transform__type_support.h"
#include "tf2_msgs/action/detail/lookup_transform__functions.h"
#include "rosidl_typesupport_c/identifier.h"
#include "rosidl_typesupport_c/message_type_support_dispatch.h"
#include "rosidl_typesupport_c/type_support_map.h"
#include "rosidl_typesupport_c/visibility_control.h"
#include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_Goal_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_Goal_type_support_ids_t;

static const _LookupTransform_Goal_type_support_ids_t _LookupTransform_Goal_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_Goal_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_Goal_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_Goal_type_support_symbol_names_t _LookupTransform_Goal_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_Goal)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_Goal)),
  }
};

typedef struct _LookupTransform_Goal_type_support_data_t
{
  void * data[2];
} _LookupTransform_Goal_type_support_data_t;

static _LookupTransform_Goal_type_support_data_t _LookupTransform_Goal_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_Goal_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_Goal_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_Goal_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_Goal_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_Goal_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_Goal_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_Goal__get_type_hash,
  &tf2_msgs__action__LookupTransform_Goal__get_type_description,
  &tf2_msgs__action__LookupTransform_Goal__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_Goal)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_Goal_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_Result_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_Result_type_support_ids_t;

static const _LookupTransform_Result_type_support_ids_t _LookupTransform_Result_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_Result_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_Result_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_Result_type_support_symbol_names_t _LookupTransform_Result_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_Result)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_Result)),
  }
};

typedef struct _LookupTransform_Result_type_support_data_t
{
  void * data[2];
} _LookupTransform_Result_type_support_data_t;

static _LookupTransform_Result_type_support_data_t _LookupTransform_Result_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_Result_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_Result_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_Result_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_Result_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_Result_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_Result_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_Result__get_type_hash,
  &tf2_msgs__action__LookupTransform_Result__get_type_description,
  &tf2_msgs__action__LookupTransform_Result__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_Result)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_Result_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_Feedback_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_Feedback_type_support_ids_t;

static const _LookupTransform_Feedback_type_support_ids_t _LookupTransform_Feedback_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_Feedback_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_Feedback_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_Feedback_type_support_symbol_names_t _LookupTransform_Feedback_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_Feedback)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_Feedback)),
  }
};

typedef struct _LookupTransform_Feedback_type_support_data_t
{
  void * data[2];
} _LookupTransform_Feedback_type_support_data_t;

static _LookupTransform_Feedback_type_support_data_t _LookupTransform_Feedback_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_Feedback_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_Feedback_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_Feedback_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_Feedback_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_Feedback_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_Feedback_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_Feedback__get_type_hash,
  &tf2_msgs__action__LookupTransform_Feedback__get_type_description,
  &tf2_msgs__action__LookupTransform_Feedback__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_Feedback)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_Feedback_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_SendGoal_Request_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_SendGoal_Request_type_support_ids_t;

static const _LookupTransform_SendGoal_Request_type_support_ids_t _LookupTransform_SendGoal_Request_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_SendGoal_Request_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_SendGoal_Request_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_SendGoal_Request_type_support_symbol_names_t _LookupTransform_SendGoal_Request_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_SendGoal_Request)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_SendGoal_Request)),
  }
};

typedef struct _LookupTransform_SendGoal_Request_type_support_data_t
{
  void * data[2];
} _LookupTransform_SendGoal_Request_type_support_data_t;

static _LookupTransform_SendGoal_Request_type_support_data_t _LookupTransform_SendGoal_Request_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_SendGoal_Request_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_SendGoal_Request_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_SendGoal_Request_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_SendGoal_Request_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_SendGoal_Request_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_SendGoal_Request_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_SendGoal_Request__get_type_hash,
  &tf2_msgs__action__LookupTransform_SendGoal_Request__get_type_description,
  &tf2_msgs__action__LookupTransform_SendGoal_Request__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_SendGoal_Request)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_SendGoal_Request_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_SendGoal_Response_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_SendGoal_Response_type_support_ids_t;

static const _LookupTransform_SendGoal_Response_type_support_ids_t _LookupTransform_SendGoal_Response_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_SendGoal_Response_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_SendGoal_Response_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_SendGoal_Response_type_support_symbol_names_t _LookupTransform_SendGoal_Response_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_SendGoal_Response)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_SendGoal_Response)),
  }
};

typedef struct _LookupTransform_SendGoal_Response_type_support_data_t
{
  void * data[2];
} _LookupTransform_SendGoal_Response_type_support_data_t;

static _LookupTransform_SendGoal_Response_type_support_data_t _LookupTransform_SendGoal_Response_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_SendGoal_Response_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_SendGoal_Response_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_SendGoal_Response_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_SendGoal_Response_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_SendGoal_Response_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_SendGoal_Response_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_SendGoal_Response__get_type_hash,
  &tf2_msgs__action__LookupTransform_SendGoal_Response__get_type_description,
  &tf2_msgs__action__LookupTransform_SendGoal_Response__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_SendGoal_Response)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_SendGoal_Response_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_SendGoal_Event_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_SendGoal_Event_type_support_ids_t;

static const _LookupTransform_SendGoal_Event_type_support_ids_t _LookupTransform_SendGoal_Event_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_SendGoal_Event_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_SendGoal_Event_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_SendGoal_Event_type_support_symbol_names_t _LookupTransform_SendGoal_Event_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_SendGoal_Event)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_SendGoal_Event)),
  }
};

typedef struct _LookupTransform_SendGoal_Event_type_support_data_t
{
  void * data[2];
} _LookupTransform_SendGoal_Event_type_support_data_t;

static _LookupTransform_SendGoal_Event_type_support_data_t _LookupTransform_SendGoal_Event_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_SendGoal_Event_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_SendGoal_Event_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_SendGoal_Event_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_SendGoal_Event_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_SendGoal_Event_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_SendGoal_Event_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_SendGoal_Event__get_type_hash,
  &tf2_msgs__action__LookupTransform_SendGoal_Event__get_type_description,
  &tf2_msgs__action__LookupTransform_SendGoal_Event__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_SendGoal_Event)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_SendGoal_Event_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
#include "rosidl_runtime_c/service_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
#include "rosidl_typesupport_c/service_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"
#include "service_msgs/msg/service_event_info.h"
#include "builtin_interfaces/msg/time.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{
typedef struct _LookupTransform_SendGoal_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_SendGoal_type_support_ids_t;

static const _LookupTransform_SendGoal_type_support_ids_t _LookupTransform_SendGoal_service_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_SendGoal_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_SendGoal_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_SendGoal_type_support_symbol_names_t _LookupTransform_SendGoal_service_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_SendGoal)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_SendGoal)),
  }
};

typedef struct _LookupTransform_SendGoal_type_support_data_t
{
  void * data[2];
} _LookupTransform_SendGoal_type_support_data_t;

static _LookupTransform_SendGoal_type_support_data_t _LookupTransform_SendGoal_service_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_SendGoal_service_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_SendGoal_service_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_SendGoal_service_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_SendGoal_service_typesupport_data.data[0],
};

static const rosidl_service_type_support_t LookupTransform_SendGoal_service_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_SendGoal_service_typesupport_map),
  rosidl_typesupport_c__get_service_typesupport_handle_function,
  &LookupTransform_SendGoal_Request_message_type_support_handle,
  &LookupTransform_SendGoal_Response_message_type_support_handle,
  &LookupTransform_SendGoal_Event_message_type_support_handle,
  ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_CREATE_EVENT_MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c,
    tf2_msgs,
    action,
    LookupTransform_SendGoal
  ),
  ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_DESTROY_EVENT_MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c,
    tf2_msgs,
    action,
    LookupTransform_SendGoal
  ),
  &tf2_msgs__action__LookupTransform_SendGoal__get_type_hash,
  &tf2_msgs__action__LookupTransform_SendGoal__get_type_description,
  &tf2_msgs__action__LookupTransform_SendGoal__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_service_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_SendGoal)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_SendGoal_service_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_GetResult_Request_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_GetResult_Request_type_support_ids_t;

static const _LookupTransform_GetResult_Request_type_support_ids_t _LookupTransform_GetResult_Request_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_GetResult_Request_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_GetResult_Request_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_GetResult_Request_type_support_symbol_names_t _LookupTransform_GetResult_Request_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_GetResult_Request)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_GetResult_Request)),
  }
};

typedef struct _LookupTransform_GetResult_Request_type_support_data_t
{
  void * data[2];
} _LookupTransform_GetResult_Request_type_support_data_t;

static _LookupTransform_GetResult_Request_type_support_data_t _LookupTransform_GetResult_Request_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_GetResult_Request_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_GetResult_Request_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_GetResult_Request_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_GetResult_Request_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_GetResult_Request_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_GetResult_Request_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_GetResult_Request__get_type_hash,
  &tf2_msgs__action__LookupTransform_GetResult_Request__get_type_description,
  &tf2_msgs__action__LookupTransform_GetResult_Request__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_GetResult_Request)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_GetResult_Request_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_GetResult_Response_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_GetResult_Response_type_support_ids_t;

static const _LookupTransform_GetResult_Response_type_support_ids_t _LookupTransform_GetResult_Response_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_GetResult_Response_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_GetResult_Response_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_GetResult_Response_type_support_symbol_names_t _LookupTransform_GetResult_Response_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_GetResult_Response)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_GetResult_Response)),
  }
};

typedef struct _LookupTransform_GetResult_Response_type_support_data_t
{
  void * data[2];
} _LookupTransform_GetResult_Response_type_support_data_t;

static _LookupTransform_GetResult_Response_type_support_data_t _LookupTransform_GetResult_Response_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_GetResult_Response_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_GetResult_Response_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_GetResult_Response_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_GetResult_Response_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_GetResult_Response_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_GetResult_Response_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_GetResult_Response__get_type_hash,
  &tf2_msgs__action__LookupTransform_GetResult_Response__get_type_description,
  &tf2_msgs__action__LookupTransform_GetResult_Response__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_GetResult_Response)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_GetResult_Response_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_GetResult_Event_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_GetResult_Event_type_support_ids_t;

static const _LookupTransform_GetResult_Event_type_support_ids_t _LookupTransform_GetResult_Event_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_GetResult_Event_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_GetResult_Event_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_GetResult_Event_type_support_symbol_names_t _LookupTransform_GetResult_Event_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_GetResult_Event)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_GetResult_Event)),
  }
};

typedef struct _LookupTransform_GetResult_Event_type_support_data_t
{
  void * data[2];
} _LookupTransform_GetResult_Event_type_support_data_t;

static _LookupTransform_GetResult_Event_type_support_data_t _LookupTransform_GetResult_Event_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_GetResult_Event_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_GetResult_Event_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_GetResult_Event_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_GetResult_Event_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_GetResult_Event_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_GetResult_Event_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_GetResult_Event__get_type_hash,
  &tf2_msgs__action__LookupTransform_GetResult_Event__get_type_description,
  &tf2_msgs__action__LookupTransform_GetResult_Event__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_GetResult_Event)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_GetResult_Event_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/service_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/service_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"
// already included above
// #include "service_msgs/msg/service_event_info.h"
// already included above
// #include "builtin_interfaces/msg/time.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{
typedef struct _LookupTransform_GetResult_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_GetResult_type_support_ids_t;

static const _LookupTransform_GetResult_type_support_ids_t _LookupTransform_GetResult_service_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_GetResult_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_GetResult_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_GetResult_type_support_symbol_names_t _LookupTransform_GetResult_service_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_GetResult)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_GetResult)),
  }
};

typedef struct _LookupTransform_GetResult_type_support_data_t
{
  void * data[2];
} _LookupTransform_GetResult_type_support_data_t;

static _LookupTransform_GetResult_type_support_data_t _LookupTransform_GetResult_service_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_GetResult_service_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_GetResult_service_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_GetResult_service_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_GetResult_service_typesupport_data.data[0],
};

static const rosidl_service_type_support_t LookupTransform_GetResult_service_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_GetResult_service_typesupport_map),
  rosidl_typesupport_c__get_service_typesupport_handle_function,
  &LookupTransform_GetResult_Request_message_type_support_handle,
  &LookupTransform_GetResult_Response_message_type_support_handle,
  &LookupTransform_GetResult_Event_message_type_support_handle,
  ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_CREATE_EVENT_MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c,
    tf2_msgs,
    action,
    LookupTransform_GetResult
  ),
  ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_DESTROY_EVENT_MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c,
    tf2_msgs,
    action,
    LookupTransform_GetResult
  ),
  &tf2_msgs__action__LookupTransform_GetResult__get_type_hash,
  &tf2_msgs__action__LookupTransform_GetResult__get_type_description,
  &tf2_msgs__action__LookupTransform_GetResult__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_service_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_GetResult)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_GetResult_service_type_support_handle;
}

#ifdef __cplusplus
}
#endif

// already included above
// #include "cstddef"
// already included above
// #include "rosidl_runtime_c/message_type_support_struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__struct.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__functions.h"
// already included above
// #include "rosidl_typesupport_c/identifier.h"
// already included above
// #include "rosidl_typesupport_c/message_type_support_dispatch.h"
// already included above
// #include "rosidl_typesupport_c/type_support_map.h"
// already included above
// #include "rosidl_typesupport_c/visibility_control.h"
// already included above
// #include "rosidl_typesupport_interface/macros.h"

namespace tf2_msgs
{

namespace action
{

namespace rosidl_typesupport_c
{

typedef struct _LookupTransform_FeedbackMessage_type_support_ids_t
{
  const char * typesupport_identifier[2];
} _LookupTransform_FeedbackMessage_type_support_ids_t;

static const _LookupTransform_FeedbackMessage_type_support_ids_t _LookupTransform_FeedbackMessage_message_typesupport_ids = {
  {
    "rosidl_typesupport_fastrtps_c",  // ::rosidl_typesupport_fastrtps_c::typesupport_identifier,
    "rosidl_typesupport_introspection_c",  // ::rosidl_typesupport_introspection_c::typesupport_identifier,
  }
};

typedef struct _LookupTransform_FeedbackMessage_type_support_symbol_names_t
{
  const char * symbol_name[2];
} _LookupTransform_FeedbackMessage_type_support_symbol_names_t;

#define STRINGIFY_(s) #s
#define STRINGIFY(s) STRINGIFY_(s)

static const _LookupTransform_FeedbackMessage_type_support_symbol_names_t _LookupTransform_FeedbackMessage_message_typesupport_symbol_names = {
  {
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_fastrtps_c, tf2_msgs, action, LookupTransform_FeedbackMessage)),
    STRINGIFY(ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_introspection_c, tf2_msgs, action, LookupTransform_FeedbackMessage)),
  }
};

typedef struct _LookupTransform_FeedbackMessage_type_support_data_t
{
  void * data[2];
} _LookupTransform_FeedbackMessage_type_support_data_t;

static _LookupTransform_FeedbackMessage_type_support_data_t _LookupTransform_FeedbackMessage_message_typesupport_data = {
  {
    0,  // will store the shared library later
    0,  // will store the shared library later
  }
};

static const type_support_map_t _LookupTransform_FeedbackMessage_message_typesupport_map = {
  2,
  "tf2_msgs",
  &_LookupTransform_FeedbackMessage_message_typesupport_ids.typesupport_identifier[0],
  &_LookupTransform_FeedbackMessage_message_typesupport_symbol_names.symbol_name[0],
  &_LookupTransform_FeedbackMessage_message_typesupport_data.data[0],
};

static const rosidl_message_type_support_t LookupTransform_FeedbackMessage_message_type_support_handle = {
  rosidl_typesupport_c__typesupport_identifier,
  reinterpret_cast<const type_support_map_t *>(&_LookupTransform_FeedbackMessage_message_typesupport_map),
  rosidl_typesupport_c__get_message_typesupport_handle_function,
  &tf2_msgs__action__LookupTransform_FeedbackMessage__get_type_hash,
  &tf2_msgs__action__LookupTransform_FeedbackMessage__get_type_description,
  &tf2_msgs__action__LookupTransform_FeedbackMessage__get_type_description_sources,
};

}  // namespace rosidl_typesupport_c

}  // namespace action

}  // namespace tf2_msgs

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_message_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(rosidl_typesupport_c, tf2_msgs, action, LookupTransform_FeedbackMessage)() {
  return &::tf2_msgs::action::rosidl_typesupport_c::LookupTransform_FeedbackMessage_message_type_support_handle;
}

#ifdef __cplusplus
}
#endif

#include "action_msgs/msg/goal_status_array.h"
#include "action_msgs/srv/cancel_goal.h"
#include "tf2_msgs/action/lookup_transform.h"
// already included above
// #include "tf2_msgs/action/detail/lookup_transform__type_support.h"

static rosidl_action_type_support_t _tf2_msgs__action__LookupTransform__typesupport_c = {
  NULL, NULL, NULL, NULL, NULL,
  &tf2_msgs__action__LookupTransform__get_type_hash,
  &tf2_msgs__action__LookupTransform__get_type_description,
  &tf2_msgs__action__LookupTransform__get_type_description_sources,
};

#ifdef __cplusplus
extern "C"
{
#endif

const rosidl_action_type_support_t *
ROSIDL_TYPESUPPORT_INTERFACE__ACTION_SYMBOL_NAME(
  rosidl_typesupport_c, tf2_msgs, action, LookupTransform)()
{
  // Thread-safe by always writing the same values to the static struct
  _tf2_msgs__action__LookupTransform__typesupport_c.goal_service_type_support =
    ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(
    rosidl_typesupport_c, tf2_msgs, action, LookupTransform_SendGoal)();
  _tf2_msgs__action__LookupTransform__typesupport_c.result_service_type_support =
    ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(
    rosidl_typesupport_c, tf2_msgs, action, LookupTransform_GetResult)();
  _tf2_msgs__action__LookupTransform__typesupport_c.cancel_service_type_support =
    ROSIDL_TYPESUPPORT_INTERFACE__SERVICE_SYMBOL_NAME(
    rosidl_typesupport_c, action_msgs, srv, CancelGoal)();
  _tf2_msgs__action__LookupTransform__typesupport_c.feedback_message_type_support =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c, tf2_msgs, action, LookupTransform_FeedbackMessage)();
  _tf2_msgs__action__LookupTransform__typesupport_c.status_message_type_support =
    ROSIDL_TYPESUPPORT_INTERFACE__MESSAGE_SYMBOL_NAME(
    rosidl_typesupport_c, action_msgs, msg, GoalStatusArray)();

  return &_tf2_msgs__action__LookupTransform__typesupport_c;
}

#ifdef __cplusplus
}
#endif
