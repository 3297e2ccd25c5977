# found by the suite_yaml fuzzer: a method entry that is a scalar, not a map
suite: quick
sessions: [2]
tasks: [harvesting, digging, seeding, irrigation]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-1}
  - {method: conventional-db, db_size: 9}
  - +{method:; proposed-2
  - {method: pastor2009-1}
  - {method: interp-n, db_size: 4}
  - {method: interp-n, db_size: 9}
