# The E1 narrow-nest arena for sweep tests: no video, cameras or map, so that
# short runs (a few hundred control steps) are valid and fast.
name: small_nest
parameters:
  robots: 3
  strategy: partitioned
  control_steps: 300
seed: 1
control_steps: ${control_steps}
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
    placement: {stripe: [0, 3.125]}
    controller:
      name: harvester_storer
      params: {strategy: "${strategy}"}
outputs:
  interference_map: false
