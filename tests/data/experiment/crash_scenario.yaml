# For the sweep runner tests: robots whose controller (registered by the
# test, not built in) calls std::abort() at control step 20 when `crash` is true.
name: crasher
parameters:
  crash: false
  robots: 2
seed: 1
control_steps: 200
arena:
  rectangle: [2, 1]
robots:
  - group: bots
    model: sbot
    count: ${robots}
    placement: {stripe: [0, 1]}
    controller:
      name: crasher
      params:
        crash: ${crash}
outputs:
  interference_map: false
