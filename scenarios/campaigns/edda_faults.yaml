name: edda_faults
description: >-
  Fault injection on the EDDA arm with every controller robosmc has (scenarios/compare/edda.yaml):
  each run injects one kind of fault through the whole 4 s run — corrupt readings (NaN, inf, a
  finite 1e30), dropouts (the last reading held, or no reading and no update), a stuck joint-1
  encoder for 0.2 s, half of joint 1's torque lost from t = 1 s, late commands — 80 draws per kind
  with a new noise seed each. Per controller: the share of runs that stay finite and within
  error_bound, the worst max |e| and every failing run's id (re-run it with --only). The
  probabilistic kinds fault about 2 % (5 % for dropouts) of the 4000 samples of each joint.
scenario: ../compare/edda.yaml
seed: 404
draws: 80
error_bound: 0.1   # rad on max |e| over the run: what "keeps tracking" means here
vary:
  - key: faults
    labels: [none, nan, inf, huge, hold, missing, stuck, actuator_loss, late]
    set:
      - []
      - [{kind: sensor_value, value: .nan, start: 0.0, duration: .inf, probability: 0.02}]
      - [{kind: sensor_value, value: .inf, start: 0.0, duration: .inf, probability: 0.02}]
      - [{kind: sensor_value, value: 1.0e30, start: 0.0, duration: .inf, probability: 0.02}]
      - [{kind: sensor_hold, start: 0.0, duration: .inf, probability: 0.05}]
      - [{kind: sensor_missing, start: 0.0, duration: .inf, probability: 0.05}]
      - [{kind: sensor_stuck, joints: [1], start: 1.0, duration: 0.2}]
      - [{kind: actuator_loss, joints: [1], fraction: 0.5, start: 1.0, duration: .inf}]
      - [{kind: late_sample, start: 0.0, duration: .inf, probability: 0.02}]
