name: panda_computed_torque_via_points
description: >-
  7-DOF Panda arm (MuJoCo) tracking a pick-and-place via-point trajectory: computed torque on the
  exact MuJoCo model against PD with gravity compensation, 1 kHz control, Panda torque limits.
plant:
  type: mujoco
  file: ../../robots/panda_arm_torque.xml
initial_state:
  q: [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]   # the model's "home" keyframe
trajectory:
  type: via_points
  times: [0.0, 1.5, 2.5, 4.5, 6.5]     # s: home, approach, pick, assemble, home
  points:
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]
    - [0.5, 0.3, 0.0, -1.9, 0.0, 2.2, -0.3]
    - [0.5, 0.45, 0.0, -2.0, 0.0, 2.45, -0.3]
    - [-0.4, 0.2, 0.2, -1.7, 0.3, 1.9, 0.5]
    - [0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853]
sample_time: 0.001   # s
duration: 8.0        # s
substeps: 1          # MuJoCo RK4 at 1 ms, as in the model file
seed: 1
controllers:
  - name: computed_torque
    type: computed_torque
    kp: 400.0   # 1/s², ω = 20 rad/s
    kd: 40.0    # 1/s, ζ = 1
  - name: pd_gravity
    type: pd
    kp: [600.0, 600.0, 600.0, 600.0, 250.0, 150.0, 50.0]   # N·m/rad
    kd: [50.0, 50.0, 50.0, 20.0, 20.0, 20.0, 10.0]         # N·m·s/rad
    gravity_compensation: true
