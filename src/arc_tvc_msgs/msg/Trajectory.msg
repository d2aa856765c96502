# A reference path with a speed at every point (topic planning/trajectory).
# header.frame_id: map; points in driving order, consecutive points distinct.
std_msgs/Header header
TrajectoryPoint[] points
