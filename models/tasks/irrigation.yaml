# Irrigation (paper Sec. IV.B.3): take the watering can from its stand, water the seeds at
# the target, put the can back, go home.
# Geometry: models/scenes/README.md. Every position is the gripper_grasping_frame in
# base_footprint [m]; with the tool pointing down, the fingertips are 0.10 m below it.
task: irrigation
scene: scenes/irrigation.xml

# The grid spans Tiago's top-down workspace over the bed: its nearest corner is 0.40 m and its
# farthest 0.73 m from the shoulder axis (horizontally); closer, the elbow runs into its limit,
# farther, the arm cannot reach down to the soil.
grid:                          # 5 x 5 targets on the soil surface, id = 5 * row + column
  origin: [0.44, -0.42, 0.50]  # target 0: the bed corner nearest the robot's right
  row_step: [0.06, 0.0, 0.0]   # rows run away from the robot
  column_step: [0.0, 0.06, 0.0]
  rows: 5
  columns: 5
boundary_targets: [0, 24]      # opposite corners: proposed-2's two demonstrations
middle_target: 12              # conventional-1's and pastor2009-1's demonstration

# The reachable workspace for the task (paper Fig. 4): from 10 cm behind the robot's origin (where
# the tucked arm unfolds) to 5 cm past the bed's far edge (x 0.80), from the can stand's side (y
# -0.80) to the robot's home side (the home pose is at y 0.17), from the soil (0.50; the can's
# bottom is 0.27 below the grasp frame) to 1.20 m.
workspace: {min: [-0.10, -0.80, 0.50], max: [0.85, 0.25, 1.20]}
# The seed rows are 0.06 m apart (models/scenes/README.md): water that lands more than half a row
# spacing (0.03 m) from the seeds waters the neighbouring row instead. The goal: while the can
# pours, the rose passes within 0.03 m of the seeds, and every drop lands on the bed's soil.
tolerances: {position_m: 0.03, orientation_rad: 0.30}
approach: down

# The can's top handle is at z 0.671 on its stand: the palm sits just above it.
poses:
  can: [0.36, -0.62, 0.72]
  over_can: [0.36, -0.62, 0.82]   # the hand comes down onto the handle from above
  ready: [0.45, -0.30, 0.85]    # out in front of the robot over the bed: where a
                                # person unfolding the tucked arm pulls the hand first, clear of
                                # the torso and the head

segments:
  - name: can_reaching
    via: [{pose: ready}, {pose: over_can, stop: true}]
    to: {pose: can, event: grasp}
  - name: irrigation
    # A person waters the row the seeds are in: the can brought over the seeds, lowered and
    # tipped so that the rose pours over them, swept along the row past them and back, then
    # level again. tool_point [0.159, 0.0, -0.090] is the rose (the site can_spout_tip) in the
    # tool frame while the can is held by its handle as it was taken from the stand
    # (models/scenes/irrigation.xml stands it with its spout toward the robot), so the tipped
    # poses put the rose, not the hand, over the row. Tipping about the tool's y axis lowers the
    # rose; the can pours above 0.15 rad.
    via:
      - {pose: over_can, stop: true}            # straight up off the stand
      - {target: [0.0, 0.0, 0.30], stop: true}  # the can over the seeds, level
      - {target: [0.0, 0.0, 0.12], tool_point: [0.159, 0.0, -0.090], tilt: -0.3, stop: true, key: true}  # the rose 12 cm over the seeds, tipped 17 degrees: it pours
      - {target: [0.0, -0.05, 0.12], tool_point: [0.159, 0.0, -0.090], tilt: -0.3, stop: true}  # along the row
      - {target: [0.0, 0.05, 0.12], tool_point: [0.159, 0.0, -0.090], tilt: -0.3, stop: true}  # and back past the seeds
    to: {target: [0.0, 0.05, 0.30]}             # level again, the hand up over the row
  - name: can_placing
    lift: true
    via: [{pose: over_can, stop: true}]
    to: {pose: can, event: release}
  - name: homing                      # up over the ready pose, then the arm folds back (joint space)
    via: [{pose: ready}]
    to: {home: true}

# The goal (sim/src/goals/pour_and_put_back.cc): while the hand waters, the can pours, the rose
# passes within the position tolerance of the seeds, and every drop lands on the bed's soil (the
# water falls straight down from the rose); and the can ends, released, upright on its stand.
goal:
  type: pour_and_put_back
  segment: irrigation   # the segment during which the pouring is measured
  pour_tilt_rad: 0.15   # the can pours while its axis leans more than this from vertical (the task tips it by 0.3 rad; water starts to run at about half of that)
  put_back_m: 0.05      # put back: the can ends within 5 cm (horizontally) of the stand's centre
  on_stand_m: 0.02      # standing on the stand: its origin within 2 cm of the height of the stand's top
  upright_rad: 0.1      # and upright: its axis within 0.1 rad (6 degrees) of vertical

demonstrator:
  rate_hz: 100                 # Tiago's joint_states rate: kinesthetic demos record at 100 Hz
  # Fitts' law, Shannon form (MacKenzie 1992): T = a + b log2(1 + D / W). Free arm movements
  # have b ~ 0.1-0.15 s/bit; guiding a 9 kg arm in zero-torque mode is several times slower
  # (Tiago's arm inertia and joint friction): b = 0.5 s/bit, a = 1 s, so a 0.5 m transfer takes
  # about 3.4 s (mean hand speed ~0.15 m/s, a calm kinesthetic pace).
  fitts_a_s: 1.0
  fitts_b_s_per_bit: 0.5
  fitts_width_m: 0.05          # W: the width of a watered patch of a seed row (5 cm)
  clearance_m: 0.05            # hands lift ~5 cm over where they start or land when carrying
  clearance_per_m: 0.20        # and higher for longer transports: +2 cm per 10 cm of travel
  via_jitter_m: 0.003          # a person repeats a hand position to a few millimetres
  duration_jitter: 0.10        # and a movement's duration to about 10 % (SD)
  encoder_noise_arm_rad: 5.0e-5    # ~ the quantisation of a 17-bit absolute encoder (4.8e-5)
  encoder_noise_torso_m: 1.0e-5    # the lift column's linear encoder
  yaw_offset_rad: 0.0          # the hand faces the point it heads for
