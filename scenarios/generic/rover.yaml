# A four-wheeled skid-steer rover described as ROS users write it
# (models/urdf/generic/rover.urdf: a base_footprint root, a box chassis,
# STL meshes, wheel joints without effort limits), driven on its links:
# straight, then turning on the spot. docs/models.md, "Any robot".
name: generic_rover
description: a skid-steer rover from a third-party-style URDF drives straight on its four wheels, then turns on the spot
parameters:
  speed: 0.3               # m/s at the rims
seed: 1
control_steps: 50          # 10 s at 0.2 s a step
physics:
  control_step: 0.2
arena:
  rectangle: [5, 3]
robots:
  - group: rovers
    model: generic/rover
    count: 1
    placement: {rectangle: {min: [0.9, 1.4], max: [1.1, 1.6]}}
    heading: 0
    level_of_detail: dynamic
    controller:
      name: drive
      params: {left: "${speed}", right: "${speed}"}
  - group: spinners
    model: generic/rover
    count: 1
    placement: {rectangle: {min: [3.9, 1.4], max: [4.1, 1.6]}}
    heading: 0
    level_of_detail: dynamic
    controller:
      name: drive
      params: {left: -0.2, right: 0.2}
cameras:
  side: {type: perspective, position: [2.5, -1.5, 2.0], target: [2.5, 1.5, 0], fov: 60}
outputs:
  video: {camera: side, speed: 2}
