# Wang 2020, Table 2 over an ensemble of initial states: `robosmc reproduce wang2020`, section (f)
# (docs/wang2020.md, "Table 2 over an ensemble"; the campaign keys: docs/campaigns.md).
#
# Why an ensemble. The identified-model runs of ../wang2020/panda_7dof.yaml chatter at the torque
# limit on joints 1 and 3 and are chaotic: section (e) of the reproduction starts them from
# q(0) + k * 1e-12 rad and an MAE entry of Table 2 moves by up to 22 %. One run's table is one draw
# from a distribution; this campaign samples that distribution, and the reproduction states each
# ordering claim as the share of draws in which it holds.
#
# What is varied: q(0) only, each of the 7 joints by its own offset drawn from N(0, (1e-9 rad)^2)
# (add, per element). The size is a choice, labelled here: 1e-9 rad is about 10^6-10^7 ulps of
# q(0) (so no draw rounds back to the base state: a real change of the state, not of its last
# bit) and thousands of times below one count of a 20-bit joint encoder (2 pi / 2^20 = 6e-6 rad),
# so every draw is physically the same experiment. Chaos amplifies any such offset to the same
# spread (section (e) reaches it from 1e-12 rad already), so within that range the size does not
# matter; the non-chaotic paper-model runs are not in this campaign.
#
# noise_seed: fixed. The Panda scenario has no sensor noise and no random disturbance, so the
# seed would change nothing; `fixed` keeps the scenario's seed and says so: the draws differ in
# q(0) alone, and the spread is the chaos alone.
#
# Cost: one draw is the five Table 2 controllers over 37.5 s at 2 ms (about 6-10 s of wall time
# on a shared 2-core machine); 30 draws are a few minutes, shorter with --jobs.
name: wang2020_table2_ensemble
description: >-
  Wang 2020 Table 2 (the five presets, identified diagonal model, exact SPO) on the Panda over 30
  draws of q(0) + N(0, (1e-9 rad)^2) per joint; noise seed fixed (the scenario has no noise).
scenario: ../wang2020/panda_7dof.yaml
controllers: [FFOTSMCSPO, FOTSMCSPO, TSMCSPO, FOSMCSPO, SMCSPO]
seed: 1
draws: 30
noise_seed: fixed
vary:
  - key: initial_state.q
    add: {normal: [0.0, 1.0e-9]}   # rad, per joint: a perturbation far below any physical one
    per_element: true
statistics:
  bootstrap_resamples: 2000
  confidence_level: 0.95
