name: broken
arena:
  rectangle: [2, 1]
  wall_hieght: 0.2
robots:
  - group: sbots
    model: sbot
    count: 2
    placement: {stripe: [0, 1]}
    controller: {name: harvester_storer}
