# The 140 km/h DLC on dry asphalt (mu = 0.85) turning wet (mu = 0.6) from x = 110 m, between
# the two lane changes; each wheel sees the step when its contact point crosses it. The
# controllers are not told: they keep mu = 0.85 (no friction estimator, docs/faults.md).
name: dlc_140_dry_mu_step
description: DLC at 140 km/h, mu = 0.85, mu step to 0.6 from x = 110 m
speed_kmh: 140.0
mu: 0.85
duration: 6.5
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
faults:
  mu_step: {x: 110.0, mu: 0.6}
