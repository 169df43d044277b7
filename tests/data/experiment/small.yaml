# Four short runs: what runSweep tests run, resume and index.
name: small
scenarios: [small_nest.yaml]
parameters:
  control_steps: 300
grid:
  robots: [2, 3]
  strategy: [partitioned, non_partitioned]
repetitions: 1
seed: 11
