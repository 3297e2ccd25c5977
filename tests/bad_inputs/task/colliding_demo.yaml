# seeding with the approach to the seed through the tray's plate: the demonstrator's replay is
# not clean (the fingers push the plate), an error naming the target, segment and contact
# Seeding (paper Sec. IV.B.3): take a seed from the tray, drop it into the hole at the target,
# withdraw the hand, go home. Geometry: models/scenes/README.md. Every position is the
# gripper_grasping_frame in base_footprint [m]; with the tool pointing down, the fingertips are
# 0.10 m below it.
task: seeding
scene: scenes/seeding.xml

# The grid spans Tiago's top-down workspace over the bed: its nearest corner is 0.40 m and its
# farthest 0.73 m from the shoulder axis (horizontally); closer, the elbow runs into its limit,
# farther, the arm cannot reach down to the soil.
grid:                          # 5 x 5 holes on the soil surface, id = 5 * row + column
  origin: [0.44, -0.42, 0.50]  # target 0: the bed corner nearest the robot's right
  row_step: [0.06, 0.0, 0.0]   # rows run away from the robot
  column_step: [0.0, 0.06, 0.0]
  rows: 5
  columns: 5
boundary_targets: [0, 24]      # opposite corners: proposed-2's two demonstrations
middle_target: 12              # conventional-1's and pastor2009-1's demonstration

# The reachable workspace for the task (paper Fig. 4): from 10 cm behind the robot's origin (where
# the tucked arm unfolds) to 5 cm past the bed's far edge (x 0.80), from the tray side (y -0.75)
# to the robot's home side (the home pose is at y 0.17), from 5 cm below the soil to 1.10 m (the
# tool frame; fingertips are 0.10 below).
workspace: {min: [-0.10, -0.75, 0.45], max: [0.85, 0.25, 1.10]}
# The hole is 0.036 m across: a seed that lands within its radius (0.018), rounded to 2 cm, is sown.
tolerances: {position_m: 0.02, orientation_rad: 0.20}
approach: down

poses:
  seed: [0.16, -0.55, 0.610]   # fingertips 1 cm over the tray plate, around the seed (r 0.008)
  over_seed: [0.16, -0.55, 0.56]   # BAD: the fingertips 6 cm into the tray's plate
  ready: [0.45, -0.30, 0.85]    # out in front of the robot over the bed: where a
                               # person unfolding the tucked arm pulls the hand first, clear of
                               # the torso and the head

segments:
  - name: seed_reaching
    via: [{pose: ready}, {pose: over_seed, stop: true}]
    to: {pose: seed, event: grasp}
  - name: seed_placing
    lift: true                                       # up and over the tray's rim
    via:
      - {target: [0.0, 0.0, 0.20], stop: true}       # above the hole: a pause to aim
      - {target: [0.0, 0.0, 0.15], event: release, key: true}   # fingertips 5 cm above the hole: let go
    to: {target: [-0.06, 0.0, 0.20]}                 # withdraw back toward the robot and up (x and z, as in the paper's Fig. 11)
  - name: homing                 # up over the ready pose, then the arm folds back (joint space)
    via: [{pose: ready}]
    to: {home: true}

demonstrator:
  rate_hz: 100                 # Tiago's joint_states rate: kinesthetic demos record at 100 Hz
  # Fitts' law, Shannon form (MacKenzie 1992): T = a + b log2(1 + D / W). Free arm movements
  # have b ~ 0.1-0.15 s/bit; guiding a 9 kg arm in zero-torque mode is several times slower
  # (Tiago's arm inertia and joint friction): b = 0.5 s/bit, a = 1 s, so a 0.5 m transfer takes
  # about 3.4 s (mean hand speed ~0.15 m/s, a calm kinesthetic pace).
  fitts_a_s: 1.0
  fitts_b_s_per_bit: 0.5
  fitts_width_m: 0.02          # W: the hole's diameter (0.036 m) rounded down
  clearance_m: 0.05            # hands lift ~5 cm over where they start or land when carrying
  clearance_per_m: 0.20        # and higher for longer transports: +2 cm per 10 cm of travel
  via_jitter_m: 0.003          # a person repeats a hand position to a few millimetres
  duration_jitter: 0.10        # and a movement's duration to about 10 % (SD)
  encoder_noise_arm_rad: 5.0e-5    # ~ the quantisation of a 17-bit absolute encoder (4.8e-5)
  encoder_noise_torso_m: 1.0e-5    # the lift column's linear encoder
  yaw_offset_rad: 0.0          # the hand faces the point it heads for
goal: {type: seed_in_hole, max_z_m: 0.53, below_soil_m: 0.01}
