# seeding with a fit method that does not exist ('ridge': the ridge is part of ls)
task: seeding
scene: scenes/seeding.xml
grid:
  origin: [0.44, -0.42, 0.50]
  row_step: [0.06, 0.0, 0.0]
  column_step: [0.0, 0.06, 0.0]
  rows: 5
  columns: 5
boundary_targets: [0, 24]
middle_target: 12
workspace: {min: [-0.10, -0.75, 0.45], max: [0.85, 0.25, 1.10]}
tolerances: {position_m: 0.02, orientation_rad: 0.20}
approach: down
fit: ridge
poses:
  seed: [0.13, -0.55, 0.610]
  over_seed: [0.13, -0.55, 0.70]
  ready: [0.45, -0.30, 0.85]
segments:
  - name: seed_reaching
    via: [{pose: ready}, {pose: over_seed, stop: true}]
    to: {pose: seed, event: grasp}
  - name: seed_placing
    lift: true
    via:
      - {target: [0.0, 0.0, 0.20], stop: true}
      - {target: [0.0, 0.0, 0.15], event: release, key: true}
    to: {target: [-0.10, -0.10, 0.22]}
  - name: homing
    via: [{pose: ready}]
    to: {home: true}
demonstrator:
  rate_hz: 100
  fitts_a_s: 1.0
  fitts_b_s_per_bit: 0.5
  fitts_width_m: 0.02
  clearance_m: 0.05
  clearance_per_m: 0.20
  via_jitter_m: 0.003
  duration_jitter: 0.10
  encoder_noise_arm_rad: 5.0e-5
  encoder_noise_torso_m: 1.0e-5
  yaw_offset_rad: 0.0
goal: {type: seed_in_hole, max_z_m: 0.53, below_soil_m: 0.01}
