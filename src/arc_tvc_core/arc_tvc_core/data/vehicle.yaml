# D-class sedan of the paper, Table 1 (ISO 8855 axes, SI units). Used by the plant and both
# controllers; see docs/plant.md for the sources of every value.
m_sprung: 1370.0        # kg, sprung mass
m_unsprung: 160.0       # kg, unsprung mass (2 x 80 kg: 80 kg per axle)
a: 1.11                 # m, CG to front axle
b: 1.67                 # m, CG to rear axle
track: 1.55             # m, track width (front and rear)
h_cg: 0.52              # m, CG height of the whole car
r_w: 0.325              # m, wheel (effective rolling) radius
I_z: 2315.0             # kg*m^2, yaw moment of inertia
C_f: 103920.0           # N/rad, front axle cornering stiffness
C_r: 73637.0            # N/rad, rear axle cornering stiffness
C_gamma: 6188.0         # N/rad, rear axle camber stiffness (magnitude)
T_max: 650.0            # N*m, continuous in-wheel-motor torque (Protean Pd18 class)
omega_base_rpm: 800.0   # rpm, motor base speed
steer_ratio: 15.84      # steering wheel angle / road wheel angle
# Actuator limits (plant actuators and MPC constraints); sources in docs/plant.md
delta_max: 0.524        # rad, road-wheel angle (30 deg)
delta_rate_max: 1.0     # rad/s, road-wheel rate
gamma_max: 0.0873       # rad, rear active camber (5 deg)
gamma_rate_max: 0.35    # rad/s, rear active camber (20 deg/s)
