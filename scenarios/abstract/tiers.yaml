# The cross-tier comparison of issue 5 (docs/tiers.md): both E2 arenas at
# N = 5, 10 and 20 on the abstract agent tier and on the physics tier, ten
# repetitions each, one simulated hour, (a, c) = (10, 5). `swarmsim sweep`
# it, `swarmsim report` its folder, then `tools/compare_tiers.py` its report
# adds tier 1 (the model) and writes the table and the figure.
name: e2_tiers
scenarios: [symmetric.yaml, asymmetric.yaml]
grid:
  robots: [5, 10, 20]
  tier: [abstract, physics]
repetitions: 10
seed: 2026
time_limit: 300
out: results/e2_tiers
