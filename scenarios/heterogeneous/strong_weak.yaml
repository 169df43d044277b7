# E4 (../shared/spec/experiments.md): sequential allocation in a heterogeneous
# swarm. The symmetric 5 m x 2 m arena of E2 with a rough strip of bumps in
# the harvest area; "strong" and "weak" study foot-bots differ only in motor
# torque (wheel_torque). A weak robot does not cross the strip slowly: it
# crosses most lines of bumps at full speed and stalls for good at some (in
# 5 of 12 straight lanes at these bumps; the strong ones in 1 of 12, by
# tipping), so its harvest trips are slow on average and it completes fewer
# of them; a robot whose motor strains at its limit for 5 s backs off and tries
# another line (stall_torque), so a weak robot's trip is slow rather than
# endless. Robots switch subtask with the reinforced response-threshold rule
# (docs/controllers.md); success learning counts units, not seconds, so a
# robot stalled on the strip neither learns nor forgets. The event removes
# `removed` strong robots at change_at (set removed = strong to remove them
# all) to show whether the weak robots take the rough side over. Per-robot and per-group division of labour:
# robots.csv and metrics.json (docs/outputs.md).
name: strong_weak
description: E4 strong and weak foot-bots, rough harvest side, reinforced thresholds
parameters:
  strong: 5
  weak: 5
  weak_torque: 0.05       # N m per wheel; strong robots keep the URDF's 0.2
  amplitude: 0.045        # m, of the bumps; weak robots stall in 1 of 12 lanes at 0.03, 3-5 at 0.035-0.045
  learning: success       # time | success
  xi_success: 0.2         # per unit of a subtask, its threshold falls by this...
  phi_success: 0.2        # ...and the other's rises by this
  stall_torque: 0.045     # N m: motors straining at this for 5 s make a robot back off; 0: never
  removed: 0              # strong robots removed at change_at
  change_at: 900          # s
  control_steps: 9000     # 30 simulated minutes at 0.2 s a step
seed: 1
control_steps: ${control_steps}
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  rectangle: [5, 2]
  wall_height: 0.2
  floor_ground: 1.0
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
terrain:
  - {type: bumps, stripe: [0.8, 1.6], amplitude: "${amplitude}", wavelength: 0.15, seed: 7, spacing: 0.01}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: strong
    model: footbot_study
    count: ${strong}
    placement: {stripe: [2.0, 4.5]}
    level_of_detail: dynamic
    controller: &controller
      name: harvester_storer
      params: {switching: reinforced, learning: "${learning}", xi_success: "${xi_success}",
               phi_success: "${phi_success}", theta_spread: 0.5, offer_speed: 0.05, seek_speed: 0.05,
               stall_torque: "${stall_torque}"}
  - group: weak
    model: footbot_study
    count: ${weak}
    wheel_torque: ${weak_torque}
    placement: {stripe: [2.0, 4.5]}
    level_of_detail: dynamic
    controller: *controller
events:
  - {at: "${change_at}", remove: "${removed}", group: strong}
overlay:
  - {label: harvesters, subtask: harvest}
  - {label: storers, subtask: store}
  - {label: prey delivered, count: delivered}
outputs:
  timeseries_every: 5
  interference_map: false
  division_of_labour: true
