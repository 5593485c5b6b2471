name: planar2_super_twisting
description: >-
  The super-twisting algorithm on the two-link arm, Levant's explicit Euler step against the
  implicit one (Brogliato, Polyakov & Efimov 2020), with first_order_smc for contrast: a constant
  plus a sinusoidal torque disturbance, gains from the perturbation-derivative bound L
  (k1 = 2 sqrt(L), k2 = 1.1 L). No sensor noise, so the discretizations' own chattering shows:
  compare s_i and tau_i of the runs, and try --set sample_time=0.002 or 0.0001.
plant:
  type: planar_arm
  lengths: [1.0, 0.8]        # m
  masses: [2.0, 1.8]         # kg
  viscous_friction: [0.5, 0.3]   # N·m·s/rad, known to the nominal model (the inner loop's n_hat)
initial_state:
  q: [-1.5707963267948966, 0.0]
trajectory:
  type: quintic
  q1: [0.0, 1.5707963267948966]
  t0: 0.5
  duration: 2.0
sample_time: 0.001   # s
duration: 4.0        # s
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
torque_disturbances:
  - kind: constant
    amplitude: [2.0, -1.0]      # N·m
  - kind: sinusoid
    amplitude: [3.0, 1.5]       # N·m
    frequency: [6.0, 9.0]       # rad/s
controllers:
  # L: |d(M^-1 d)/dt| <= about 2 x |M^-1| x (18, 13.5) N·m/s, rounded up
  - {name: sta_explicit, type: super_twisting, discretization: explicit, L: [100, 200]}
  - {name: sta_implicit, type: super_twisting, discretization: implicit, L: [100, 200]}
  - {name: first_order_smc, type: first_order_smc, K: 10.0}
