# small.yaml with another base seed: a different sweep.
name: small
scenarios: [small_nest.yaml]
parameters:
  control_steps: 300
grid:
  robots: [2, 3]
  strategy: [partitioned, non_partitioned]
repetitions: 1
seed: 12
