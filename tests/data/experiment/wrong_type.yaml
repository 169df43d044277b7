name: wrong_type
scenarios: [../../../scenarios/interference/narrow_nest.yaml]
grid:
  robots: [2, two]
repetitions: 1
