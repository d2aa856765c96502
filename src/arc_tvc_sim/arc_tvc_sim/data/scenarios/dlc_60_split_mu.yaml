# The 60 km/h DLC on split friction over the whole manoeuvre: dry asphalt (mu = 0.85) left of
# the path's centreline, a wet, icy strip (mu = 0.3) right of it, for x in [40, 220] m; dry
# before and after. The controllers are not told: they keep mu = 0.85 (no friction estimator,
# docs/faults.md).
name: dlc_60_split_mu
description: DLC at 60 km/h, mu = 0.85, split mu 0.85 left / 0.3 right for x in [40, 220] m
speed_kmh: 60.0
mu: 0.85
duration: 15.0
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
faults:
  split_mu: {x: [40.0, 220.0], mu_left: 0.85, mu_right: 0.3}
