name: empty_axis
scenarios: [small_nest.yaml]
grid:
  robots: [2, 3]
  strategy: []
repetitions: 1
