# Robustness at the paper's operating point dlc_60_wet: the four configurations on 25 perturbed cars
# (the same 25 for each), the controllers told the nominal car and a wrong friction estimate.
name: paper_dlc_60_wet
description: dlc_60_wet, the four configurations on 25 cars the controllers do not know exactly
base: dlc_60_wet
configs: [afs, afs_ac, afs_tvc, afs_tvc_ac]
monte_carlo:
  samples: 25
  seed: 2026
  perturb:
    plant.vehicle.m_sprung: {factor: [0.9, 1.1]}     # +-10 % sprung mass (load, passengers)
    plant.vehicle.I_z: {factor: [0.85, 1.15]}        # +-15 % yaw inertia
    plant.tire.LMUY: {factor: [0.9, 1.1]}            # +-10 % lateral tire friction (both axles)
    mu_estimate: {factor: [0.8, 1.2]}                # the controllers' friction estimate +-20 %
    plant.actuators.tau_delta: {factor: [0.5, 2.0]}  # steering lag 20-80 ms
    plant.actuators.tau_gamma: {factor: [0.5, 2.0]}  # camber lag 50-200 ms
    plant.actuators.tau_motor: {factor: [0.5, 2.0]}  # motor torque lag 10-40 ms
