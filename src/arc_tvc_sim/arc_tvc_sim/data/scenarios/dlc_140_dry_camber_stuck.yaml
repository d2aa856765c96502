# dlc_140_dry with the rear camber actuator stuck at its largest angle of the nominal run
# (about 2 deg at t = 3.5 s, x ~ 134 m, in the second lane change), held to the end.
name: dlc_140_dry_camber_stuck
description: DLC at 140 km/h, mu = 0.85, rear camber stuck from t = 3.5 s (x ~ 134 m)
speed_kmh: 140.0
mu: 0.85
duration: 6.5
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
faults:
  camber_stuck: {t: 3.5}
