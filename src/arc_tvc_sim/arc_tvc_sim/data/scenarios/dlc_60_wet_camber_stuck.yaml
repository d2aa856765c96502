# dlc_60_wet with the rear camber actuator stuck near its largest angle of the nominal run
# (0.17 deg at t = 5.72 s, end of the first lane change): the plant holds the angle, the MPC
# is told and freezes its camber channel at the measured angle (docs/faults.md).
name: dlc_60_wet_camber_stuck
description: DLC at 60 km/h, mu = 0.5, rear camber stuck from t = 5.75 s (x ~ 95 m)
speed_kmh: 60.0
mu: 0.5
duration: 15.0
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
faults:
  camber_stuck: {t: 5.75}
