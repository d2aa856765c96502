# The DLC at 120 km/h on dry asphalt: paper Figure 8 (internal dynamics of the allocator).
name: dlc_120_dry
description: DLC at 120 km/h, mu = 0.85 (paper Figure 8)
speed_kmh: 120.0
mu: 0.85
duration: 7.5          # s: x from 0 to ~250 m
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
