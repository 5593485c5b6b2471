# robosmc tune's objective for Galicki 2015's comparison (docs/tuning.md): the finite-time TSM
# against the first-order SMC baseline on experiment 3 (EDDA, STAND-IN theta, 1e-8 noise on q).
# The paper defines no cost; this one (a STAND-IN) weighs tracking and smoothness 1 : 1 on one
# scale for both laws: 0.1 rad of ||e||_RMS counts as much as 1e4 N m/s of chattering (the
# baseline's relay makes 6.3e5, the TSM 2.9e3 at the paper's gains).
weights: {rms: 1.0, chattering: 1.0, energy: 0.0, saturation: 1.0, failure: 1000.0}
scales: {rms: 0.1, chattering: 1.0e4}
error_bound: 3.0                   # rad: a run that leaves the arm this far has failed
training: {draws: 4, seed: 1}      # noise seeds from this master seed (the campaign room's)
held_out: {draws: 20, seed: 1001}
