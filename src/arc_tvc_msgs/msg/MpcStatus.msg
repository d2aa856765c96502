# Status of one upper-level MPC solve.
# header.stamp: the control period of the solve; header.frame_id: map.
std_msgs/Header header

# Actuator configuration: afs, afs_ac, afs_tvc or afs_tvc_ac.
string config
# QP solver status ('solved', 'max_iter_fallback', ...).
string solver_status
bool solved
# True when the shifted previous plan was used because the solve failed.
bool fallback
# Solver iterations [-].
int32 iterations
# Wall time of update + solve + post-processing [s].
float64 solve_time
# Largest sideslip-bound slack over the horizon [rad] (0 when the bound holds).
float64 slack
# Sideslip bound used [rad].
float64 beta_bound
# Current lateral error (positive = vehicle left of the path) [m] and heading error [rad].
float64 e_y
float64 e_psi
# Predicted vehicle positions over the horizon in the map frame.
nav_msgs/Path predicted_path
# Predicted sideslip beta [rad] and yaw rate r [rad/s] over the horizon.
float64[] predicted_beta
float64[] predicted_r
