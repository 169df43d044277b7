name: two_bad_axes
scenarios: [small_nest.yaml]
grid:
  robts: [2, 3]
  strategy: []
repetitions: 1
