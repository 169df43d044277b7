# small.yaml with one more group size: extends small's folder with two runs.
name: small
scenarios: [small_nest.yaml]
parameters:
  control_steps: 300
grid:
  robots: [2, 3, 4]
  strategy: [partitioned, non_partitioned]
repetitions: 1
seed: 11
