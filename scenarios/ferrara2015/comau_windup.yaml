name: ferrara2015_comau_windup
description: >-
  Anti-windup (issue 15): the COMAU SMART3-S2 stand-in with Table I's gains on the cubic
  (0,0,0) -> (pi/6, pi/4, -pi/4) in 2 s, no noise, torque limits (400, 250, 60) N m on the plant
  and the controller, and a blocked arm: an opposing torque of (-440, -275, -66) N m, 1.1 times
  the limits, from t = 0.5 s to t = 1.5 s. u = int w of (39) unprotected (none), clamped (the
  default) and back-calculated (k_aw = 10 1/s), for SSOSM and ISSOSM.
  NOT IN THE PAPER: the limits, the push and its timing are this tool's test case; the arm's
  parameters are the stand-ins of comau_table1_*.yaml (NOTES.md §3).
plant:
  type: comau_smart3
  torque_limit: [400.0, 250.0, 60.0]   # N m (not in the paper)
trajectory:
  type: cubic
  q1: [0.5235987755982988, 0.7853981633974483, -0.7853981633974483]  # (pi/6, pi/4, -pi/4)
  t0: 0.0
  duration: 2.0
sample_time: 0.001
duration: 5.0
integrator: {type: dopri5}
torque_disturbances:
  - kind: constant        # the blocked arm
    amplitude: [-440.0, -275.0, -66.0]
    start_time: 0.5
    end_time: 1.5
controllers:
  - {name: ssosm_none, type: ssosm, m: 10.0, alpha_star: 0.9, u_max: [630.0, 2130.0, 10250.0],
     t0: 0.1, torque_limit: plant, anti_windup: none}
  - {name: ssosm_clamp, type: ssosm, m: 10.0, alpha_star: 0.9, u_max: [630.0, 2130.0, 10250.0],
     t0: 0.1, torque_limit: plant, anti_windup: clamp}
  - {name: ssosm_back_calculation, type: ssosm, m: 10.0, alpha_star: 0.9,
     u_max: [630.0, 2130.0, 10250.0], t0: 0.1, torque_limit: plant,
     anti_windup: back_calculation, anti_windup_gain: 10.0}
  - {name: issosm_none, type: issosm, m: 10.0, alpha_star: 0.9, u_max: [630.0, 2130.0, 10250.0],
     t0: 0.1, tf: 2.0, torque_limit: plant, anti_windup: none}
  - {name: issosm_clamp, type: issosm, m: 10.0, alpha_star: 0.9,
     u_max: [630.0, 2130.0, 10250.0], t0: 0.1, tf: 2.0, torque_limit: plant, anti_windup: clamp}
  - {name: issosm_back_calculation, type: issosm, m: 10.0, alpha_star: 0.9,
     u_max: [630.0, 2130.0, 10250.0], t0: 0.1, tf: 2.0, torque_limit: plant,
     anti_windup: back_calculation, anti_windup_gain: 10.0}
