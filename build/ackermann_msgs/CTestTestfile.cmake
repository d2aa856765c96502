# CMake generated Testfile for 
# Source directory: /work/main/ros_ws/compat/ackermann_msgs
# Build directory: /work/main/build/ackermann_msgs
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("ackermann_msgs__py")
