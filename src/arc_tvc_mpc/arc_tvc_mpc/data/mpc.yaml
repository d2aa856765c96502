# Upper-level linear MPC (arc_tvc_mpc). Loaded strictly into MpcParams; see docs/mpc.md for the
# formulation and how every value was chosen. Input-indexed lists: [delta_f, gamma_r, delta_mz].
Ts: 0.02                # s, control period
Np: 150                 # steps, prediction horizon (3.0 s; docs/tuning.md)
blocks: [1, 1, 2, 3, 5, 8, 10, 15, 20, 25, 30]   # steps per move block (Delta u constant); Nc = 120
q_ey: 3.0               # 1/m^2, lateral error (docs/tuning.md)
q_epsi: 3.0             # 1/rad^2, heading error
r_du: [1.0, 0.3, 1.0]        # on (Delta u / (rate_max Ts))^2 per step
r_u: [0.0, 0.01, 0.01]       # on (u / u_max)^2 per step (docs/tuning.md)
slack_l1: 10.0          # linear weight of each envelope slack [1/rad] (docs/tuning.md)
slack_l2: 1.0e+5        # quadratic weight of each envelope slack [1/rad^2]
beta_bound: eq27        # eq27: atan(0.02 mu g); eq26: atan(0.025 mu g / vx^2) (near zero)
beta_stride: 8          # bound predicted beta at every 8th step (k+8, k+16, ..., k+Np)
slip_max_per_mu: 0.15   # rad per unit mu: soft |alpha_f|, |alpha_r| bound (docs/tuning.md)
yaw_rate_margin: 1.3    # soft |r| <= yaw_rate_margin * mu g / u
envelope_stride: 8      # slip and yaw-rate rows at every 8th predicted step
envelope_start: 20      # first step of the slip and yaw-rate rows (k+20, k+28, ..., 0.4 s on)
mz_rate_max: 40000.0    # N*m/s, corrective yaw moment rate
mz_limit: envelope      # |delta_mz| <= what motors and tires give now (a_y measured; constant: mz_max)
u_min: 2.0              # m/s, floor of the model speed (A has 1/u)
relin_speed_tol: 0.2    # m/s, switch models when the speed moved more than this; grid spacing
schedule_margin: 5.0    # m/s, models precomputed for the reference speeds +- this (docs/mpc.md)
project_window: 30.0    # m, local search half-width of the path projection
solver: daqp            # QP backend: daqp | osqp (docs/mpc.md: measured comparison)
prediction: ltv         # ltv: linearized along the plan with eq. 9 tires; linear: eqs. 14-21
front_capacity: 0.894   # front eq. 9 friction / mu: the car's steady max a_y 0.760 g on mu 0.85
ltv_stride: 4           # steps between the LTV linearizations along the horizon (80 ms)
disturbance: none       # measured: predict with the force and moment the model misses (docs/mpc.md)
osqp:
  eps_abs: 1.0e-3
  eps_rel: 1.0e-3
  max_iter: 500           # per tick (docs/tuning.md: 200 left 5-30 % fallbacks at the limit)
  max_iter_cold: 4000     # first solve after reset (no previous plan to fall back on)
  rho: 0.1
  alpha: 1.6
  adaptive_rho_interval: 25   # fixed iteration interval: deterministic (0 = time-based)
  check_termination: 5
  scaling: 10
  polishing: false
daqp:
  primal_tol: 1.0e-6      # constraint violation accepted by the active-set solver
  iter_limit: 200         # per tick (active-set changes)
  iter_limit_cold: 2000   # first solve after reset
speed:                  # PI speed controller: F_xd = m (kp e_v + ki int e_v), e_v = v_ref - vx
  kp: 1.0               # 1/s, proportional gain
  ki: 0.2               # 1/s^2, integral gain
  ax_max: 4.0           # m/s^2, |F_xd| <= m ax_max (the integral freezes while saturated)
  integral_max: 5.0     # m/s, clamp of int e_v (anti-windup)
# BEGIN tire_slope (written by scripts/fit_tire_slope --write; do not edit by hand)
# k(x) = (1 + num[0] x) / (1 + den[0] x + den[1] x^2), x = |alpha| / mu [rad]
tire_slope:
  front_num: [6.15318]
  front_den: [2.80725, 89.2639]
  rear_num: [6.73622]
  rear_den: [3.52855, 101.303]
  x_max: 0.35
  source: 'scripts/fit_tire_slope --write'
# END tire_slope
