name: range_axis
scenarios: [small_nest.yaml]
grid:
  robots: {from: 2, to: 4}
  control_steps: {from: 100, to: 200, step: 50}
repetitions: 1
