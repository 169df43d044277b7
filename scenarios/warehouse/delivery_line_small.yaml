# E6, the warehouse, reduced (docs/controllers.md, "Warehouse"): two delivery
# lines, T = (collect (+) transport)_blue || (collect (+) transport)_red, one
# shelf per type either side of a central storage circle. Two eye-bots take
# off from the storage, each picks a shelf whose type the other has not
# claimed, and hangs from the ceiling before it, broadcasting its type. Eight
# foot-bots each pick a line they hear a beacon for and head there; at the
# shelf's foot they wait round the hand-bot, and one too many leaves for the
# other line. A hand-bot at each shelf climbs, takes the cube from the board
# at 1 m and comes down holding it; three of the waiting foot-bots grip it
# and carry it to the storage under the light.
name: delivery_line_small
description: E6 reduced - 2 eye-bots mark the shelves, 2 hand-bots collect, 8 foot-bots pick a line and carry each cube to the storage
seed: 1
parameters:
  control_steps: 6000       # 20 minutes at 0.2 s a step
control_steps: ${control_steps}
physics:
  control_step: 0.2
arena:
  rectangle: [5, 3]
  wall_height: 0.3
ceiling:
  height: 2.5
zones:
  - {name: storage, role: nest, ground: 0.3, circle: {centre: [2.5, 1.5], radius: 0.6}, colour: [0.85, 0.75, 0.4]}
lights:
  - {position: [2.5, 1.5, 0.3], intensity: 2.0}
shelves:
  - {name: blue_shelf, position: [4.35, 1.61], yaw: 3.14159265, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf, position: [0.65, 1.39], yaw: 0, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
obstacles:
  - {name: blue_cube, size: [0.06, 0.06, 0.06], position: [4.23, 1.6], on: {shelf: blue_shelf, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube, size: [0.06, 0.06, 0.06], position: [0.77, 1.4], on: {shelf: red_shelf, board: 1}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
robots:
  - group: blue_collector
    model: handbot
    count: 1
    placement: {rectangle: {min: [3.949, 1.499], max: [3.951, 1.501]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector
    model: handbot
    count: 1
    placement: {rectangle: {min: [1.049, 1.499], max: [1.051, 1.501]}}
    heading: 3.14159265
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: eyebots
    model: eyebot
    count: 2
    placement: {rectangle: {min: [2.0, 0.9], max: [3.0, 2.1]}}
    level_of_detail: dynamic
    controller: {name: eyebot_shelf_marker}
  - group: porters
    model: footbot
    count: 8
    placement: {circle: {centre: [2.5, 1.5], radius: 0.75}}
    level_of_detail: dynamic
    controller: {name: handbot_porter, params: {find_line: true}}
tasks:
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 1, red_line: 1}}
  blue_line: {sequence: [collect_blue, transport_blue], delivers: blue}
  red_line: {sequence: [collect_red, transport_red], delivers: red}
cameras:
  side: {type: perspective, position: [2.5, -1.8, 2.6], target: [2.5, 1.5, 0.7], fov: 70}
overlay:
  - {count: each_subtask}
outputs:
  video: {camera: side, speed: 20}
