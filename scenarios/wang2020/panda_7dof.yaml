name: wang2020_panda_7dof
description: >-
  Wang 2020 §4.2 on a 7-DOF arm: the five controllers of Table 2 on the Panda plant (MuJoCo),
  2 ms sampling, 37.5 s (18,750 samples), a pick-and-assemble via-point motion with two homing
  stages, Panda torque limits, the paper's gains. The controllers use a diagonal model identified by least squares on an excitation run.
  STAND-INS (labelled, see docs/wang2020.md): the robot (the paper's arm's dynamics were never
  published: Panda inertias), the trajectory (the paper only shows a figure), beta_7 = 0.9 (OCR
  lost it), SPO eps0 = 1e-3, g1 = 10 eta^2 eps0, g2 = 4 eta^2 g1 (the paper gives none), and the
  excitation of the identification run (panda_identification.yaml).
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
  # the literal discretization: explicit-Euler SPO, measurement held
  - name: FFOTSMCSPO_euler
    type: ffotsmc_spo
    preset: FFOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: explicit_euler
    spo_feed: hold
    memory: window
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
  - name: FOTSMCSPO_euler
    type: ffotsmc_spo
    preset: FOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: explicit_euler
    spo_feed: hold
    memory: window
  - name: TSMCSPO_euler
    type: ffotsmc_spo
    preset: TSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: explicit_euler
    spo_feed: hold
    memory: window
  - name: FOSMCSPO_euler
    type: ffotsmc_spo
    preset: FOSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: explicit_euler
    spo_feed: hold
    memory: window
  - name: SMCSPO_euler
    type: ffotsmc_spo
    preset: SMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: explicit_euler
    spo_feed: hold
    memory: window
  # FFOTSMCSPO with full and fast (sum-of-exponentials) memory instead of the 50-term window
  - name: FFOTSMCSPO_full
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
    memory: full
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    memory_duration: 37.5
  - name: FFOTSMCSPO_fast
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
    memory: fast
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    memory_duration: 37.5
  # the paper's own identified M_o, C_o (Section 2.1) on this plant
  - name: FFOTSMCSPO_paper_model
    type: ffotsmc_spo
    preset: FFOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064]
    c_o: [2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
  - name: FOTSMCSPO_paper_model
    type: ffotsmc_spo
    preset: FOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064]
    c_o: [2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: TSMCSPO_paper_model
    type: ffotsmc_spo
    preset: TSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064]
    c_o: [2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: FOSMCSPO_paper_model
    type: ffotsmc_spo
    preset: FOSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064]
    c_o: [2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: SMCSPO_paper_model
    type: ffotsmc_spo
    preset: SMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064]
    c_o: [2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  # NOT IN THE PAPER: the same five laws with the torque from the nominal model (the plant's
  # own, exact here), tau = M(q) eta ubar + h(q, qdot) instead of (14); the SPO then estimates
  # only what the model leaves out; M_o, C_o unused (issue 17 item 2)
  - name: FFOTSMCSPO_ff
    type: ffotsmc_spo
    preset: FFOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    model_feedforward: true
    beta: [0.9, 0.93, 0.92, 0.93, 0.92, 0.9, 0.9]   # beta_7 = 0.9 is a STAND-IN (the OCR lists six values)
    r1: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
    r2: [0.9, 0.9, 0.9, 0.89, 0.9, 0.89, 0.9]
  - name: FOTSMCSPO_ff
    type: ffotsmc_spo
    preset: FOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    model_feedforward: true
  - name: TSMCSPO_ff
    type: ffotsmc_spo
    preset: TSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    model_feedforward: true
  - name: FOSMCSPO_ff
    type: ffotsmc_spo
    preset: FOSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    model_feedforward: true
  - name: SMCSPO_ff
    type: ffotsmc_spo
    preset: SMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [21, 14, 35.5, 20, 100, 34, 31]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    spo_method: exact
    spo_feed: quadratic
    memory: window
    model_feedforward: true
  # NOT IN THE PAPER: the five laws with a bandwidth-limited SPO (issue 17 item 2): the layer's
  # three poles at -p, p = Nyquist/4 = pi/(4 h) = 392.7 rad/s, i.e. eta = sqrt(p/3) = 11.441,
  # g1 = 3 p eps0 = 1.1781, g2 = 3 p^2 eps0 = 462.64 (eps0 = 1e-3, the stand-in): (s + p)^3 is the
  # layer polynomial s^3 + (g1/eps0) s^2 + (g2/eps0) s + eta^2 g2/eps0. eta cancels from the
  # torque (tau = M_o eta ubar + C_o qdot with ubar = (...)/eta), so only the observer changes.
  - name: FFOTSMCSPO_bl
    type: ffotsmc_spo
    preset: FFOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [11.441, 11.441, 11.441, 11.441, 11.441, 11.441, 11.441]
    g1: [1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781]
    g2: [462.64, 462.64, 462.64, 462.64, 462.64, 462.64, 462.64]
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
  - name: FOTSMCSPO_bl
    type: ffotsmc_spo
    preset: FOTSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [11.441, 11.441, 11.441, 11.441, 11.441, 11.441, 11.441]
    g1: [1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781]
    g2: [462.64, 462.64, 462.64, 462.64, 462.64, 462.64, 462.64]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: TSMCSPO_bl
    type: ffotsmc_spo
    preset: TSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [11.441, 11.441, 11.441, 11.441, 11.441, 11.441, 11.441]
    g1: [1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781]
    g2: [462.64, 462.64, 462.64, 462.64, 462.64, 462.64, 462.64]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: FOSMCSPO_bl
    type: ffotsmc_spo
    preset: FOSMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [11.441, 11.441, 11.441, 11.441, 11.441, 11.441, 11.441]
    g1: [1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781]
    g2: [462.64, 462.64, 462.64, 462.64, 462.64, 462.64, 462.64]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
  - name: SMCSPO_bl
    type: ffotsmc_spo
    preset: SMCSPO
    lambda1: [21, 14, 35.5, 20, 100, 34, 31]
    eta: [11.441, 11.441, 11.441, 11.441, 11.441, 11.441, 11.441]
    g1: [1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781, 1.1781]
    g2: [462.64, 462.64, 462.64, 462.64, 462.64, 462.64, 462.64]
    k1: [10, 7, 8, 7.5, 8, 9.5, 10]
    k2: [0.14, 0.15, 0.21, 0.165, 0.4, 0.25, 0.31]
    k3: [0.01, 0.03, 0.01, 0.02, 0.01, 0.02, 0.1]
    m_o: [1.477, 5.233, 1.217, 1.051, 0.1147, 0.1183, 0.1058]
    c_o: [1.065, 0.3484, 0.9843, 1.235, 0.9957, 1.005, 0.9934]
    spo_method: exact
    spo_feed: quadratic
    memory: window
figures:   # what is drawn together (docs/reports.md)
  - name: table2
    # the paper's Figure 6 leaves SMCSPO out for readability; here it stays in (legend and bars)
    title: "Figure 6 / Table 2: the five laws, exact SPO, identified model"
    controllers: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO]
    zoom: [20.0, 26.0]   # s: the assembly stage, magnified as Figure 6's right side
  - name: euler
    title: the five laws with the literal explicit-Euler SPO
    controllers: [FFOTSMCSPO_euler, FOTSMCSPO_euler, TSMCSPO_euler, FOSMCSPO_euler, SMCSPO_euler]
  - name: memory
    title: "FFOTSMCSPO: 50-term window (35), full memory, fast operator"
    controllers: [FFOTSMCSPO, FFOTSMCSPO_full, FFOTSMCSPO_fast]
  - name: paper_model
    title: the five laws with the paper's M_o, C_o instead of the identified ones
    controllers: [FFOTSMCSPO_paper_model, FOTSMCSPO_paper_model, TSMCSPO_paper_model,
                  FOSMCSPO_paper_model, SMCSPO_paper_model]
  - name: feedforward
    title: "NOT IN THE PAPER: the five laws with the model's feed-forward tau = M(q) eta ubar + h"
    controllers: [FFOTSMCSPO_ff, FOTSMCSPO_ff, TSMCSPO_ff, FOSMCSPO_ff, SMCSPO_ff]
  - name: bandwidth_limited
    title: "NOT IN THE PAPER: the five laws with the SPO's layer poles at Nyquist/4"
    controllers: [FFOTSMCSPO_bl, FOTSMCSPO_bl, TSMCSPO_bl, FOSMCSPO_bl, SMCSPO_bl]
