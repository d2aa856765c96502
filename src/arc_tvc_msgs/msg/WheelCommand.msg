# Per-wheel in-wheel-motor command from the allocator. Arrays in wheel order FL, FR, RL, RR.
# header.stamp: the control period this command is for; header.frame_id: base_link.
std_msgs/Header header

uint8 MODE_NORMAL = 1        # Mode I: force and yaw moment as equalities
uint8 MODE_APPROACHING = 2   # Mode II: yaw moment equality, force soft
uint8 MODE_LIMIT = 3         # Mode III: both soft

# Motor torque command [N*m], positive = driving forward.
float64[4] torque
# Longitudinal tire force the torque is meant to produce, wheel frame [N].
float64[4] fx
# Allocation mode selected from the stability index and saturation (MODE_* above); a failed
# QP is flagged by `fallback`, not by the mode.
uint8 mode
# Phase-plane stability index of eq. 27 [-].
float64 stability_index
# Yaw moment demanded and achieved by the longitudinal forces [N*m], CCW positive.
float64 delta_mz
float64 mz_achieved
# Longitudinal force demanded and achieved along body x [N].
float64 fx_demand
float64 fx_achieved
# Tire at its friction limit (saturation flag of section 3.2.1).
bool[4] saturated
# Motor marked failed (bounded to zero torque).
bool[4] failed
# True when the mode's equalities could not be met inside the bounds and were solved soft.
bool equality_relaxed
# True when the QP failed and the fallback allocation was sent.
bool fallback
# QP solver status ('solved', 'max_iter', ...; 'interior' when no bound was active).
string solver_status
