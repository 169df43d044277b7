# A small E1 sweep that runs in well under a minute on two cores: three group
# sizes, both strategies, both arenas, three repetitions, ten simulated
# minutes each. `swarmsim sweep` it, then `swarmsim report` its folder.
name: e1_quick
scenarios: [narrow_nest.yaml, wide_nest.yaml]
parameters:
  control_steps: 3000      # ten simulated minutes
grid:
  robots: [6, 12, 18]
  strategy: [partitioned, non_partitioned]
repetitions: 3
seed: 2024
time_limit: 300
out: results/e1_quick
