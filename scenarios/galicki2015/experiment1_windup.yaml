name: galicki2015_experiment1_windup
description: >-
  Anti-windup (issue 15): Galicki 2015's experiment 1 (EDDA, STAND-IN theta, q_d = (cos t, sin t),
  the paper's gains, implicit u_r, exact derivatives) with torque limits (80, 40) N m on the plant
  and the controller, and a held-back arm: an opposing torque of (-45, -22) N m from t = 2 s to
  t = 4 s, which with gravity and D drives the law's command past the limits. (A larger push
  makes every mode run away: docs/galicki2015.md, anti-windup.) The integrators v = int v' of (17) and int w of (12)
  unprotected (none), clamped (the default) and back-calculated (k_aw = 10 1/s).
  NOT IN THE PAPER: the limits, the push and its timing are this tool's test case.
plant:
  type: edda
  torque_limit: [80.0, 40.0]   # N m (not in the paper)
initial_state:
  q: [-0.7853981633974483, 0.7853981633974483]
  qdot: [0.0, 0.0]
trajectory:
  type: sinusoid
  amplitude: [1.0, 1.0]
  omega: [1.0, 1.0]
  phase: [1.5707963267948966, 0.0]   # (cos t, sin t)
sample_time: 1.0e-4   # s, as experiment1.yaml
duration: 8.0         # s
integrator: {type: dopri5}
torque_disturbances:
  - kind: spring_damper   # experiment 1's D (see experiment1.yaml)
    stiffness: [-2.0, -2.0]
    damping: [-2.0, -2.0]
  - kind: constant        # the blocked arm
    amplitude: [-45.0, -22.0]
    start_time: 2.0
    end_time: 4.0
metrics:
  settling_band: 1.0e-3
controllers:
  - {name: tsm_none, type: galicki_tsm, robust_term: implicit, derivatives: exact,
     torque_limit: plant, anti_windup: none}
  - {name: tsm_clamp, type: galicki_tsm, robust_term: implicit, derivatives: exact,
     torque_limit: plant, anti_windup: clamp}
  - {name: tsm_back_calculation, type: galicki_tsm, robust_term: implicit, derivatives: exact,
     torque_limit: plant, anti_windup: back_calculation, anti_windup_gain: 10.0}
