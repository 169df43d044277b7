name: same_name
scenarios:
  - small_nest.yaml
  - ../experiment/small_nest.yaml
repetitions: 1
