name: ferrara2015_comau_model_error
description: >-
  Ferrara & Incremona 2015's COMAU arm with held acceleration noise (every controller of
  scenarios/ferrara2015/comau_table1_held_noise.yaml) when the plant's link masses differ from the
  controllers' model: each of the three masses drawn within ±20 % of the (STAND-IN) nominal
  masses, 100 draws with a new noise seed each.
scenario: ../ferrara2015/comau_table1_held_noise.yaml
seed: 2015
draws: 100
vary:
  - key: plant.masses            # written out first (the scenario takes the type's default)
    set: [[20.0, 12.0, 3.0]]
  - key: plant.masses
    scale: {uniform: [0.8, 1.2]}
    per_element: true
