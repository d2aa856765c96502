# generated from colcon_core/shell/template/command_prefix.sh.em
. "/work/main/install/arc_tvc_core/share/arc_tvc_core/package.sh"
. "/work/main/install/arc_tvc_msgs/share/arc_tvc_msgs/package.sh"
. "/work/main/install/tf2_msgs/share/tf2_msgs/package.sh"
. "/work/main/install/arc_tvc_ros/share/arc_tvc_ros/package.sh"
