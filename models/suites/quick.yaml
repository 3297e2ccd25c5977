# A small suite for CI and the regression test on success rate: three targets per task (two
# corners and the middle), every method of session 2, without the workspace guard.
suite: quick
sessions: [2]
tasks: [harvesting, digging, seeding, irrigation]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: replay}             # the target's own recording, executed as it is: the ceiling
  - {method: conventional-1}
  - {method: conventional-db, db_size: 9}
  - {method: proposed-2}
  - {method: pastor2009-1}
  - {method: interp-n, db_size: 4}
  - {method: interp-n, db_size: 9}
  - {method: promp, db_size: 9}           # ProMP conditioned on the target (Paraschos 2013): not in the paper
  - {method: contextual-dmp, db_size: 9}  # DMP parameters regressed on the target (GP): not in the paper
