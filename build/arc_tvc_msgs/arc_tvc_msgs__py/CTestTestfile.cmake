# CMake generated Testfile for 
# Source directory: /work/main/build/arc_tvc_msgs/arc_tvc_msgs__py
# Build directory: /work/main/build/arc_tvc_msgs/arc_tvc_msgs__py
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
