# The abstract tier needs a source, an exchange zone and a nest: this arena
# has no exchange zone, so building the run fails at `tier` (line 5).
name: abstract_without_exchange
seed: 1
tier: abstract
control_steps: 100
arena: {rectangle: [5, 2]}
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.5]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.5, 5]}
robots:
  - group: footbots
    model: footbot_study
    count: 4
    placement: {stripe: [0, 2]}
    controller: {name: harvester_storer}
