# Twenty foot-bots aggregate in a 3 m square arena: the aggregation
# controller and the clusters observer of this folder's plugin (README.md).
name: aggregation
description: self-organised aggregation of 20 foot-bots (examples/aggregation)
parameters:
  robots: 20
  stop_rate: 0.3           # per second, per robot near, while walking
  leave_rate: 0.1          # per second while stopped, over 1 + (robots near)^2
  control_steps: 18000     # 30 simulated minutes
seed: 1
control_steps: ${control_steps}
physics: {control_step: 0.1}
plugins: [build/libaggregation.so]
arena:
  rectangle: [3, 3]
  wall_height: 0.2
robots:
  - group: footbots
    model: footbot_study
    count: ${robots}
    placement: {rectangle: {min: [0.1, 0.1], max: [2.9, 2.9]}}
    controller:
      name: aggregation
      params: {stop_rate: "${stop_rate}", leave_rate: "${leave_rate}"}
observers:
  - {type: clusters, params: {link: 0.3}}
overlay:
  - {label: walking, subtask: walk}
  - {label: staying, subtask: stay}
outputs:
  timeseries_every: 10
  interference_map: false
  video: {file: video.mp4, camera: top, width: 640, height: 640, fps: 25, speed: 30}
