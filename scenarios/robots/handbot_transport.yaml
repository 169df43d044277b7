# Three foot-bots carry a hand-bot 2 m (docs/controllers.md,
# handbot_carrier). They stand round it at 120 degrees, each facing it with
# its jaw on its ring, which is built 1.5 cm below their jaws: gripping
# together they lift it off its base. Each frees its turret, turns on
# the spot under the ring to face the light and heads for it, giving way to
# the pull it feels from the others; after 22 s (2 m) they stop and let go.
name: handbot_transport
description: three foot-bots grip a hand-bot's ring, lift it off its base and carry it 2 m towards the light
seed: 1
control_steps: 225          # 45 s at 0.2 s a step
sensor_noise: 0.01
physics:
  control_step: 0.2
arena:
  rectangle: [4, 3]
  wall_height: 0.2
lights:
  - {position: [4.0, 1.5, 0.3], intensity: 1.0}
robots:
  - group: handbot
    model: handbot
    count: 1
    placement: {rectangle: {min: [0.9995, 1.4995], max: [1.0005, 1.5005]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: idle}
  - group: carrier0
    model: footbot
    count: 1
    placement: {rectangle: {min: [1.2495, 1.4995], max: [1.2505, 1.5005]}}
    heading: 3.14159
    level_of_detail: dynamic
    controller: {name: handbot_carrier, params: {carry_time: 22}}
  - group: carrier1
    model: footbot
    count: 1
    placement: {rectangle: {min: [0.8745, 1.7160], max: [0.8755, 1.7170]}}
    heading: -1.047198
    level_of_detail: dynamic
    controller: {name: handbot_carrier, params: {carry_time: 22}}
  - group: carrier2
    model: footbot
    count: 1
    placement: {rectangle: {min: [0.8745, 1.2830], max: [0.8755, 1.2840]}}
    heading: 1.047198
    level_of_detail: dynamic
    controller: {name: handbot_carrier, params: {carry_time: 22}}
cameras:
  side: {type: perspective, position: [2.2, -1.2, 1.3], target: [2.2, 1.5, 0.1], fov: 60}
overlay:
  - {count: each_subtask}
outputs:
  video: {camera: side, speed: 2}
