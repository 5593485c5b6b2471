name: siso_axis_pd_then_ffotsmc_spo
description: >-
  A switch of controller on Wang 2020's SISO axis (m x'' + c x' = tau + d, m = 6.7, c = 2400,
  d = 10 sin 10t): a PD tracks a 0.1 rad sine for 1 s, then FFOTSMCSPO (Table 1's gains, the
  exact SPO) takes over, blended from the PD's command over 0.1 s; beside it, the same switch
  without the blend (the jump of a cold start) and each law alone. The PD's gains are not the
  paper's (it has no PD): a STAND-IN tuned by hand to track within 1 mrad.
plant:
  type: siso_axis
  mass: 6.7        # kg m^2
  damping: 2400.0  # kg m^2 / s
sample_time: 0.001   # s
duration: 2.0        # s
integrator: {type: dopri5}
trajectory:
  type: sinusoid
  amplitude: 0.1   # rad
  omega: 2.0       # rad/s
torque_disturbances:
  - kind: sinusoid
    amplitude: 10.0   # N m
    frequency: 10.0   # rad/s
controllers:
  - name: pd_then_ffotsmcspo
    type: switch
    at: 1.0
    blend_time: 0.1
    first: {type: pd, kp: 2.0e5, kd: 2.0e3}   # STAND-IN gains
    then: {type: ffotsmc_spo, preset: FFOTSMCSPO, lambda1: 10, eta: 10, k1: 20, k2: 0.35,
           k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
           spo_method: exact, spo_feed: quadratic}
  - name: pd_then_ffotsmcspo_unblended
    type: switch
    at: 1.0
    blend_time: 0.0
    first: {type: pd, kp: 2.0e5, kd: 2.0e3}
    then: {type: ffotsmc_spo, preset: FFOTSMCSPO, lambda1: 10, eta: 10, k1: 20, k2: 0.35,
           k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0,
           spo_method: exact, spo_feed: quadratic}
  - {name: pd, type: pd, kp: 2.0e5, kd: 2.0e3}
  - {name: FFOTSMCSPO, preset: FFOTSMCSPO, type: ffotsmc_spo, lambda1: 10, eta: 10, k1: 20, k2: 0.35,
     k3: 0.01, m_o: 6.7, c_o: 2400, epsilon0: 1.0e-3, g1: 1.0, g2: 400.0, spo_method: exact,
     spo_feed: quadratic}
