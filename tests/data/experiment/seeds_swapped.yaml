# seeds.yaml with the grid axes in the other order.
name: seeds
scenarios: [small_nest.yaml]
grid:
  strategy: [partitioned, non_partitioned]
  robots: [2, 3]
repetitions: 2
seed: 7
