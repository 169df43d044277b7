# E6, the Swarmanoid warehouse delivery line (docs/controllers.md,
# "Warehouse"): T = (collect (+) transport)_blue || (collect (+) transport)_red,
# rank 2, ratio 1:1. Ten shelves, five of each type, stand in a ring 2.5 m
# round a central storage circle, their cubes on boards at 1 m or 0.5 m;
# boxes stand in the corners. Ten eye-bots take off from the storage; each
# picks a shelf of the type fewest others claim, leaving out those it sees
# marked, and hangs from the ceiling before it, broadcasting its type. Forty
# foot-bots each pick a line they hear a beacon for and head there; at a
# shelf's foot they wait round its hand-bot, and one too many leaves for
# another shelf. A hand-bot at each shelf climbs, takes the cube and comes
# down holding it; three waiting foot-bots grip it and carry it to the
# storage under the light. Every shelf is within range and bearing (3 m) of
# the storage, so each line's chain is one eye-bot long.
name: delivery_line
description: E6 - 10 eye-bots mark 10 shelves, 10 hand-bots collect, 40 foot-bots pick a line and carry each cube to the storage
seed: 1
parameters:
  control_steps: 9000       # 30 minutes at 0.2 s a step
  # Faults that strike at fault_at (docs/scenario.md, "Faults"); 0: none.
  fault_at: 600             # s
  eyebots_down: 0           # eye-bots whose battery empties: they let go of the ceiling and fall
  jammed: 0                 # porters whose gripper jams open
  collector_down: 0         # 1: the first blue shelf's hand-bot breaks down
control_steps: ${control_steps}
physics:
  control_step: 0.2
arena:
  rectangle: [7.4, 7.4]
  wall_height: 0.3
ceiling:
  height: 2.5
zones:
  - {name: storage, role: nest, ground: 0.3, circle: {centre: [3.7, 3.7], radius: 0.6}, colour: [0.85, 0.75, 0.4]}
lights:
  - {position: [3.7, 3.7, 0.3], intensity: 2.0}
shelves:
  - {name: blue_shelf_1, position: [6.044, 4.577], yaw: -2.82743, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf_1, position: [5.080, 5.787], yaw: -2.19911, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: blue_shelf_2, position: [3.590, 6.200], yaw: -1.57080, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf_2, position: [2.142, 5.658], yaw: -0.94248, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: blue_shelf_3, position: [1.288, 4.368], yaw: -0.31416, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf_3, position: [1.356, 2.823], yaw: 0.31416, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: blue_shelf_4, position: [2.320, 1.613], yaw: 0.94248, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf_4, position: [3.810, 1.200], yaw: 1.57080, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: blue_shelf_5, position: [5.258, 1.742], yaw: 2.19911, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
  - {name: red_shelf_5, position: [6.112, 3.032], yaw: 2.82743, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
obstacles:
  - {name: blue_cube_1, size: [0.06, 0.06, 0.06], position: [5.933, 4.531], on: {shelf: blue_shelf_1, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube_1, size: [0.06, 0.06, 0.06], position: [5.018, 5.684], on: {shelf: red_shelf_1, board: 1}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
  - {name: blue_cube_2, size: [0.06, 0.06, 0.06], position: [3.600, 6.080], on: {shelf: blue_shelf_2, board: 0}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube_2, size: [0.06, 0.06, 0.06], position: [2.220, 5.567], on: {shelf: red_shelf_2, board: 0}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
  - {name: blue_cube_3, size: [0.06, 0.06, 0.06], position: [1.406, 4.340], on: {shelf: blue_shelf_3, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube_3, size: [0.06, 0.06, 0.06], position: [1.467, 2.869], on: {shelf: red_shelf_3, board: 1}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
  - {name: blue_cube_4, size: [0.06, 0.06, 0.06], position: [2.382, 1.716], on: {shelf: blue_shelf_4, board: 0}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube_4, size: [0.06, 0.06, 0.06], position: [3.800, 1.320], on: {shelf: red_shelf_4, board: 0}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
  - {name: blue_cube_5, size: [0.06, 0.06, 0.06], position: [5.180, 1.833], on: {shelf: blue_shelf_5, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85], type: blue}
  - {name: red_cube_5, size: [0.06, 0.06, 0.06], position: [5.994, 3.060], on: {shelf: red_shelf_5, board: 1}, mass: 0.2, colour: [0.85, 0.2, 0.15], type: red}
  - {name: box_1, size: [0.5, 0.5, 0.4], position: [0.5, 0.5], mass: 0, colour: [0.5, 0.5, 0.5]}
  - {name: box_2, size: [0.5, 0.5, 0.4], position: [6.9, 0.5], mass: 0, colour: [0.5, 0.5, 0.5]}
  - {name: box_3, size: [0.5, 0.5, 0.4], position: [0.5, 6.9], mass: 0, colour: [0.5, 0.5, 0.5]}
  - {name: box_4, size: [0.5, 0.5, 0.4], position: [6.9, 6.9], mass: 0, colour: [0.5, 0.5, 0.5]}
robots:
  - group: blue_collector_1
    model: handbot
    count: 1
    placement: {rectangle: {min: [5.696, 4.348], max: [5.698, 4.350]}}
    heading: 0.31416
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector_1
    model: handbot
    count: 1
    placement: {rectangle: {min: [4.933, 5.398], max: [4.935, 5.400]}}
    heading: 0.94248
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: blue_collector_2
    model: handbot
    count: 1
    placement: {rectangle: {min: [3.699, 5.799], max: [3.701, 5.801]}}
    heading: 1.57080
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector_2
    model: handbot
    count: 1
    placement: {rectangle: {min: [2.465, 5.398], max: [2.467, 5.400]}}
    heading: 2.19911
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: blue_collector_3
    model: handbot
    count: 1
    placement: {rectangle: {min: [1.702, 4.348], max: [1.704, 4.350]}}
    heading: 2.82743
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector_3
    model: handbot
    count: 1
    placement: {rectangle: {min: [1.702, 3.050], max: [1.704, 3.052]}}
    heading: -2.82744
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: blue_collector_4
    model: handbot
    count: 1
    placement: {rectangle: {min: [2.465, 2.000], max: [2.467, 2.002]}}
    heading: -2.19912
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector_4
    model: handbot
    count: 1
    placement: {rectangle: {min: [3.699, 1.599], max: [3.701, 1.601]}}
    heading: -1.57080
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: blue_collector_5
    model: handbot
    count: 1
    placement: {rectangle: {min: [4.933, 2.000], max: [4.935, 2.002]}}
    heading: -0.94248
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: blue}}
  - group: red_collector_5
    model: handbot
    count: 1
    placement: {rectangle: {min: [5.696, 3.050], max: [5.698, 3.052]}}
    heading: -0.31416
    level_of_detail: dynamic
    controller: {name: handbot_collector, params: {lift: 1.2, line: red}}
  - group: eyebots
    model: eyebot
    count: 10
    placement: {circle: {centre: [3.7, 3.7], radius: 1.0}}
    level_of_detail: dynamic
    controller: {name: eyebot_shelf_marker}
  - group: porters
    model: footbot
    count: 40
    placement: {circle: {centre: [3.7, 3.7], radius: 1.5}}
    level_of_detail: dynamic
    controller: {name: handbot_porter, params: {find_line: true}}
tasks:
  warehouse: {parallel: [blue_line, red_line], ratio: {blue_line: 1, red_line: 1}}
  blue_line: {sequence: [collect_blue, transport_blue], delivers: blue}
  red_line: {sequence: [collect_red, transport_red], delivers: red}
cameras:
  side: {type: perspective, position: [3.7, -2.6, 4.2], target: [3.7, 3.7, 0.5], fov: 70}
events:
  - {at: "${fault_at}", fault: "${eyebots_down}", group: eyebots, battery: empty}
  - {at: "${fault_at}", fault: "${jammed}", group: porters, gripper: jammed}
  - {at: "${fault_at}", disable: "${collector_down}", group: blue_collector_1}
overlay:
  - {count: each_subtask}
outputs:
  video: {camera: side, speed: 30}
