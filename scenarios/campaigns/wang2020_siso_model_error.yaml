name: wang2020_siso_model_error
description: >-
  Wang 2020's hydraulic axis (scenarios/wang2020/siso_axis.yaml, every controller of it) when the
  plant is not the model the controllers were tuned on: the plant's m and c of eq. (36) each drawn
  within ±20 % of the nominal values, 100 draws, the scenario's noise with a new seed per draw.
scenario: ../wang2020/siso_axis.yaml
seed: 2020
draws: 100
vary:
  - key: plant.mass
    scale: {uniform: [0.8, 1.2]}
  - key: plant.damping
    scale: {uniform: [0.8, 1.2]}
