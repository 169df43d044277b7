# The kill-and-resume soak's sweep (tools/reliability): 40 runs of E1's
# narrow nest with dynamic bodies, 5 simulated minutes each.
name: soak
scenarios: [../../../scenarios/interference/narrow_nest.yaml]
parameters:
  control_steps: 1500
  level_of_detail: dynamic
grid:
  robots: [4, 6, 8, 10]
  strategy: [partitioned, non_partitioned]
repetitions: 5
seed: 3
