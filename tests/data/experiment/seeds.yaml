# Seeds: eight runs, each with its own seed.
name: seeds
scenarios: [small_nest.yaml]
grid:
  robots: [2, 3]
  strategy: [partitioned, non_partitioned]
repetitions: 2
seed: 7
