# NOT IN THE PAPER (issue 17 item 1): is the Panda's inertial cross-coupling what breaks Table 2?
# docs/wang2020.md, mechanism 3 and "The coupling study"; `robosmc reproduce wang2020` section (g).
#
# The five Table 2 presets of ../wang2020/panda_7dof.yaml (identified diagonal model, exact SPO,
# the paper's gains), unchanged, on the Panda's rigid-body dynamics integrated by robosmc
# (plant type mujoco_rigid_body: the same MJCF's M(q) with armature, C q_dot + g and damping, by
# dopri5 at 1e-10; no joint-limit constraints) with M(q)'s off-diagonal terms scaled by
# c = 0, 0.25, 0.5, 0.75, 0.9, 1 (inertial_coupling; c = 0: each joint its own M_ii(q), no
# inertial coupling; c = 1: the arm; 0.9 beside the issue's quarters because a first look put the
# change between 0.75 and 1). The bias forces C q_dot + g stay the arm's at every c.
#
# Draws as the Table 2 ensemble (wang2020_table2_ensemble.yaml): q(0) + N(0, (1e-9 rad)^2) per
# joint, the scenario's seed fixed (the runs are chaotic where they chatter; the draws sample
# that). The draws are common to the grid points: draw d starts every c from the same q(0).
#
# Cost: 6 couplings x 10 draws x 5 controllers = 300 Panda runs of 37.5 s (about 1 s each on one
# core): about 3 min with --jobs 2.
name: wang2020_coupling
description: >-
  Wang 2020's five Table 2 presets on the Panda's rigid-body dynamics with the inertial coupling
  (M's off-diagonal terms) scaled by 0, 0.25, 0.5, 0.75, 0.9, 1; 10 draws of q(0) + N(0, (1e-9 rad)^2)
  per joint at each.
scenario: ../wang2020/panda_7dof.yaml
controllers: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO]
seed: 1
draws: 10
noise_seed: fixed
vary:
  - key: plant
    set:
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 0}
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 0.25}
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 0.5}
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 0.75}
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 0.9}
      - {type: mujoco_rigid_body, file: ../../robots/panda_arm_torque.xml, inertial_coupling: 1}
    labels: ["0", "0.25", "0.5", "0.75", "0.9", "1"]
  - key: initial_state.q
    add: {normal: [0.0, 1.0e-9]}   # rad, per joint, as the Table 2 ensemble
    per_element: true
statistics:
  bootstrap_resamples: 2000
  confidence_level: 0.95
