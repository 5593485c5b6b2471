# Wang 2020 Table 2 at fair gains (scenarios/tuning/wang2020_fair_gains.yaml, docs/tuning.md):
# the Table 2 setup of panda_7dof.yaml (plant, trajectory, timing and the five presets
# with the paper's gains and the identified model, copied; tests/app/papers/fair_gains_test.cpp
# checks that they stay identical) plus two baselines the paper does not run:
#  - pd: PD + gravity compensation from the plant's own model, kp = M_ii(q0) w^2,
#    kd = 2 M_ii(q0) w - c_i at w = 10 rad/s (the rule of ../compare/panda.yaml; a STAND-IN);
#  - computed_torque: the plant's own model (exact, unlike the presets' identified diagonal
#    model), kp = w^2, kd = 2 w at w = 10 rad/s (a STAND-IN).
name: wang2020_panda_table2_fair_gains
description: >-
  Wang 2020 Table 2 on the Panda (MuJoCo): the five presets at the paper's gains with the
  identified model, plus PD + gravity compensation and computed torque (STAND-IN gains at
  10 rad/s), for robosmc reproduce wang2020 --tuned.
plant:
  type: mujoco
  file: ../../robots/panda_arm_torque.xml   # torque limits 87 x4, 12 x3 N m from its actuators
initial_state:
  q: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]
trajectory:
  type: via_points
  # pick-and-assemble with two homing stages (STAND-IN for the paper's Figure 5)
  times: [0, 3, 5, 7, 9, 13, 16, 20, 22, 24, 26, 31, 37.5]
  points:
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # 0 s: home
    - [0.5, 0.3, 0.0, -1.9, 0.0, 2.2, -0.3]   # 3 s: approach above the part
    - [0.5, 0.45, 0.0, -2.0, 0.0, 2.45, -0.3]   # 5 s: grasp
    - [0.5, 0.45, 0.0, -2.0, 0.0, 2.45, -0.3]   # 7 s: hold: close the gripper
    - [0.5, 0.3, 0.0, -1.9, 0.0, 2.2, -0.3]   # 9 s: pick up
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # 13 s: first homing
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # 16 s: hold at home
    - [-0.4, 0.2, 0.2, -1.7, 0.3, 1.9, 0.5]   # 20 s: above the assembly position
    - [-0.4, 0.3, 0.2, -1.8, 0.3, 2.1, 0.5]   # 22 s: insert
    - [-0.4, 0.3, 0.2, -1.8, 0.3, 2.1, 0.5]   # 24 s: hold: release
    - [-0.4, 0.2, 0.2, -1.7, 0.3, 1.9, 0.5]   # 26 s: retract
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # 31 s: second homing
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # 37.5 s: hold at home to the end
sample_time: 0.002   # s, as the paper (CAN-bus limit)
duration: 37.5       # s: N = 18,750 samples, eq. (37)
seed: 1
controllers:
  # identified model M_o, C_o: least-squares fit tau_j = M_o,j qdd_j + C_o,j qd_j + b_j on the
  # excitation run scenarios/wang2020/panda_identification.yaml, qdd by central difference of the
  # measured qd; produced by `robosmc reproduce wang2020`, section (0) (R^2 = 0.26, 0.82, 0.72,
  # 0.68, 0.97, 0.94, 1.00). Exact SPO with the quadratic feed (the working discretization)
  - name: FFOTSMCSPO
    type: ffotsmc_spo
    preset: FFOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
  - name: FOTSMCSPO
    type: ffotsmc_spo
    preset: FOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: TSMCSPO
    type: ffotsmc_spo
    preset: TSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: FOSMCSPO
    type: ffotsmc_spo
    preset: FOSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: SMCSPO
    type: ffotsmc_spo
    preset: SMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  # baselines the paper does not run (STAND-IN gains, w = 10 rad/s; see the top)
  - name: pd
    type: pd
    kp: [127.32, 250.83, 123.59, 88.54, 12.71, 13.26, 10.49]
    kd: [24.464, 49.166, 23.718, 16.708, 1.542, 1.652, 1.098]
    gravity_compensation: true
  - name: computed_torque
    type: computed_torque
    kp: 100.0
    kd: 20.0
