# Ferrara & Incremona 2015, Table III at fair gains: `robosmc reproduce ferrara2015 --tuned`
# (docs/tuning.md). PD, SSOSM and ISSOSM on the COMAU SMART3-S2 STAND-IN (Table II gains, held
# noise; the PD's kp = 100, kd = 20 are a STAND-IN: the paper gives none), each tuned by
# robosmc tune with the same budget on the same objective (||e||_RMS on one 0.01 rad scale, 40
# training noise seeds), then all six (paper and tuned gains) run on 50 held-out seeds.
name: ferrara2015_fair_gains
description: >-
  Table III (||e||_RMS: ISSOSM < SSOSM < PD) re-asked with every controller tuned under one
  budget; paper gains against tuned gains on the same held-out noise seeds.
scenario: ../ferrara2015/comau_table2_held_noise.yaml
objective: ferrara2015_table3.yaml
budget: 4000   # closed-loop runs per controller: 100 evaluations of 40 draws
controllers: [pd, ssosm, issosm]
claims:
  - text: SSOSM has a lower ||e||_RMS than PD (Table III)
    ordered: [ssosm, pd]
  - text: ISSOSM has a lower ||e||_RMS than SSOSM (Table III)
    ordered: [issosm, ssosm]
  - text: ISSOSM has the lowest ||e||_RMS of the three (Table III)
    lowest: [issosm, ssosm, pd]
metrics: [rms_norm, chattering]
