name: range_axis_refused
scenarios: [small_nest.yaml]
grid:
  robots: {from: 2, to: 3, step: 0.5}
repetitions: 1
