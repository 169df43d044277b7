name: undeclared
scenarios: [../../../scenarios/interference/narrow_nest.yaml]
grid:
  robots: [2, 4]
  speed: [1, 2]
repetitions: 1
