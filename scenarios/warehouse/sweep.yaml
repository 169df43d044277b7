# E6 reduced over eight repetitions of 20 simulated minutes. `swarmsim sweep`
# it, then `swarmsim report` its folder: objects_stored_blue and
# objects_stored_red are the cubes in the storage at the end,
# first_store_time the first arrival, task_allocation_transport_* the
# porters each line held over the run's second half; each run's
# objects.csv says when each cube reached the storage.
name: e6_small
scenarios: [delivery_line_small.yaml]
repetitions: 8
seed: 1
time_limit: 600
out: results/e6_small
