# E5 over ten repetitions of a simulated hour, each robot estimating the
# delivered ratio from what it sees in the nest, or also from its
# neighbours' estimates by range and bearing. `swarmsim sweep` it, then
# `swarmsim report` its folder: task_share_blue and task_ratio_error_foraging
# are the delivered share and its error; each run's timeseries.csv has them
# over time.
name: e5_ratio
scenarios: [ratio.yaml]
parameters:
  control_steps: 18000     # one simulated hour
grid:
  consensus: [0, 0.05]
repetitions: 10
seed: 5
time_limit: 900
out: results/e5_ratio
