name: plugins_and_observers
seed: 2
control_steps: 10
plugins: [lib/libnothere.so, "", ../elsewhere/libx.so]
arena: {rectangle: [2, 2]}
robots:
  - group: g
    model: footbot_study
    count: 2
    placement: {rectangle: {min: [0.3, 0.3], max: [1.7, 1.7]}}
    controller: {name: idle}
observers:
  - {type: clusters, name: c, params: {link: 0.3}}
  - {type: clusters}
  - {name: x}
