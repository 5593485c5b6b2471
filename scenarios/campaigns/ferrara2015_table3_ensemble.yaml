# Ferrara & Incremona 2015, Table III's ordering ISSOSM < SSOSM < PD over an ensemble of noise
# seeds: `robosmc reproduce ferrara2015`, section "Table III over an ensemble" (docs/ferrara2015.md;
# the campaign keys: docs/campaigns.md).
#
# Which scenario. Table III reports the paper's EXPERIMENTS, which ran with the gains of Table II
# (U_max = (630, 1820, 15230)); ../ferrara2015/comau_table2_held_noise.yaml is those gains in
# simulation on the COMAU STAND-IN model (NOTES.md §3), with the paper's noise model (uniform
# acceleration noise |eta| <= (20, 80, 100) redrawn every sample and held).
#
# What is varied: the noise seed only (plain draws, noise_seed: per_run): draw d runs with the
# seed derived from (seed, d), so the 200 draws are 200 independent noise realisations, and all
# five controllers of a draw see the same one (the comparisons are paired by draw). The
# reproduction's 10-seed tables use seeds 1..10; these are other seeds.
#
# Cost: one draw (five controllers, 3 s at 1 ms) is a fraction of a second.
name: ferrara2015_table3_ensemble
description: >-
  Ferrara 2015 Table III's ordering on the COMAU stand-in, Table II gains, held uniform noise,
  200 noise seeds (PD, SSOSM and ISSOSM with its three sdot(t0) choices).
scenario: ../ferrara2015/comau_table2_held_noise.yaml
seed: 1
draws: 200
noise_seed: per_run
statistics:
  bootstrap_resamples: 2000
  confidence_level: 0.95
