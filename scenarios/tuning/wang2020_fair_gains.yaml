# Wang 2020 Table 2 at fair gains: `robosmc reproduce wang2020 --tuned` (docs/tuning.md). The five
# presets (the paper's gains, the identified diagonal model, exact SPO) and two baselines the paper
# does not run (PD + gravity compensation and computed torque, STAND-IN gains at 10 rad/s; see
# ../wang2020/panda_7dof_fair_gains.yaml) on the Panda, each tuned by robosmc tune with the same
# budget on the same objective (wang2020_table2.yaml: ||e||_RMS + the saturated share, 4 training
# draws of q(0)), then all fourteen on 10 held-out draws.
#
# Cost: a Panda run is about 0.8 s of one core; 7 controllers x 200 runs + 2 x 70 held-out runs
# are about 13 min with --jobs 2.
name: wang2020_fair_gains
description: >-
  Table 2's ordering (FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO) re-asked with every
  law tuned under one budget, with PD and computed torque beside them, on held-out draws of q(0).
scenario: ../wang2020/panda_7dof_fair_gains.yaml
objective: wang2020_table2.yaml
budget: 200   # closed-loop runs per controller: 50 evaluations of 4 draws
controllers: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO, pd, computed_torque]
claims:
  - text: FFOTSMCSPO has the lowest ||e||_RMS of the five presets (Table 2)
    lowest: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO]
  - text: "the paper's ordering FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (||e||_RMS)"
    ordered: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO]
  - text: "NOT A CLAIM OF THE PAPER: FFOTSMCSPO has a lower ||e||_RMS than PD"
    ordered: [FFOTSMCSPO, pd]
  - text: "NOT A CLAIM OF THE PAPER: FFOTSMCSPO has a lower ||e||_RMS than computed torque"
    ordered: [FFOTSMCSPO, computed_torque]
metrics: [rms_norm, saturation, chattering]
