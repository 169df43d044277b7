# E3 (../shared/spec/experiments.md): sequential allocation in a
# self-assembled swarm. The symmetric 5 m x 2 m arena of E2 with a rough
# strip across the harvest area: three troughs 7 cm wide and 6 cm deep, which
# a study foot-bot alone drops into and cannot leave, and which a gripped
# pair in line crosses (tests/world/rough_terrain_test.cpp). Harvesters
# therefore travel as pairs (assemble_for: harvest): switching into harvest
# costs finding a partner and gripping, switching out costs letting go; the
# delays are t_TSD (switches.csv, metrics.json). grip_steps (the gripper's
# closing time) and seed_patience make assembling more or less costly.
# Robots switch with the sigmoid threshold of E2 (docs/controllers.md).
name: rough_store
description: E3 sequential task, harvesters cross a trough strip as gripped pairs
parameters:
  robots: 10
  a: 10
  c: 5
  grip_steps: 5           # control steps the gripper takes to close
  seed_patience: 50       # control steps seeking before becoming a seed
  removed: 0              # robots removed at change_at
  change_at: 900          # s
  control_steps: 9000     # 30 simulated minutes at 0.2 s a step
seed: 1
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
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
terrain:
  - {type: trough, stripe: [1.0, 1.07], depth: 0.06}
  - {type: trough, stripe: [1.25, 1.32], depth: 0.06}
  - {type: trough, stripe: [1.5, 1.57], depth: 0.06}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: ${robots}
    placement: {stripe: [2.0, 4.5]}
    level_of_detail: dynamic
    controller:
      name: harvester_storer
      params: {switching: sigmoid, a: "${a}", c: "${c}", onset: own_average,
               offer_speed: 0.05, seek_speed: 0.05, assemble_for: harvest,
               grip_steps: "${grip_steps}", seed_patience: "${seed_patience}"}
events:
  - {at: "${change_at}", remove: "${removed}", group: footbots}
overlay:
  - {label: harvesters, subtask: harvest}
  - {label: storers, subtask: store}
  - {label: prey delivered, count: delivered}
outputs:
  timeseries_every: 5
  interference_map: false
  division_of_labour: true

# The task graph (docs/tasks.md): T = harvest (+) store, rank 1.
tasks:
  foraging: {sequence: [harvest, store]}
