# Handling envelope of the four configurations on the ISO 3888-1 double lane change: for each
# road friction, the highest speed that is stable and the highest that passes the course.
name: envelope
description: DLC envelope, highest stable and course-passing speed per configuration and mu
base: dlc_140_dry          # the DLC of eqs. 30-31; each speed drives its 253 m
configs: [afs, afs_ac, afs_tvc, afs_tvc_ac]
grid:
  mu: [0.3, 0.5, 0.7, 0.85, 1.0]     # road friction, told to the controllers (mu_estimate = mu)
envelope:
  speed_kmh: [40.0, 250.0]   # km/h, coarse grid range (250: the highest scenario speed)
  step_kmh: 10.0
  resolution_kmh: 1.0
  min_speed_kmh: 10.0
criteria:
  sideslip_bound_deg: null   # eq. 27: atan(0.02 mu g)
  max_cones: 0
  solver_fallback_fails: true
