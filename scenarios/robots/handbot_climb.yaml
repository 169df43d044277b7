# A hand-bot climbs a shelf and brings an object down (docs/controllers.md,
# handbot_climb). It stands 0.25 m from the shelf's front, facing it, under
# a ferromagnetic ceiling: it launches its rope, winds itself up until its
# nose camera sees a cube on the board at 1 m level with its hands, reaches
# with its left hand until it touches the cube and grips it, winds up 3 cm,
# pushes off the shelf's front post with its right hand so that the cube
# clears the board, and pays the rope out with the right hand on the post.
# On the floor it puts the cube down at the foot of the shelf.
name: handbot_climb
description: a hand-bot climbs a shelf on its rope to a board at 1 m, takes a cube and comes down with it
parameters:
  lift: 1.2                 # m: the highest it would wind itself; its camera stops it at about 0.8
seed: 1
control_steps: 450          # 90 s at 0.2 s a step
physics:
  control_step: 0.2
arena:
  rectangle: [3, 3]
  wall_height: 0.3
ceiling:
  height: 2.5
shelves:
  # Its front (facing -x) at x = 1.25; a front post (8 cm wide) in front of the
  # right hand, the cube in front of the left.
  - {name: shelf, position: [1.4, 1.61], yaw: 3.14159265, width: 0.5, depth: 0.3, boards: [0.5, 1.0, 1.5], post: 0.08}
obstacles:
  - {name: cube, size: [0.06, 0.06, 0.06], position: [1.28, 1.6], on: {shelf: shelf, board: 1}, mass: 0.2, colour: [0.15, 0.3, 0.85]}
robots:
  - group: handbots
    model: handbot
    count: 1
    placement: {rectangle: {min: [0.999, 1.499], max: [1.001, 1.501]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: handbot_climb, params: {lift: "${lift}"}}
cameras:
  side: {type: perspective, position: [0.3, -0.3, 1.2], target: [1.25, 1.55, 0.7], fov: 60}
overlay:
  - {count: each_subtask}
outputs:
  video: {camera: side, speed: 2}
