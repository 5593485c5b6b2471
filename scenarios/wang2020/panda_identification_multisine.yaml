name: wang2020_panda_identification_multisine
description: >-
  NOT IN THE PAPER (issue 17 item 3): the excitation of panda_identification.yaml with two sines
  per joint instead of one, so that a position-dependent torque (gravity's slope about home) can be
  told from inertia: with one sine q_j - q_home,j = -qdd_j / omega_j^2, and a diagonal fit reads
  gravity's spring as inertia (docs/wang2020.md, "Identification of M_o, C_o"). `robosmc
  reproduce wang2020` section (0) fits tau_j = M_o,j qdd_j + C_o,j qd_j + K_j q_j + b_j on it, and
  tau_j - g_j(q) = M_o,j qdd_j + C_o,j qd_j + b_j with the model's gravity. The second set of
  frequencies, the amplitudes and the PD gains are our choice.
plant:
  type: mujoco
  file: ../../robots/panda_arm_torque.xml
initial_state:
  q: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # home
trajectory:
  type: multisine
  offset: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # home
  # a row per sine, a value per joint; the peaks add to 0.4 rad, inside every joint limit from home
  amplitude:
    - [0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2]
    - [0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2]
  omega:   # rad/s: the one-sine run's set, and a lower one; no two equal, no common low harmonic
    - [2.9, 3.7, 4.3, 5.3, 6.1, 7.1, 7.9]
    - [1.1, 1.3, 1.7, 1.9, 2.3, 2.45, 2.6]
sample_time: 0.002   # s, as the 7-DOF experiment
duration: 40.0       # s; the fit skips the first 2 s (start-up transient: q̇_d(0) != 0)
seed: 1
controllers:
  - name: pd_gravity
    type: pd
    kp: [600.0, 600.0, 600.0, 600.0, 250.0, 150.0, 50.0]   # N·m/rad (as panda_identification.yaml)
    kd: [50.0, 50.0, 50.0, 20.0, 20.0, 20.0, 10.0]         # N·m·s/rad
    gravity_compensation: true
