name: empty_grid
scenarios: [small_nest.yaml]
grid: {}
repetitions: 1
