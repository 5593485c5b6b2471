name: panda_payload
description: >-
  The 7-DOF Panda (MuJoCo) with every controller of scenarios/compare/panda.yaml carrying an
  unknown payload at its end effector: a point mass drawn uniformly in 0 to 3 kg on the plant, the
  controllers' models without it (the scenario's model-based controllers use the plant's own
  model, so their models are written out first, as the plant without a payload; FFOTSMCSPO and
  SMCSPO know only their diagonal M_o either way), 40 draws with a new noise seed each. rms|e|
  against the drawn mass is in the report's figure fig_campaign_vs_7.
scenario: ../compare/panda.yaml
seed: 3
draws: 40
error_bound: 0.05   # rad on max |e|
vary:
  - key: controllers.pd.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.computed_torque.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.inner_loop_pd.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.first_order_smc.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.galicki_tsm.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.ssosm.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: controllers.issosm.model
    set: [{type: mujoco, file: ../../robots/panda_arm_torque.xml}]
  - key: plant.payload_mass
    set: {uniform: [0.0, 3.0]}
