# Chassis and actuator parameters of the plant that paper Table 1 does not give (SI units).
# Plausible D-class sedan values; the reasoning for each is in docs/plant.md.
chassis:
  I_xx: 600.0              # kg*m^2, sprung-mass roll inertia about its own CG (D-class sedan)
  K_phi: 110000.0          # N*m/rad, total roll stiffness: roll gradient ~4.1 deg/g
  roll_split_front: 0.60   # front share of roll stiffness and damping = b/l, reproduces eq. 10
  C_phi: 8000.0            # N*m*s/rad, total roll damping: damping ratio ~0.4
  I_w: 1.2                 # kg*m^2, wheel + tire + in-wheel-motor rotor spin inertia
  rho_air: 1.2             # kg/m^3, air density at ~20 degC
  CdA: 0.62                # m^2, drag area (Cd 0.28 x frontal area 2.2 m^2)
  roll_camber_front: 0.6   # rad/rad, front inclination to the road per roll angle
  roll_camber_rear: 0.6    # rad/rad, rear; equal to the front: roll camber adds no understeer
  sigma_alpha: 0.45        # m, lateral relaxation length (= Kya / lateral carcass stiffness)
  sigma_kappa: 0.20        # m, longitudinal relaxation length (= Kxk / long. carcass stiffness)
  tau_load: 0.08           # s, lag of the accelerations that drive pitch / unsprung load transfer
actuators:
  tau_delta: 0.04          # s, steering (road-wheel angle) first-order lag, ~4 Hz bandwidth
  tau_gamma: 0.10          # s, rear active camber first-order lag, ~1.6 Hz bandwidth
  tau_motor: 0.02          # s, in-wheel-motor torque first-order lag, ~8 Hz bandwidth
slip_limiter:              # in-wheel-motor inverter's traction / brake slip control (docs/plant.md)
  enabled: false           # off: the motors apply any torque within their envelope
  kappa_max: 0.10          # -, |slip| at which the torque command is cut (about the tire's peak)
  kappa_band: 0.10         # -, slip over kappa_max at which the command is cut to zero
  v_min: 1.0               # m/s, floor of the slip's speed denominator (standstill)
