# Twelve runs of a few tenths of a second each: the CLI interruption tests
# kill this sweep half-way and resume it.
name: cli_sweep
scenarios: [../../../scenarios/interference/narrow_nest.yaml]
parameters:
  control_steps: 6000
grid:
  robots: [6, 8]
  strategy: [partitioned, non_partitioned]
repetitions: 3
seed: 3
