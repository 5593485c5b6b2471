name: galicki2015_edda_model_error
description: >-
  Galicki 2015's experiment 3 (EDDA arm, 1e-8 rad measurement noise, every controller of
  scenarios/galicki2015/experiment3.yaml) with the plant's four inertial parameters theta each
  drawn within ±20 % of the (STAND-IN) nominal theta, 30 draws with a new noise seed each. A draw
  whose theta is not physical (theta1 theta3 - theta3^2 - 0.09 theta4^2 <= 0) is recorded as an
  invalid run, not run.
scenario: ../galicki2015/experiment3.yaml
seed: 2015
draws: 30
vary:
  - key: plant.theta             # written out first (the scenario takes the type's default)
    set: [[1.103, 2.9362, 0.3658, 1.1712]]
  - key: plant.theta
    scale: {uniform: [0.8, 1.2]}
    per_element: true
