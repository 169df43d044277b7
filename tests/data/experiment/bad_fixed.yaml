name: bad_fixed
scenarios: [small_nest.yaml]
parameters:
  robots: two
  speed: 3
  strategy: partitioned
grid:
  strategy: [partitioned]
repetitions: 1
