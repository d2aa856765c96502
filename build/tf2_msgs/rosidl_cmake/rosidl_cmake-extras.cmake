# generated from rosidl_cmake/cmake/rosidl_cmake-extras.cmake.in

set(tf2_msgs_IDL_FILES "msg/TF2Error.idl;msg/TFMessage.idl;srv/FrameGraph.idl;action/LookupTransform.idl")
set(tf2_msgs_INTERFACE_FILES "msg/TF2Error.msg;msg/TFMessage.msg;srv/FrameGraph.srv;action/LookupTransform.action")
