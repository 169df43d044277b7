# A five-joint arm on a fixed base (models/urdf/generic/arm5.urdf, a root
# link named "world"), driven through three poses by its joint_motor; its
# joint_state readings show where each joint is. docs/models.md, "Any robot".
name: generic_arm
description: a five-joint arm on a fixed base moves through three poses and holds each
seed: 1
control_steps: 60          # 12 s
physics:
  control_step: 0.2
arena:
  rectangle: [2, 2]
robots:
  - group: arms
    model: generic/arm5
    count: 1
    placement: {rectangle: {min: [0.99, 0.99], max: [1.01, 1.01]}}
    heading: 0
    level_of_detail: dynamic
    controller:
      name: joint_poses
      params: {poses: "0 -0.6 0.9 -0.3 0; 1.2 -0.9 0.6 0.3 1.5; -1.0 -0.3 1.2 -0.9 -1.0", hold: 4}
cameras:
  side: {type: perspective, position: [2.2, -0.2, 0.8], target: [1.0, 1.0, 0.15], fov: 50}
outputs:
  video: {camera: side, speed: 1}
