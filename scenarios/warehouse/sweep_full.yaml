# E6 over five repetitions of 30 simulated minutes (about 2 minutes a run on
# one core). `swarmsim sweep` it, then `swarmsim report` its folder: the
# same columns as sweep.yaml's.
name: e6
scenarios: [delivery_line.yaml]
repetitions: 5
seed: 1
time_limit: 1200
out: results/e6
