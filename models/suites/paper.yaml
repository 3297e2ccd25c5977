# The paper's protocol (Sec. IV.B): session 1, conventional-db with 1..25 demonstrations over the
# 25 targets of every task (M_i: the smallest database with SR > 90 %); session 2, every method
# over the 25 targets (conventional-db at M_i demos); session 3, harvesting on the plant scene at
# its five fruits (every method with a fixed database). Each with and without the workspace guard.
suite: paper
sessions: [1, 2, 3]
tasks: [harvesting, digging, seeding, irrigation]
demo_seeds: [1, 2, 3]           # three simulated demonstrators: SR is reported as mean +/- SD over them
workspace_guard: [false, true]
dbt_minutes_per_demo: 5          # the paper's recording time per demonstration
render: none                     # episodes only (a minute); --render sample draws 82 of them (minutes)
methods:
  - {method: replay}             # the target's own recording, executed as it is: the ceiling
  - {method: conventional-1}
  - {method: conventional-db}    # session 2: at M_i demos, from session 1
  - {method: proposed-2}
  - {method: pastor2009-1}
  - {method: interp-n, db_size: 4}
  - {method: interp-n, db_size: 9}
  - {method: promp, db_size: 9}           # ProMP conditioned on the target (Paraschos 2013): not in the paper
  - {method: contextual-dmp, db_size: 9}  # DMP parameters regressed on the target (GP): not in the paper
