# models/urdf/generic/round_caster.urdf, driven on its links: three robots at three
# pairs of rim speeds. docs/models.md, "Any robot".
name: generic_round_caster
description: three robots of a third-party-style URDF drive straight and in circles
seed: 1
control_steps: 50          # 10 s
physics:
  control_step: 0.2
arena:
  rectangle: [4, 3]
robots:
  - {group: straight, model: generic/round_caster, count: 1, placement: {rectangle: {min: [0.4, 0.4], max: [0.6, 0.6]}}, heading: 0, level_of_detail: dynamic, controller: {name: drive, params: {left: 0.2, right: 0.2}}}
  - {group: left_turn, model: generic/round_caster, count: 1, placement: {rectangle: {min: [1.9, 1.4], max: [2.1, 1.6]}}, heading: 0, level_of_detail: dynamic, controller: {name: drive, params: {left: 0.1, right: 0.2}}}
  - {group: kinematic, model: generic/round_caster, count: 1, placement: {rectangle: {min: [0.4, 2.4], max: [0.6, 2.6]}}, heading: 0, controller: {name: drive, params: {left: 0.2, right: 0.2}}}
outputs:
  video: {camera: top, speed: 2}
