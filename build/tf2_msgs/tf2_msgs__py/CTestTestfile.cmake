# CMake generated Testfile for 
# Source directory: /work/main/build/tf2_msgs/tf2_msgs__py
# Build directory: /work/main/build/tf2_msgs/tf2_msgs__py
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
