name: planar2_noise_delay_disturbance
description: >-
  The two-link arm under realistic sampled-data conditions: encoder quantization and noise,
  velocities by backward difference, one sample of measurement and of actuation delay, a
  sinusoidal torque disturbance and a 20 % heavier link 2 than the controllers' model.
plant:
  type: planar_arm
  lengths: [1.0, 0.8]        # m
  masses: [2.0, 1.8]         # kg: link 2 is 20 % heavier than the nominal model below
  viscous_friction: [0.5, 0.3]   # N·m·s/rad, unknown to the controllers
  torque_limit: [60.0, 30.0] # N·m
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
seed: 42
sensors:
  position_noise_std: 2.0e-5    # rad
  position_quantum: 1.0e-5      # rad (a 19-bit encoder)
  velocity: backward_difference
  delay: 1                      # samples
actuation_delay: 1              # samples
torque_disturbances:
  - kind: sinusoid
    amplitude: [3.0, 1.5]       # N·m
    frequency: [6.0, 9.0]       # rad/s
metrics:
  settling_band: 0.001  # rad
controllers:
  - name: pd_gravity
    type: pd
    kp: [400.0, 200.0]
    kd: [40.0, 20.0]
    gravity_compensation: true
    model: &nominal
      type: planar_arm
      lengths: [1.0, 0.8]
      masses: [2.0, 1.5]
  - name: computed_torque
    type: computed_torque
    kp: 400.0
    kd: 40.0
    model: *nominal
