# A deliberately unstable run, for the physics watchdog: at 2 s robot 1 gets
# an absurd impulse, 500 N s on a 1.8 kg foot-bot (some 280 m/s).
# `on_fault` chooses what the watchdog does about it.
name: unstable
parameters: {on_fault: stop}
seed: 1
control_steps: 50
physics: {control_step: 0.2, on_fault: "${on_fault}"}
arena: {rectangle: [5, 2], wall_height: 0.2, floor_ground: 1.0}
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.0, 3.0]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: footbot_study
    count: 4
    placement: {stripe: [0.5, 4.5]}
    level_of_detail: dynamic
    controller: {name: harvester_storer}
events:
  - {at: 2, push: [1], impulse: [500, 0, 0]}
