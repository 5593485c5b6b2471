name: planar2_pd_vs_computed_torque
description: >-
  Two-link planar arm in a vertical plane: PD, PD with gravity compensation and computed torque
  tracking a quintic swing-up from hanging down; exact model, no noise.
# the arm of robots/planar2.xml: uniform rods, angles from the +x axis, gravity along -y
plant:
  type: planar_arm
  lengths: [1.0, 0.8]        # m
  masses: [2.0, 1.5]         # kg
  torque_limit: [60.0, 30.0] # N·m
initial_state:
  q: [-1.5707963267948966, 0.0]  # hanging down
trajectory:
  type: quintic
  q1: [0.0, 1.5707963267948966]
  t0: 0.5
  duration: 2.0
sample_time: 0.001   # s
duration: 4.0        # s
integrator: {type: dopri5}   # tolerance 1e-10: error-controlled, friction events (docs/scenarios.md)
seed: 1
metrics:
  settling_band: 0.001  # rad
controllers:
  - name: pd
    type: pd
    kp: [400.0, 200.0]   # N·m/rad
    kd: [40.0, 20.0]     # N·m·s/rad
  - name: pd_gravity
    type: pd
    kp: [400.0, 200.0]
    kd: [40.0, 20.0]
    gravity_compensation: true
  - name: computed_torque
    type: computed_torque
    kp: 400.0   # 1/s², ω = 20 rad/s
    kd: 40.0    # 1/s, ζ = 1
