# Galicki 2015, experiment 3 (experiment 1 plus 1e-8 N(0,1) noise on the measured q) over an
# ensemble of noise seeds: `robosmc reproduce galicki2015`, section "Experiment 3 over an ensemble"
# (docs/galicki2015.md; the campaign keys: docs/campaigns.md).
#
# What is varied: the noise seed only (plain draws, noise_seed: per_run): draw d runs with the
# seed derived from (seed, d), so the draws are independent noise realisations and the five
# controllers of a draw see the same one (paired comparisons). EDDA with the STAND-IN theta
# (NOTES.md §2), h = 1e-4 s, 8 s, as the scenario file says. The reproduction's 5-seed table uses
# seeds 1..5; these are other seeds.
#
# Cost: one draw (five controllers, the two literal ones diverge within 0.11 s) is about 1 s.
name: galicki2015_experiment3_ensemble
description: >-
  Galicki 2015 experiment 3 on EDDA (STAND-IN theta): 1e-8 N(0,1) noise on q, 50 noise seeds;
  literal and implicit u_r, exact derivatives and the differentiator, first-order SMC baseline.
scenario: ../galicki2015/experiment3.yaml
seed: 1
draws: 50
noise_seed: per_run
statistics:
  bootstrap_resamples: 2000
  confidence_level: 0.95
