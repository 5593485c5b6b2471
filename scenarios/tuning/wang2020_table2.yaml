# robosmc tune's objective for Wang 2020 Table 2 at fair gains (docs/tuning.md): ||e||_RMS on one
# 0.002 rad scale for every controller (FFOTSMCSPO's at the paper's gains is 1.9e-3 rad), plus the
# share of samples at the torque limit (the presets chatter there on joints 1 and 3); a run whose
# max |e| passes 0.1 rad has lost the arm and fails. The draws are q(0) + N(0, (1e-9 rad)^2) per
# joint, as in ../campaigns/wang2020_table2_ensemble.yaml (the runs are chaotic: a draw is one
# sample of that spread; the scenario has no noise, so the seed changes nothing).
weights: {rms: 1.0, chattering: 0.0, energy: 0.0, saturation: 1.0, failure: 1000.0}
scales: {rms: 0.002}
error_bound: 0.1
training: {draws: 4, seed: 1}
held_out: {draws: 10, seed: 1001}
vary:
  - key: initial_state.q
    add: {normal: [0.0, 1.0e-9]}
    per_element: true
# a per-joint gain list is searched as one factor on the paper's list (its ratios between joints
# kept): five dimensions for a preset (lambda1, eta, k1, k2, k3), two for PD, two for computed torque
list_gains: one_factor
