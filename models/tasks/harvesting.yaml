# Harvesting (paper Sec. IV.B.3): reach the fruit at the target, detach it by pulling, place
# it into the crate, go home. Geometry: models/scenes/README.md. Every position is the
# gripper_grasping_frame in base_footprint [m]; the tool approaches horizontally and the fruit
# (r 0.035) sits between the finger pads, 0.05 m ahead of the grasp frame.
task: harvesting
scene: scenes/harvesting.xml

# The fruit plane stands at x 0.68, where one arm posture, carried from fruit to fruit, reaches
# the whole grid for a forward grasp (arm_ik.h); nearer (x 0.60) the upper rows need the elbow
# turned over, and above z 0.94 the wrist.
grid:                          # 5 x 5 fruit positions on a vertical plane, id = 5 * row + column
  origin: [0.68, -0.40, 0.70]  # target 0: the lowest fruit on the robot's right
  row_step: [0.0, 0.0, 0.06]   # rows run upward, 6 cm apart
  column_step: [0.0, 0.075, 0.0]
  rows: 5
  columns: 5
boundary_targets: [0, 24]      # opposite corners: proposed-2's two demonstrations
middle_target: 12              # conventional-1's and pastor2009-1's demonstration

# The reachable workspace for the task (paper Fig. 4): from 10 cm behind the robot's origin (where
# the tucked arm unfolds) to 0.14 m past the fruit plane (x 0.68: a fruit's radius and a hand's
# depth; the trellis is at x 0.88), from the crate's side (y -0.80) to the robot's home side (the
# home pose is at y 0.17), from the crate's rim (0.40) to 1.15 m.
workspace: {min: [-0.10, -0.80, 0.40], max: [0.82, 0.25, 1.15]}
# The fruit (r 0.035) must end between the finger pads: a grasp within 2 cm of it keeps it there.
tolerances: {position_m: 0.02, orientation_rad: 0.20}
approach: forward

poses:
  crate: [0.30, -0.58, 0.50]    # the fruit over the crate's middle, 0.10 m above its walls (0.40)
  over_crate: [0.30, -0.58, 0.60]   # 0.10 m higher: the hand comes down into the crate from above
  ready: [0.45, -0.30, 0.85]    # out in front of the robot, the tool pointing down: where a
                                # person unfolding the tucked arm pulls the hand first, clear of
                                # the torso and the head

# tool_point [0.05, 0, 0]: the fruit, between the finger pads, 5 cm ahead of the grasp frame
segments:
  - name: vegetable_reaching
    via:
      # the arm unfolds to the ready pose (joint space), then turns the hand to face the fruit,
      # 5 cm short of it
      - {pose: ready, approach: down}
      - {target: [0.0, 0.0, 0.0], tool_point: [0.10, 0.0, 0.0], joint_space: true}
    to: {target: [0.0, 0.0, 0.0], tool_point: [0.05, 0.0, 0.0], event: grasp, key: true}
  - name: detaching
    # pull it down (and a little back) off its stem; how far back is bounded by Tiago's elbow
    # limit at the upper rows
    to: {target: [-0.02, 0.0, -0.07], tool_point: [0.05, 0.0, 0.0], event: detach}
  - name: placing
    # turn the hand over (joint space) out in front of the robot, clear of the plant and the
    # crate, carry the fruit over the crate and lower it in
    via:
      - {pose: ready, approach: down, tool_point: [0.05, 0.0, 0.0], joint_space: true, stop: true}
      - {pose: over_crate, approach: down, tool_point: [0.05, 0.0, 0.0], stop: true}
    to: {pose: crate, approach: down, tool_point: [0.05, 0.0, 0.0], event: release}
  - name: homing                      # to the ready pose, then the arm folds back (joint space)
    via: [{pose: ready, approach: down, joint_space: true}]
    to: {home: true}

# The goal (sim/src/goals/fruit_in_crate.cc): the fruit came off its stem and ends, released,
# inside the crate.
goal:
  type: fruit_in_crate
  # the crate's inside, from the crate's origin (on the ground): its walls stand at +-0.145 x
  # +-0.105 (0.005 thick), its floor at 0.30 and its walls reach to 0.40
  crate_inner: {min: [-0.14, -0.10, 0.30], max: [0.14, 0.10, 0.40]}

demonstrator:
  rate_hz: 100                 # Tiago's joint_states rate: kinesthetic demos record at 100 Hz
  # Fitts' law, Shannon form (MacKenzie 1992): T = a + b log2(1 + D / W). Free arm movements
  # have b ~ 0.1-0.15 s/bit; guiding a 9 kg arm in zero-torque mode is several times slower
  # (Tiago's arm inertia and joint friction): b = 0.5 s/bit, a = 1 s, so a 0.5 m transfer takes
  # about 3.4 s (mean hand speed ~0.15 m/s, a calm kinesthetic pace).
  fitts_a_s: 1.0
  fitts_b_s_per_bit: 0.5
  fitts_width_m: 0.02          # W: a fruit's size to within its radius (0.035 m), rounded down
  clearance_m: 0.05            # hands lift ~5 cm over where they start or land when carrying
  clearance_per_m: 0.20        # and higher for longer transports: +2 cm per 10 cm of travel
  via_jitter_m: 0.003          # a person repeats a hand position to a few millimetres
  duration_jitter: 0.10        # and a movement's duration to about 10 % (SD)
  encoder_noise_arm_rad: 5.0e-5    # ~ the quantisation of a 17-bit absolute encoder (4.8e-5)
  encoder_noise_torso_m: 1.0e-5    # the lift column's linear encoder
  yaw_offset_rad: 0.0          # the hand faces the point it heads for
