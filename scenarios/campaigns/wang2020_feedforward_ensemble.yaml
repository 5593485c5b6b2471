# NOT IN THE PAPER (issue 17 item 2): the five Wang 2020 presets with the model's feed-forward
# (tau = M(q) eta ubar + h, controllers *_ff of ../wang2020/panda_7dof.yaml) and with the
# bandwidth-limited SPO (*_bl), over the draws the Table 2 ensemble uses (q(0) + N(0, (1e-9 rad)^2)
# per joint; wang2020_table2_ensemble.yaml), to see whether their one-run orderings
# (docs/wang2020.md, "What works on a 7-DOF arm") survive the Panda's chaos.
# `robosmc campaign scenarios/campaigns/wang2020_feedforward_ensemble.yaml --jobs 2`
# Cost: one draw is ten Panda runs of 37.5 s (about 6 s on one core; 30 draws: ~90 s with --jobs 2).
name: wang2020_feedforward_ensemble
description: >-
  Wang 2020's five presets with the model's feed-forward and with a bandwidth-limited SPO on the
  Panda, 30 draws of q(0) + N(0, (1e-9 rad)^2) per joint.
scenario: ../wang2020/panda_7dof.yaml
controllers: [FFOTSMCSPO_ff, FOTSMCSPO_ff, TSMCSPO_ff, FOSMCSPO_ff, SMCSPO_ff,
              FFOTSMCSPO_bl, FOTSMCSPO_bl, TSMCSPO_bl, FOSMCSPO_bl, SMCSPO_bl]
seed: 1
draws: 30
noise_seed: fixed
vary:
  - key: initial_state.q
    add: {normal: [0.0, 1.0e-9]}   # rad, per joint, as the Table 2 ensemble
    per_element: true
statistics:
  bootstrap_resamples: 2000
  confidence_level: 0.95
