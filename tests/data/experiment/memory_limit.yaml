# A run allowed 1 MB: any run holds more.
name: memory_limit
scenarios: [small_nest.yaml]
parameters:
  robots: 4
repetitions: 1
memory_limit: 1
