# small.yaml with longer runs: the same run ids and seeds, but other runs.
name: small
scenarios: [small_nest.yaml]
parameters:
  control_steps: 400
grid:
  robots: [2, 3]
  strategy: [partitioned, non_partitioned]
repetitions: 1
seed: 11
