# The paper's session 2 alone, without the workspace guard: every method over the 25 targets of
# every task (conventional-db at a fixed 9 demonstrations, since session 1 is not run).
suite: session2
sessions: [2]
tasks: [harvesting, digging, seeding, irrigation]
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
  - {method: promp, db_size: 9}
  - {method: contextual-dmp, db_size: 9}
