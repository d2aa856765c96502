# CMake generated Testfile for 
# Source directory: /work/main/ros_ws/compat/tf2_msgs
# Build directory: /work/main/build/tf2_msgs
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("tf2_msgs__py")
