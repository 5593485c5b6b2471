# Ferrara & Incremona 2015, the experiments' gains (Table II) in simulation.
# STAND-INS (not published; NOTES.md §3): the COMAU SMART3-S2 model parameters (plant
# comau_smart3: Smart SiX lengths, masses (20, 12, 3) kg, 1 kg·m² rotor inertia,
# F_v = diag(10, 10, 3), F_s = diag(10, 10, 3)); the cubic's duration (2 s, ending at t_f); the run
# length (3 s); the PD gains (the paper gives none); the differentiator's L (default 2 U_max).
name: ferrara2015_table2_held_noise
description: >-
  COMAU SMART3-S2 stand-in, Table II gains, cubic (0,0,0) -> (pi/6, pi/4, -pi/4) in 2 s, uniform
  acceleration noise |eta| <= (20, 80, 100) redrawn every 1 ms sample and held (the paper's model).
plant:
  type: comau_smart3       # stand-in parameters (see the header)
trajectory:
  type: cubic
  q1: [0.5235987755982988, 0.7853981633974483, -0.7853981633974483]  # (pi/6, pi/4, -pi/4)
  t0: 0.0
  duration: 2.0            # s, stand-in (the paper does not give it)
sample_time: 0.001         # s, t_s
duration: 3.0              # s, stand-in
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
seed: 1
acceleration_perturbations:
  # eta of (34): uniform in +-bound, a new draw every sample, held (Ferrara 2015, (40)-(42))
  - kind: uniform
    amplitude: [20.0, 80.0, 100.0]   # rad/s^2
controllers:
  - name: pd
    type: inner_loop_pd
    kp: 100.0     # 1/s^2, stand-in: double pole at -10 rad/s = m of the sliding surfaces
    kd: 20.0      # 1/s
  - name: ssosm
    type: ssosm
    m: 10.0
    alpha_star: 0.9
    u_max: [630.0, 1820.0, 15230.0]  # Table II (experiments)
    t0: 0.1
  # ISSOSM three times: how ṡ(t0) in c1 of (20) is obtained (Remark 2; NOTES.md §3)
  - name: issosm
    type: issosm
    m: 10.0
    alpha_star: 0.9
    u_max: [630.0, 1820.0, 15230.0]  # Table II (experiments)
    t0: 0.1
    tf: 2.0
    sdot_start: differentiator     # z1(t0) of the differentiator running from t = 0
  - name: issosm_zero
    type: issosm
    m: 10.0
    alpha_star: 0.9
    u_max: [630.0, 1820.0, 15230.0]  # Table II (experiments)
    t0: 0.1
    tf: 2.0
    sdot_start: zero               # z0(t0) = s(t0), z1(t0) = 0
  - name: issosm_fd
    type: issosm
    m: 10.0
    alpha_star: 0.9
    u_max: [630.0, 1820.0, 15230.0]  # Table II (experiments)
    t0: 0.1
    tf: 2.0
    sdot_start: finite_difference  # (s(t0) - s(t0 - h)) / h
figures:   # what is drawn together (docs/reports.md)
  - name: table3
    title: "Table III's controllers (ISSOSM with sdot(t0) from the differentiator)"
    controllers: [pd, ssosm, issosm]
    zoom: [2.0, 3.0]   # s: after t_f, where ISSOSM should be sliding
  - name: issosm_start
    title: "ISSOSM with sdot(t0) from the differentiator, zero, finite difference"
    controllers: [issosm, issosm_zero, issosm_fd]
