name: wang2020_siso_axis_windup
description: >-
  Anti-windup (issue 15): the SISO axis of Wang 2020 §4.1 (m = 6.7, c = 2400)
  as a regulator (x_d = 0) with a 300 N m torque limit on the plant and the controller, pushed by
  a -600 N m torque (twice the limit: the axis cannot be held) from t = 1 s to t = 3 s, then
  released; the paper's d = 10 sin 10t throughout.
  FFOTSMCSPO with the paper's window memory and with full memory, unprotected (anti_windup: none,
  the default) and with clamp (the reaching operator D^(2-beta-alpha) fed a held input).
  NOT IN THE PAPER: the limit, the push and its timing are this tool's test case. The other
  stand-ins are siso_axis.yaml's (1 ms, SPO eps0 = 1e-3, g1 = 1, g2 = 400).
plant:
  type: siso_axis
  mass: 6.7           # kg m^2
  damping: 2400.0     # kg m^2 / s
  torque_limit: 300.0  # N m (not in the paper)
sample_time: 0.001    # s: STAND-IN, as siso_axis.yaml
duration: 8.0         # s
integrator: {type: dopri5}
trajectory:
  type: constant
  q: 0.0
torque_disturbances:
  - kind: constant      # the push: twice the limit, for 2 s
    amplitude: -600.0   # N m
    start_time: 1.0
    end_time: 3.0
  - kind: sinusoid
    amplitude: 10.0   # N m
    frequency: 10.0   # rad/s
metrics:
  settling_band: 1.0e-5
controllers:
  - {name: window_none, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
     torque_limit: plant, anti_windup: none}
  - {name: window_clamp, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
     torque_limit: plant, anti_windup: clamp}
  - {name: full_none, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
     memory: full, memory_duration: 8.0, torque_limit: plant, anti_windup: none}
  - {name: full_clamp, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20,
     k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
     memory: full, memory_duration: 8.0, torque_limit: plant, anti_windup: clamp}
