# One delivery line of the warehouse (E6, docs/controllers.md, "Delivery
# line"): collect (+) transport. A hand-bot climbs a shelf, takes a blue cube
# from the board at 1 m and comes down holding it; then it lights its LEDs.
# Three foot-bots waiting round the shelf's foot, 0.5 m from where it lands
# and 120 degrees apart, see it, drive to it and grip its ring, lift it, turn to the light over the storage and carry it there;
# each lets go on the storage, and the hand-bot, held by no one, opens its
# claw: the cube drops into the storage.
name: one_line
description: E6's collect (+) transport, one line - a hand-bot takes a cube off a shelf, three foot-bots carry it to the storage
seed: 1
control_steps: 1500         # 5 minutes at 0.2 s a step
physics:
  control_step: 0.2
arena:
  rectangle: [3, 3]
  wall_height: 0.3
ceiling:
  height: 2.5
zones:
  - {name: storage, role: nest, ground: 0.3, rectangle: {min: [0.1, 0.1], max: [0.95, 0.95]}, colour: [0.85, 0.75, 0.4]}
lights:
  # Beyond the storage, far enough that every porter sees it in the same
  # direction (a near light would pull each a different way).
  - {position: [-1.0, -1.75, 0.3], intensity: 4.0}
shelves:
  - {name: shelf, position: [1.4, 1.61], yaw: 3.14159265, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
obstacles:
  - {name: cube, size: [0.06, 0.06, 0.06], position: [1.28, 1.6], on: {shelf: shelf, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
robots:
  - group: collector
    model: handbot
    count: 1
    placement: {rectangle: {min: [0.999, 1.499], max: [1.001, 1.501]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2}}
  - group: porter0
    model: footbot
    count: 1
    placement: {rectangle: {min: [0.499, 1.499], max: [0.501, 1.501]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: handbot_porter}
  - group: porter1
    model: footbot
    count: 1
    placement: {rectangle: {min: [1.239, 1.929], max: [1.241, 1.931]}}
    heading: -2.094
    level_of_detail: dynamic
    controller: {name: handbot_porter}
  - group: porter2
    model: footbot
    count: 1
    placement: {rectangle: {min: [1.239, 1.069], max: [1.241, 1.071]}}
    heading: 2.094
    level_of_detail: dynamic
    controller: {name: handbot_porter}
tasks:
  line: {sequence: [collect, transport], delivers: blue}
cameras:
  side: {type: perspective, position: [2.6, -0.4, 1.6], target: [0.9, 1.2, 0.3], fov: 60}
overlay:
  - {count: each_subtask}
outputs:
  video: {camera: side, speed: 4}
