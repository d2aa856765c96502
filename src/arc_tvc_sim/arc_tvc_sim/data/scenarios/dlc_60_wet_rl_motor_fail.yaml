# dlc_60_wet with the rear-left in-wheel motor failing (zero torque) just before the first lane
# change: the allocator is told (the wheel is bounded to zero), the other three take the yaw
# moment and the drive force where their bounds allow (docs/faults.md).
name: dlc_60_wet_rl_motor_fail
description: DLC at 60 km/h, mu = 0.5, rear-left motor fails at t = 3.0 s (x ~ 50 m)
speed_kmh: 60.0
mu: 0.5
duration: 15.0
path: {type: dlc}
rates: {plant_hz: 1000.0, mpc_hz: 50.0, allocator_hz: 100.0}
initial: {x: 0.0, y: 0.0, psi: 0.0}
kpi_window_x: [50.0, 200.0]
faults:
  motor_failures: [{wheel: rl, t: 3.0}]
