name: planar2_adaptive_super_twisting
description: >-
  The adaptive-gain super-twisting controller (Shtessel, Taleb & Plestan 2012) on the two-link
  arm: no perturbation bound is given; the gains alpha_i, beta_i (logged) grow until |s_i| stays
  near the boundary mu, stop, and grow again when the sinusoidal disturbance is joined by a
  four times larger one at t = 2.5 s. The fixed-gain super_twisting with L set for the first
  disturbance only is beside it.
plant:
  type: planar_arm
  lengths: [1.0, 0.8]        # m
  masses: [2.0, 1.8]         # kg
initial_state:
  q: [-1.5707963267948966, 0.0]
trajectory:
  type: sinusoid             # q0 + A (1 - cos 2t): starts at rest on q0
  offset: [-1.2707963267948966, 0.3]
  amplitude: [0.3, 0.3]
  omega: [2.0, 2.0]
  phase: [-1.5707963267948966, -1.5707963267948966]
sample_time: 0.001   # s
duration: 5.0        # s
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
seed: 3
sensors:
  position_noise_std: 1.0e-5    # rad
  velocity_noise_std: 1.0e-4    # rad/s
torque_disturbances:
  - kind: sinusoid
    amplitude: [2.0, 1.0]       # N·m
    frequency: [5.0, 5.0]       # rad/s
  - kind: sinusoid
    amplitude: [8.0, 4.0]       # N·m, from t = 2.5 s
    frequency: [5.0, 5.0]
    start_time: 2.5
controllers:
  - {name: adaptive_sta, type: adaptive_super_twisting, mu: 0.01}
  - {name: sta_fixed_L, type: super_twisting, L: [40, 80]}
