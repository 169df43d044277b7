# How fast the E2 swarm settles, and settles again after losing robots
# (docs/tiers.md): both arenas, the sigmoid rule's (a, c) at 10 and 30 by 5
# and 10 (the study's cases are (10, 5) and (30, 10)), N = 10 of which 3 are
# removed at 1800 s, ten repetitions of one physics hour. `swarmsim report`
# draws r(t) and the share of prey gathered, with r_t marked.
name: e2_convergence
scenarios: [symmetric.yaml, asymmetric.yaml]
parameters:
  removed: 3
  change_at: 1800
grid:
  a: [10, 30]
  c: [5, 10]
repetitions: 10
seed: 2027
time_limit: 300
out: results/e2_convergence
