# no methods
suite: quick
sessions: [2]
tasks: [harvesting, digging, seeding, irrigation]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
