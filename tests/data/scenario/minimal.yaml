name: minimal
arena:
  rectangle: [2, 1]
robots:
  - group: walkers
    model: tiny.urdf
    count: 3
    placement: {stripe: [0, 0.5]}
    controller: {name: walker}
