# ISO 3888-1 double lane change (paper eqs. 30-31) at 140 km/h on dry asphalt: Table 2, Fig. 6.
name: dlc_140_dry
description: DLC at 140 km/h, mu = 0.85 (paper Table 2 and Figure 6)
speed_kmh: 140.0
mu: 0.85
duration: 6.5          # s: x from 0 to ~250 m
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]   # m: the manoeuvre with lead-in and recovery
