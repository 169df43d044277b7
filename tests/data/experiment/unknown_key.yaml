name: unknown_key
scenarios: [small_nest.yaml]
grid:
  robots: [2, 3]
repetitions: 1
repetition: 2
