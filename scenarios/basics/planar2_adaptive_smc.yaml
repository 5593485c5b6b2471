name: planar2_adaptive_smc
description: >-
  Adaptive-gain first-order SMC (Plestan et al. 2010) against first_order_smc with a fixed gain
  set for the first disturbance: the adapted K_i (logged) follows the disturbance, and grows when
  a four times larger one joins at t = 2.5 s, where the fixed gain loses the sliding mode. The
  band epsilon must be wider than the sampled relay's swing h K lambda_max(M^-1) (about 0.1 rad/s
  here after the step): with --set controllers.adaptive_smc.epsilon=0.05 the gain runs away and
  the run diverges at t = 4.9 s.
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
seed: 4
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
  - {name: adaptive_smc, type: adaptive_smc, epsilon: 0.15}
  - {name: fixed_K, type: first_order_smc, K: 4.0}
