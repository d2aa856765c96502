# Vehicle state as the car's sensors measure it (the controllers' only input besides commands).
# Axes ISO 8855 / REP-103; names as in the paper and arc_tvc_core.measurement.Measurement.
# header.stamp: simulation time of the sample; header.frame_id: map (pose) / base_link (rates).
std_msgs/Header header
# Pose of the CG in the map frame (GNSS/INS) [m, m, rad]; heading psi positive CCW.
float64 x
float64 y
float64 psi
# Body-frame velocities at the CG [m/s] and yaw rate r [rad/s].
float64 vx
float64 vy
float64 r
# Sideslip angle at the CG, atan2(vy, vx) [rad].
float64 beta
# Body-frame accelerations at the CG as an IMU reads them, gravity removed [m/s^2].
float64 ax
float64 ay
# Wheel spin speeds [rad/s], order FL, FR, RL, RR.
float64[4] omega
# Actual front road-wheel angle [rad], positive = wheels turned left.
float64 delta_f
# Actual rear camber actuator angle [rad] (CamberCommand sign).
float64 gamma_r
# The car's road friction estimate [-] (docs/interfaces.md, "Friction estimate").
float64 mu_estimate
