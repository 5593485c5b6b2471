name: planar2_boundary_layer_smc
description: >-
  First-order SMC with a boundary layer against the relay it smooths (first_order_smc, same
  Lambda and K): the relay chatters at 2K every sample once sliding; sat(s/phi) gives a
  continuous torque and an error set by phi (two widths). The sampled layer is stable while
  h K lambda_max(M^-1)/phi < 2 (here about 0.02/phi).
plant:
  type: planar_arm
  lengths: [1.0, 0.8]        # m
  masses: [2.0, 1.8]         # kg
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
seed: 5
sensors:
  position_noise_std: 1.0e-5    # rad
  velocity_noise_std: 1.0e-4    # rad/s
torque_disturbances:
  - kind: sinusoid
    amplitude: [3.0, 1.5]       # N·m
    frequency: [6.0, 9.0]       # rad/s
controllers:
  - {name: relay, type: first_order_smc, K: 8.0}
  - {name: narrow_layer, type: boundary_layer_smc, K: 8.0, phi: 0.05}
  - {name: wide_layer, type: boundary_layer_smc, K: 8.0, phi: 0.2}
