# E4 (../shared/spec/experiments.md): sequential allocation in a heterogeneous
# swarm. The symmetric 5 m x 2 m arena of E2 with a rough strip in the harvest
# area: three ridges of 20 degree slopes across the arena. "strong" and "weak"
# study foot-bots differ only in motor torque (wheel_torque). Every robot
# crosses the ridges; a strong one (0.2 N m per wheel) at its full 0.1 m/s, a
# weak one (0.05 N m) climbs each slope at about 0.03 m/s, where its motor's
# torque has fallen to the load (docs/physics.md), so the strip takes it about
# twice as long (tests/simulation/strong_weak_test.cpp). A robot whose motor
# strains at its limit for 5 s (against a wall or another robot, or on a slope
# taken at a bad angle) backs off and tries another line (stall_torque).
# Robots switch subtask with the reinforced response-threshold rule
# (docs/controllers.md); success learning counts units, not seconds, so a
# robot slowed on the strip learns no more from its slow trips than from fast
# ones. The event removes `removed` strong robots at change_at (set removed =
# strong to remove them all) to show whether the weak robots take the rough
# side over. Per-robot and per-group division of labour: robots.csv and
# metrics.json (docs/outputs.md).
name: strong_weak
description: E4 strong and weak foot-bots, rough harvest side, reinforced thresholds
parameters:
  strong: 5
  weak: 5
  weak_torque: 0.05       # N m per wheel; strong robots keep the URDF's 0.2
  ridge_height: 0.073     # m over each 0.2 m slope: 20 degrees; a weak robot needs 0.041 N m to hold it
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
  - {type: ramp, stripe: [0.6, 0.8], from: 0, to: "${ridge_height}"}
  - {type: ramp, stripe: [0.8, 1.0], from: "${ridge_height}", to: 0}
  - {type: ramp, stripe: [1.0, 1.2], from: 0, to: "${ridge_height}"}
  - {type: ramp, stripe: [1.2, 1.4], from: "${ridge_height}", to: 0}
  - {type: ramp, stripe: [1.4, 1.6], from: 0, to: "${ridge_height}"}
  - {type: ramp, stripe: [1.6, 1.8], from: "${ridge_height}", to: 0}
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

# The task graph (docs/tasks.md): T = harvest (+) store, rank 1.
tasks:
  foraging: {sequence: [harvest, store]}
