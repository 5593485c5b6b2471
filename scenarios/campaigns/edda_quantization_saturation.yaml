name: edda_quantization_saturation
description: >-
  Coarser encoders and weaker motors on the EDDA arm with every controller
  (scenarios/compare/edda.yaml): the position quantum on a grid from none to 1e-3 rad, and a
  torque limit of 100 N m (above every controller's peak |tau| on this run but FFOTSMCSPO's
  132 N m), 50 and 25 N m on both joints, 10 noise seeds per grid point.
scenario: ../compare/edda.yaml
seed: 405
draws: 10
error_bound: 0.1   # rad on max |e|
vary:
  - key: sensors.position_quantum
    set: [0.0, 1.0e-5, 1.0e-4, 1.0e-3]
  - key: plant.torque_limit
    set: [100.0, 50.0, 25.0]
