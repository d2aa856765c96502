# Magic Formula 6.1 tire: 205/60R15 91V passenger-car tire at 2.2 bar, ISO 8855 signs.
# Coefficients: H. B. Pacejka, "Tyre and Vehicle Dynamics", 2nd ed., Butterworth-Heinemann
# (2006), Appendix 3, Table A3.1 (copied from shared/reference/tire_205_60R15_mf61.yaml; in
# the source all scaling factors L* are 1), unchanged but for SSZ1 (see there). Coefficients
# absent from that table (PDX3, PEY5, REX*, REY*, RHY2, QBZ4, PP*, PT*) are zero / not used.
# The scaling factors below are this project's calibration to paper Table 1 (docs/plant.md).
# The road friction mu multiplies LMUX / PDX1 and LMUY / |PDY1| at run time; LMUX, LMUY below
# make the peak |F/Fz| equal mu at each axle's static wheel load (Table 1).
source: "Pacejka (2006), Tyre and Vehicle Dynamics, 2nd ed., Table A3.1, 205/60R15 91V"
# Digressive friction factor A_mu of eq. 4.E8 (the road friction's effect on the vertical shifts):
# 1 as TNO's MF-Tyre 6.1 and MFeval (the book suggests 10); why and the difference: docs/plant.md.
A_mu: 1.0
coefficients:
  FNOMIN: 4000.0        # N
  UNLOADED_RADIUS: 0.313  # m (the paper's vehicle uses 0.325 m)
  WIDTH: 0.205
  LONGVL: 16.67         # m/s
  NOMPRES: 220000.0     # Pa
  # Longitudinal, pure slip
  PCX1: 1.685
  PDX1: 1.210
  PDX2: -0.037
  PEX1: 0.344
  PEX2: 0.095
  PEX3: -0.020
  PEX4: 0.0
  PKX1: 21.51
  PKX2: -0.163
  PKX3: 0.245
  PHX1: -0.002
  PHX2: 0.002
  PVX1: 0.0
  PVX2: 0.0
  # Longitudinal, combined slip
  RBX1: 12.35
  RBX2: -10.77
  RBX3: 0.0
  RCX1: 1.092
  RHX1: 0.007
  # Lateral, pure slip (the ISO set has negative PDY1 and PKY1)
  PCY1: 1.193
  PDY1: -0.990
  PDY2: 0.145
  PDY3: -11.23
  PEY1: -1.003
  PEY2: -0.537
  PEY3: -0.083
  PEY4: -4.787
  PKY1: -14.95
  PKY2: 2.130
  PKY3: -0.028
  PKY4: 2.0
  PKY5: 0.0
  PKY6: -0.92
  PKY7: -0.24
  PHY1: 0.003
  PHY2: -0.001
  PVY1: 0.045
  PVY2: -0.024
  PVY3: -0.532
  PVY4: 0.039
  # Lateral, combined slip
  RBY1: 6.461
  RBY2: 4.196
  RBY3: -0.015
  RBY4: 0.0
  RCY1: 1.081
  RHY1: 0.009
  RVY1: 0.053
  RVY2: -0.073
  RVY3: 0.517
  RVY4: 35.44
  RVY5: 1.9
  RVY6: -10.71
  # Aligning moment
  QBZ1: 8.964
  QBZ2: -1.106
  QBZ3: -0.842
  QBZ5: -0.227
  QBZ6: 0.0
  QBZ9: 18.47
  QBZ10: 0.0
  QCZ1: 1.180
  QDZ1: 0.100
  QDZ2: -0.001
  QDZ3: 0.007
  QDZ4: 13.05
  QDZ6: -0.008
  QDZ7: 0.000
  QDZ8: -0.296
  QDZ9: -0.009
  QDZ10: 0.0
  QDZ11: 0.0
  QEZ1: -1.609
  QEZ2: -0.359
  QEZ3: 0.0
  QEZ4: 0.174
  QEZ5: -0.896
  QHZ1: 0.007
  QHZ2: -0.002
  QHZ3: 0.147
  QHZ4: 0.004
  # Table A3.1: SSZ1 = 0.043, a 13.5 mm offset of the Fx line at zero Fy and camber: a tire
  # asymmetry that cancels between a car's mirrored left and right tires. This plant uses the
  # tire unmirrored on all four wheels, so it is off, like the force shifts (docs/plant.md).
  SSZ1: 0.0
  SSZ2: 0.001
  SSZ3: 0.731
  SSZ4: -0.238
  # Rolling resistance
  QSY1: 0.01
# Calibration to paper Table 1 (docs/plant.md, checked by test_tire.py). Shifts (ply steer,
# conicity, the kappa-induced side force, the Fx offset) and the residual aligning moment at zero
# slip (LRES: QDZ6, QDZ7) are switched off: a car's alignment and its mirrored left and right
# tires compensate them, the paper's linear model has none, so the car runs straight with no input.
scaling_front:
  LMUX: 1.0039  # peak Fx/Fz = mu at 4508 N
  LMUY: 1.0190  # peak |Fy|/Fz = mu at 4508 N
  LKY: 1.0509   # axle Kya 2 x 49.44 kN/rad -> 103.92 kN/rad at 4508 N per wheel
  LHX: 0.0
  LVX: 0.0
  LHY: 0.0
  LVY: 0.0
  LVYKA: 0.0
  LRES: 0.0
scaling_rear:
  LMUX: 0.9924  # peak Fx/Fz = mu at 2996 N
  LMUY: 0.9646  # peak |Fy|/Fz = mu at 2996 N
  LKY: 0.9836   # axle Kya 2 x 37.45 kN/rad -> 73.64 kN/rad at 2996 N per wheel
  LKYC: 1.2011  # axle camber stiffness 2 x 2.576 kN/rad -> 6.188 kN/rad at 2996 N per wheel
  LHX: 0.0
  LVX: 0.0
  LHY: 0.0
  LVY: 0.0
  LVYKA: 0.0
  LRES: 0.0
