name: wang2020_panda_identification
description: >-
  Excitation run for identifying the diagonal model M_o, C_o that Wang 2020's controllers use on
  the Panda plant (docs/wang2020.md, "Identified model"). PD with gravity compensation tracks one
  sine per joint about the home pose, each joint at its own frequency (no two joints share one, so
  the cross-coupling torques average out of each joint's fit), amplitudes well inside the joint and
  torque limits. 2 ms sampling as the 7-DOF experiment, 40 s; ideal sensors. `robosmc reproduce
  wang2020` runs it, forms q̈ by a central difference of the measured q̇ and fits
  tau_j = M_o,j q̈_j + C_o,j q̇_j + b_j per joint by least squares
  (include/robosmc/estimation/diagonal_identification.hpp). The frequencies, amplitudes and PD gains
  are our choice (the paper does not say how it identified its M_o, C_o).
plant:
  type: mujoco
  file: ../../robots/panda_arm_torque.xml
initial_state:
  q: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # home
trajectory:
  type: sinusoid
  offset: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # home
  amplitude: [0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]   # rad: inside every joint limit from home
  omega: [2.9, 3.7, 4.3, 5.3, 6.1, 7.1, 7.9]   # rad/s, 0.46...1.26 Hz, no common low harmonic
sample_time: 0.002   # s, as the 7-DOF experiment
duration: 40.0       # s; the fit skips the first 2 s (start-up transient: q̇_d(0) != 0)
seed: 1
controllers:
  - name: pd_gravity
    type: pd
    kp: [600.0, 600.0, 600.0, 600.0, 250.0, 150.0, 50.0]   # N·m/rad (as scenarios/basics)
    kd: [50.0, 50.0, 50.0, 20.0, 20.0, 20.0, 10.0]         # N·m·s/rad
    gravity_compensation: true
