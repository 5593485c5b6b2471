name: wang2020_siso_axis
description: >-
  Wang 2020 §4.1: the SISO axis m x'' + c x' = tau + d (m = 6.7, c = 2400, d = 10 sin 10t) as a
  regulator (x_d = 0, x0 = 0), the five controllers of Table 1 with lambda1 = eta = 10, k1 = 20,
  k2 = 0.35, k3 = 0.01; each with the literal explicit-Euler SPO and with the exact SPO.
  STAND-INS (the paper gives none): sample time 1 ms; duration 5 s; SPO eps0 = 1e-3, g1 = 1,
  g2 = 400 (g1/eps0 = 10 eta^2, g2/g1 = 4 eta^2: critically damped eq. (17)).
plant:
  type: siso_axis
  mass: 6.7        # kg m^2
  damping: 2400.0  # kg m^2 / s
sample_time: 0.001   # s: STAND-IN, the paper does not state it
duration: 5.0        # s: STAND-IN (Figure 3's span is not legible)
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
trajectory:
  type: constant
  q: 0.0
torque_disturbances:
  - kind: sinusoid
    amplitude: 10.0   # N m
    frequency: 10.0   # rad/s
metrics:
  settling_band: 1.0e-5
controllers:
  # the working discretization: exact SPO, quadratic feed between samples
  - {name: SMCSPO, preset: SMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact, spo_feed: quadratic}
  - {name: TSMCSPO, preset: TSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact, spo_feed: quadratic}
  - {name: FOSMCSPO, preset: FOSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact, spo_feed: quadratic}
  - {name: FOTSMCSPO, preset: FOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact, spo_feed: quadratic}
  - {name: FFOTSMCSPO, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact, spo_feed: quadratic}
  # the literal discretization: explicit Euler, measurement held over the sample
  - {name: SMCSPO_euler, preset: SMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: explicit_euler,
     spo_feed: hold}
  - {name: TSMCSPO_euler, preset: TSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: explicit_euler,
     spo_feed: hold}
  - {name: FOSMCSPO_euler, preset: FOSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: explicit_euler,
     spo_feed: hold}
  - {name: FOTSMCSPO_euler, preset: FOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: explicit_euler,
     spo_feed: hold}
  - {name: FFOTSMCSPO_euler, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35, k3: 0.01, m_o: 6.7, c_o: 2400,
     epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: explicit_euler,
     spo_feed: hold}
figures:   # what is drawn together (docs/reports.md)
  - name: figure3
    title: "Figure 3: the five laws, exact SPO"
    controllers: [SMCSPO, TSMCSPO, FOSMCSPO, FOTSMCSPO, FFOTSMCSPO]
    zoom: [2.0, 5.0]
  - name: euler
    title: the five laws with the literal explicit-Euler SPO
    controllers: [SMCSPO_euler, TSMCSPO_euler, FOSMCSPO_euler, FOTSMCSPO_euler, FFOTSMCSPO_euler]
