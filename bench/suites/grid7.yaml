# Memory on a bigger grid (issue 17: peak RSS under 500 MB): the paper's session 2 on a 7 x 7 grid
# (49 targets, twice the paper's), three demonstrators, both guard settings: every method's
# episodes, and 49 recordings per task and demonstrator. At extent 1.0 (the 5 x 5 grid's corners)
# irrigation's recording at target 35 of demonstrator 3 is not clean (the rose pours 7 mm off the
# soil), so the grid spans 0.9 of each task's.
#   /usr/bin/time -v ./furrow run bench/suites/grid7.yaml --jobs 2 --out results/grid7
suite: grid7
sessions: [2]
tasks: [harvesting, digging, seeding, irrigation]
grid: {rows: 7, columns: 7, extent: 0.9}
demo_seeds: [1, 2, 3]
workspace_guard: [false, true]
dbt_minutes_per_demo: 5
render: none
methods:
  - {method: replay}
  - {method: conventional-1}
  - {method: conventional-db, db_size: 9}
  - {method: proposed-2}
  - {method: pastor2009-1}
  - {method: interp-n, db_size: 4}
  - {method: interp-n, db_size: 9}
  - {method: promp, db_size: 9}
  - {method: contextual-dmp, db_size: 9}
