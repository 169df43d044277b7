name: list_in_axis
scenarios: [small_nest.yaml]
grid:
  robots: [[1], two]
repetitions: 1
