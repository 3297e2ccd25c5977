# The browser test's suite (tests/experiments/report_page_test.cc): the quick suite's seeding at
# two targets, with a success, a collision and a plan that leaves the workspace, rendered.
suite: report_page
sessions: [2]
tasks: [seeding]
targets: [0, 12]
demo_seeds: [1]
workspace_guard: [false]
render: sample
methods:
  - {method: replay}
  - {method: conventional-1}
  - {method: proposed-2}
