# E1, narrow-nest arena (../shared/spec/experiments.md): interference
# reduction through task partitioning. 6 m2: a 3.125 m x 1.6 m harvest area,
# then a 1 m long store area narrowing to 0.4 m at the nest wall.
name: narrow_nest
description: E1 interference reduction, narrow nest (the nest is the congested place)
parameters:
  robots: 10               # N
  strategy: partitioned    # partitioned | non_partitioned (theta = 0)
  level_of_detail: kinematic
  control_steps: 18000     # one simulated hour at 0.2 s a step
  # Faults that strike at fault_at (docs/scenario.md, "Faults"); 0: none.
  fault_at: 1800           # s
  dead: 0                  # robots that break down where they are
  blind: 0                 # robots whose proximity ring goes silent
  weak: 0                  # robots whose wheels give half the speed commanded
seed: 1
control_steps: ${control_steps}
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  outline: [[0, 0], [3.125, 0], [4.125, 0.6], [4.125, 1.0], [3.125, 1.6], [0, 1.6]]
  wall_height: 0.2
  floor_ground: 1.0
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.25]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.875, 3.375]}
  - {name: nest, role: nest, ground: 0.25, stripe: [3.875, 4.125]}
lights:
  - {position: [4.125, 0.8, 0.3], intensity: 1.0}
robots:
  - group: sbots
    model: sbot
    count: ${robots}
    placement: {stripe: [0, 3.125]}   # the harvest area
    level_of_detail: ${level_of_detail}
    controller:
      name: harvester_storer
      params: {strategy: "${strategy}"}
cameras:                   # besides the built-in top, perspective, orbit, follow:ID
  store_area: {type: perspective, position: [2.2, -0.9, 1.4], target: [3.5, 0.8, 0], fov: 55}
events:
  - {at: "${fault_at}", disable: "${dead}", group: sbots}
  - {at: "${fault_at}", fault: "${blind}", group: sbots, sensor: proximity_ring, mode: silent}
  - {at: "${fault_at}", fault: "${weak}", group: sbots, wheels: 0.5}
overlay:
  - {label: harvesters, subtask: harvest}
  - {label: storers, subtask: store}
  - {label: prey delivered, count: delivered}
outputs:
  timeseries_every: 1
  interference_map: true
  interference_cell: 0.01
  # The first ten minutes at 20x: a 30 s video (swarmsim run --no-video skips it).
  video: {file: video.mp4, camera: top, width: 1280, height: 720, fps: 25, speed: 20, to: 600}

# The task graph (docs/tasks.md): T = harvest (+) store, rank 1.
tasks:
  foraging: {sequence: [harvest, store]}
