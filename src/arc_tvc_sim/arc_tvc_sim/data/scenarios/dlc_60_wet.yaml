# The same DLC at 60 km/h on a wet, low-friction road: paper Figure 7.
name: dlc_60_wet
description: DLC at 60 km/h, mu = 0.5 (paper Figure 7)
speed_kmh: 60.0
mu: 0.5
duration: 15.0         # s: x from 0 to ~250 m
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
