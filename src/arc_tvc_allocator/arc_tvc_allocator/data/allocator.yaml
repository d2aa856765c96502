# Three-mode QP torque allocator (paper section 3.2); every value is explained in
# docs/allocator.md. SI units; weights act on normalized residuals (force / (mu m g), yaw moment
# / (mu m g T/2), wheel force / (mu F_z)).
si_mode2: 0.1             # Mode II from this stability index on (section 3.2.1)
si_mode3: 0.3             # Mode III from this stability index on
w_fd: 1.0                 # W_Fd, all modes
w_mz1_per_si: 0.01        # Mode I:   W_Mz = 0.01 SI
w_mz2_per_si: 1.0         # Mode II:  W_Mz = SI
w_mz3_base: 1.0           # Mode III: W_Mz = 1 + 100 SI^2
w_mz3_per_si2: 100.0
w_workload: 0.001         # tire workload weight: a free soft target is met to 1/(1 + 4e-3)
saturation_utilization: 0.95  # tire saturated when |F_y| >= 0.95 mu F_z
v_min: 1.0                # m/s, speed floor of the slip angles and of r_max = mu g / V_x
mu_min: 0.05              # floor on the friction estimate
fz_min: 50.0              # N, load floor of the workload normalization (lifted wheel)
solver: daqp              # QP backend: daqp | osqp (docs/allocator.md, "Speed")
daqp:
  primal_tol: 1.0e-9      # equalities and bounds (normalized rows)
  iter_limit: 100         # active-set changes per tick
  iter_limit_cold: 100    # the allocator has no cold start (each tick is a new small QP)
osqp:
  eps_abs: 1.0e-5
  eps_rel: 1.0e-5
  max_iter: 400
  max_iter_cold: 400
  check_termination: 1
  rho: 0.1
  sigma: 1.0e-6
  alpha: 1.6
  adaptive_rho_interval: 25   # fixed interval: deterministic iterates
  polishing: true             # active-set polish: equalities and bounds to machine precision,
                              # so ADMM only needs to find the active set (eps 1e-5)
  polish_refine_iter: 3
  scaling: 10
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
