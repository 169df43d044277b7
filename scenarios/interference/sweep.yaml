# The full E1 study (../shared/spec/experiments.md): N = 1..40, both
# strategies, both arenas, 50 repetitions of one simulated hour: 8,000 runs.
#   swarmsim sweep scenarios/interference/sweep.yaml   (resumable; --jobs N)
#   swarmsim report results/e1                          (summary.csv, figures)
name: e1
description: E1 interference reduction through task partitioning, full study
scenarios: [narrow_nest.yaml, wide_nest.yaml]
grid:
  robots: {from: 1, to: 40}
  strategy: [partitioned, non_partitioned]
repetitions: 50
seed: 2024
time_limit: 600            # s of wall time per run; an hour of 40 robots takes ~2 s
out: results/e1
