# Plant-truth quantities of the simulator, for logging and analysis only (topic vehicle/truth).
# Controllers must not use them: a car cannot measure them.
# header.stamp: the simulation time of the VehicleState it belongs to; header.frame_id: base_link.
# Arrays in wheel order FL, FR, RL, RR; tire forces in each wheel's own frame.
std_msgs/Header header
# Longitudinal and lateral tire forces [N] and vertical loads [N].
float64[4] fx
float64[4] fy
float64[4] fz
# Tire aligning moments about the road normal [N*m] (MF 6.1; part of the body's yaw moment).
float64[4] mz
# Slip angle [rad] (ISO: positive when the contact point moves to the left of the wheel
# heading) and longitudinal slip ratio [-].
float64[4] slip_angle
float64[4] slip_ratio
# Wheel inclination (camber) angle [rad], ISO sign.
float64[4] camber
# Body roll angle [rad] and rate [rad/s], positive = right side down.
float64 roll
float64 roll_rate
# Motor torque delivered [N*m] and the envelope limit at the current speed [N*m].
float64[4] motor_torque
float64[4] motor_torque_limit
# The commands the plant applies over the tick that starts here, as it took them (the accepted
# commands; in realtime with its stale-command fallbacks), before its amplitude clip, motor
# envelope and actuator faults, whose effect shows in the actual angles of VehicleState and in
# motor_torque: steer [rad], camber [rad], motor torques [N*m]. The truth of a tick is published
# once the plant has its input, so the run log takes its command columns from here.
float64 delta_cmd
float64 gamma_cmd
float64[4] torque_cmd
