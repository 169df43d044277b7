# Three runs per value of `crash`: those with crash=true abort (signal 6).
name: crash
scenarios: [crash_scenario.yaml]
grid:
  crash: [false, true]
repetitions: 3
seed: 5
