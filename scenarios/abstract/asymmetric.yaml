# E2, asymmetric arena (../shared/spec/experiments.md): adaptive sequential task
# allocation. 5 m x 2 m; source and nest are 0.5 m stripes at the ends; the
# 1 m deep exchange zone is centred at x = 3.33 m (harvest side 2/3, store side 1/3).
# Robots switch subtask with the probabilistic sigmoid threshold
# (docs/controllers.md). `tier` picks the physics or the abstract agent tier
# (docs/tiers.md); `swarmsim model` gives tier 1's predictions. The event
# removes `removed` robots at `change_at` (0: none) to watch the swarm
# re-allocate itself.
name: asymmetric
description: E2 adaptive allocation, asymmetric arena
parameters:
  robots: 10               # N
  a: 10                    # sigmoid steepness (control steps); the study also uses 30
  c: 5                     # sigmoid offset; the study also uses 10
  onset: own_average       # own_average | ratio | fixed
  level_of_detail: kinematic
  tier: physics            # physics | abstract
  removed: 0               # robots removed at change_at, drawn at random
  change_at: 1800          # s
  control_steps: 18000     # one simulated hour at 0.2 s a step
seed: 1
tier: ${tier}
control_steps: ${control_steps}
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  rectangle: [5, 2]
  wall_height: 0.2
  floor_ground: 1.0
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.83, 3.83]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: ${robots}
    placement: {stripe: [0, 2.83]}   # the harvest area
    level_of_detail: ${level_of_detail}
    controller:
      name: harvester_storer
      params: {switching: sigmoid, a: "${a}", c: "${c}", onset: "${onset}",
              offer_speed: 0.05, seek_speed: 0.05}
events:
  - {at: "${change_at}", remove: "${removed}", group: footbots}
overlay:
  - {label: harvesters, subtask: harvest}
  - {label: storers, subtask: store}
  - {label: prey delivered, count: delivered}
outputs:
  timeseries_every: 5
  interference_map: false

# The task graph (docs/tasks.md): T = harvest (+) store, rank 1.
tasks:
  foraging: {sequence: [harvest, store]}
