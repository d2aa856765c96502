# One point of a reference trajectory, with the fields of Autoware's
# autoware_planning_msgs/TrajectoryPoint (so a planner's trajectory maps field by field).
# Only pose.position (x, y in the trajectory's frame) and longitudinal_velocity_mps are read by
# the MPC; the orientation gives the heading for display, the other fields are carried along.
builtin_interfaces/Duration time_from_start
geometry_msgs/Pose pose
# Reference speed along the path at this point [m/s].
float32 longitudinal_velocity_mps
float32 lateral_velocity_mps
float32 acceleration_mps2
float32 heading_rate_rps
float32 front_wheel_angle_rad
float32 rear_wheel_angle_rad
