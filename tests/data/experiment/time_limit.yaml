# Two runs far longer than their time limit.
name: time_limit
scenarios: [small_nest.yaml]
parameters:
  control_steps: 1000000
  robots: 4
repetitions: 2
time_limit: 0.2
