#----------------------------------------------------------------
# Generated CMake target import file.
#----------------------------------------------------------------

# Commands may need to know the format version.
set(CMAKE_IMPORT_FILE_VERSION 1)

# Import target "arc_tvc_msgs::arc_tvc_msgs__rosidl_generator_c" for configuration ""
set_property(TARGET arc_tvc_msgs::arc_tvc_msgs__rosidl_generator_c APPEND PROPERTY IMPORTED_CONFIGURATIONS NOCONFIG)
set_target_properties(arc_tvc_msgs::arc_tvc_msgs__rosidl_generator_c PROPERTIES
  IMPORTED_LOCATION_NOCONFIG "${_IMPORT_PREFIX}/lib/libarc_tvc_msgs__rosidl_generator_c.so"
  IMPORTED_SONAME_NOCONFIG "libarc_tvc_msgs__rosidl_generator_c.so"
  )

list(APPEND _cmake_import_check_targets arc_tvc_msgs::arc_tvc_msgs__rosidl_generator_c )
list(APPEND _cmake_import_check_files_for_arc_tvc_msgs::arc_tvc_msgs__rosidl_generator_c "${_IMPORT_PREFIX}/lib/libarc_tvc_msgs__rosidl_generator_c.so" )

# Commands beyond this point should not need to know the version.
set(CMAKE_IMPORT_FILE_VERSION)
