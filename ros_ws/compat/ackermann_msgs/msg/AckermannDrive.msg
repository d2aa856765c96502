# Drive command of a car-like (Ackermann-steered) vehicle.
float32 steering_angle          # virtual road-wheel angle [rad], positive left
float32 steering_angle_velocity # its rate [rad/s] (0: as fast as possible)
float32 speed                   # forward speed [m/s]
float32 acceleration            # [m/s^2] (0: as the driver likes)
float32 jerk                    # [m/s^3] (0: as the driver likes)
