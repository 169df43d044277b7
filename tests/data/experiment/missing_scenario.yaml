name: missing_scenario
scenarios:
  - small_nest.yaml
  - no_such_scenario.yaml
repetitions: 1
