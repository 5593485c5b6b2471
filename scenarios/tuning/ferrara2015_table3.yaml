# robosmc tune's objective for Ferrara 2015 Table III (docs/tuning.md): ||e||_RMS alone, the
# metric of the table, on 40 noise seeds of ../ferrara2015/comau_table2_held_noise.yaml; judged on
# 50 others. The same file for every controller compared (PD, SSOSM, ISSOSM), with one budget:
#   robosmc tune scenarios/ferrara2015/comau_table2_held_noise.yaml --controller pd \
#       --budget 4000 --objective scenarios/tuning/ferrara2015_table3.yaml --out out/tune/pd --jobs 2
weights: {rms: 1.0, chattering: 0.0, energy: 0.0, saturation: 1.0, failure: 1000.0}
scales: {rms: 0.01}   # rad: one scale for every controller (SSOSM's Table III value is 0.0092)
training: {draws: 40, seed: 1}     # the noise seeds are the campaign room's, from this master seed
held_out: {draws: 50, seed: 1001}  # other seeds: draws the search never saw
