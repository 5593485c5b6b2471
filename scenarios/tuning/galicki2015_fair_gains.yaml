# Galicki 2015 at fair gains: `robosmc reproduce galicki2015 --tuned` (docs/tuning.md). The
# implicit TSM with the differentiator (the working discretization of eq. (12)-(17), (25)) and the
# first-order SMC baseline on experiment 3, each tuned by robosmc tune with the same budget on the
# same objective (galicki2015_experiment3.yaml: ||e||_RMS + chattering, a STAND-IN cost), then
# both at the paper's and at the tuned gains on 20 held-out noise seeds.
name: galicki2015_fair_gains
description: >-
  The TSM's advantages over first-order SMC in final error and chattering re-asked with both
  laws tuned under one budget; paper gains against tuned gains on the same held-out noise seeds.
scenario: ../galicki2015/experiment3.yaml
objective: galicki2015_experiment3.yaml
budget: 400   # closed-loop runs per controller: 100 evaluations of 4 draws
controllers: [tsm_implicit_diff, first_order_smc]
claims:
  - text: tsm_implicit_diff has a lower final |e| (max joint) than first_order_smc
    ordered: [tsm_implicit_diff, first_order_smc]
    metric: final_abs
  - text: tsm_implicit_diff has a lower chattering than first_order_smc
    ordered: [tsm_implicit_diff, first_order_smc]
    metric: chattering
  - text: "NOT A CLAIM OF THE PAPER: tsm_implicit_diff has a lower ||e||_RMS than first_order_smc"
    ordered: [tsm_implicit_diff, first_order_smc]
    metric: rms_norm
metrics: [rms_norm, final_abs, chattering]
