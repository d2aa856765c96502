# CMake generated Testfile for 
# Source directory: /work/main/src/arc_tvc_msgs
# Build directory: /work/main/build/arc_tvc_msgs
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("arc_tvc_msgs__py")
