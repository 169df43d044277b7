# The reduced kill-and-resume soak the tests run (tools/reliability --quick):
# 8 runs of E1's narrow nest with dynamic bodies, a simulated minute each.
name: soak_quick
scenarios: [../../../scenarios/interference/narrow_nest.yaml]
parameters:
  control_steps: 300
  level_of_detail: dynamic
grid:
  robots: [4, 8]
  strategy: [partitioned, non_partitioned]
repetitions: 2
seed: 3
