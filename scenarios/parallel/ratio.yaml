# E5 (../shared/spec/experiments.md): parallel allocation with a ratio
# constraint. Foot-bots fetch blue prey from the left end of a 6 m x 2 m arena
# and red prey from the right end, and bring it to the nest under the light in
# the middle: T = blue || red, and the swarm must deliver them 2 : 1. Each
# robot fetches one type at a time and after each delivery may switch with a
# threshold rule on the other type's deficit, as it estimates the delivered
# share from the loads it sees others carry (ratio_forager, docs/controllers.md).
# `consensus` > 0 adds range-and-bearing messages: robots also pull their
# estimates towards their neighbours'. The floor of each half is painted apart
# so that a robot knows which side it is on.
name: ratio
description: E5 parallel allocation, blue and red prey delivered 2 to 1
parameters:
  robots: 20               # N
  blue_share: 0.6667       # the target: 2 blue : 1 red
  threshold: 0.1           # theta of the switching rule
  consensus: 0             # range-and-bearing consensus rate (0.05 works well); 0: no messages
  start: random            # blue | red | random: what robots fetch first
  control_steps: 18000     # one simulated hour at 0.2 s a step
seed: 1
control_steps: ${control_steps}
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  rectangle: [6, 2]
  wall_height: 0.2
  floor_ground: 1.0        # the red side
zones:
  - {name: blue_side, role: plain, ground: 0.7, stripe: [0.5, 2.9], colour: [0.8, 0.85, 1.0]}
  - {name: blue_source, role: source, prey: blue, ground: 0.0, stripe: [0, 0.5], colour: [0.1, 0.2, 0.8]}
  - {name: red_source, role: source, prey: red, ground: 0.15, stripe: [5.5, 6], colour: [0.8, 0.1, 0.1]}
  # A narrow nest: robots of both sides deliver side by side, and what each
  # sees there of the others' loads is a fair sample of both.
  - {name: nest, role: nest, ground: 0.35, stripe: [2.9, 3.1]}
lights:
  - {position: [3, 1, 0.3], intensity: 1.0}
robots:
  - group: foragers
    model: footbot
    count: ${robots}
    placement: {stripe: [2.25, 3.75]}
    controller:
      name: ratio_forager
      params: {blue_share: "${blue_share}", threshold: "${threshold}", consensus_rate: "${consensus}", start: "${start}"}
tasks:                     # docs/tasks.md: rank 1
  foraging: {parallel: [blue, red], ratio: {blue: 2, red: 1}}
overlay:
  - {label: fetching blue, subtask: blue}
  - {label: fetching red, subtask: red}
  - {label: prey delivered, count: delivered}
outputs:
  timeseries_every: 25     # every 5 s
  interference_map: false
  # The first ten minutes at 20x: a 30 s video.
  video: {file: video.mp4, camera: top, width: 1280, height: 480, fps: 25, speed: 20, to: 600}
