# Digging (paper Sec. IV.B.3): take the trowel from its rack, dig a scoop of soil at the
# target, drop it into the bucket, put the trowel back, go home.
# Geometry: models/scenes/README.md. Every position is the gripper_grasping_frame in
# base_footprint [m]; with the tool pointing down, the fingertips are 0.10 m below it.
task: digging
scene: scenes/digging.xml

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
# the tucked arm unfolds) to 5 cm past the bed's far edge (x 0.80), from the bucket and rack side
# (y -0.80) to the robot's home side (the home pose is at y 0.17), from the bucket's rim level
# (0.35) to 1.10 m.
workspace: {min: [-0.10, -0.80, 0.35], max: [0.85, 0.25, 1.10]}
# The trowel's blade is 7 cm wide (models/scenes/digging.xml): a tip that enters the soil within
# 3 cm of the target still digs the marked spot.
tolerances: {position_m: 0.03, orientation_rad: 0.30}
approach: down

# The trowel hangs in the rack with its handle centre at z 0.681 (handle +-0.07): the palm sits
# just above the handle top, so the trowel's tip is 0.239 m below the grasp frame.
poses:
  trowel: [0.32, -0.63, 0.75]
  over_trowel: [0.32, -0.63, 0.85]   # the hand comes down onto the handle from above
  bucket: [0.10, -0.64, 0.70]   # over the bucket: the tip 0.06 m above its rim (0.35)
  ready: [0.45, -0.30, 0.85]    # out in front of the robot over the bed: where a
                                # person unfolding the tucked arm pulls the hand first, clear of
                                # the torso and the head

segments:
  - name: tool_reaching
    via: [{pose: ready}, {pose: over_trowel, stop: true}]
    to: {pose: trowel, event: grasp}
  - name: digging
    via:
      - {pose: over_trowel, stop: true}          # straight up out of the rack: the blade clears the cup
      - {target: [0.0, 0.0, 0.30], stop: true}   # over the target, the tip 6 cm above the soil
      - {target: [0.0, 0.0, 0.20], stop: true, key: true}   # the tip 4 cm deep (a trowel scoop)
      - {target: [0.0, 0.06, 0.20], stop: true}  # drag the scoop 6 cm toward the robot's centre line
    to: {target: [0.0, 0.06, 0.33]}   # and lift it out
  - name: soil_placing                # over the tool rack, which stands between the bed and the bucket
    lift: true
    to: {pose: bucket, tilt: -0.6}    # tip the trowel over the bucket (about 35 degrees)
  - name: tool_placing
    lift: true
    via: [{pose: over_trowel, stop: true}]
    to: {pose: trowel, event: release}
  - name: homing                      # up over the ready pose, then the arm folds back (joint space)
    via: [{pose: ready}]
    to: {home: true}

# Contacts the task means to make, never judged as collisions (sim/include/furrow/sim/contacts.h).
intended_contacts:
  - {object: trowel, geom: bed_soil}   # the blade scoops the soil

# The goal (sim/src/goals/dig_and_put_back.cc): while the hand digs, the trowel's tip goes below
# the soil within the position tolerance of the target (horizontally), and the trowel ends,
# released, back in its rack: the blade's tip in the rack's cup (it may lean on the cup's wall).
goal:
  type: dig_and_put_back
  segment: digging            # the segment during which the tip is measured
  put_back_m: 0.05            # put back: the tip ends within 5 cm (horizontally) of the rack's centre
  below_cup_floor_m: 0.005    # in the cup: above its floor's top less 5 mm (the tip resting on it), below its wall's top

demonstrator:
  rate_hz: 100                 # Tiago's joint_states rate: kinesthetic demos record at 100 Hz
  # Fitts' law, Shannon form (MacKenzie 1992): T = a + b log2(1 + D / W). Free arm movements
  # have b ~ 0.1-0.15 s/bit; guiding a 9 kg arm in zero-torque mode is several times slower
  # (Tiago's arm inertia and joint friction): b = 0.5 s/bit, a = 1 s, so a 0.5 m transfer takes
  # about 3.4 s (mean hand speed ~0.15 m/s, a calm kinesthetic pace).
  fitts_a_s: 1.0
  fitts_b_s_per_bit: 0.5
  fitts_width_m: 0.03          # W: the position tolerance at the target (3 cm)
  clearance_m: 0.05            # hands lift ~5 cm over where they start or land when carrying
  clearance_per_m: 0.20        # and higher for longer transports: +2 cm per 10 cm of travel
  via_jitter_m: 0.003          # a person repeats a hand position to a few millimetres
  duration_jitter: 0.10        # and a movement's duration to about 10 % (SD)
  encoder_noise_arm_rad: 5.0e-5    # ~ the quantisation of a 17-bit absolute encoder (4.8e-5)
  encoder_noise_torso_m: 1.0e-5    # the lift column's linear encoder
  yaw_offset_rad: 0.0          # the hand faces the point it heads for
