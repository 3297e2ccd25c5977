# Bad input, tried for real (tests/experiments/bad_inputs_test.cc runs every case).
#
# Each case runs `PROGRAM ARGS` (PROGRAM: furrow, or load_probe for a URDF, which no furrow command
# takes: the CLI always loads models/tiago/tiago.urdf). {in} is this folder, {out} an empty
# scratch folder. Every case must exit with code 2, print a message of at most two lines that
# holds every `expect` fragment (the file, the field or line, and the bad value), and leave
# {out} empty: no output file, not even a temporary one.
#   name: unique id (the ctest name is BadInput/Corpus.*/<name>)
#   kind: csv | demos | dmp | task | suite | urdf | mjcf | cli
#   input: the file or folder of this corpus the case feeds in (none for cli)
cases:
# ---- demonstration CSV (furrow dmp fit, furrow demos --import) -----------------------------------
- name: csv_empty_file
  kind: csv
  input: csv/empty.csv
  args: dmp fit {in}/csv/empty.csv --out {out}/m.json
  expect: ["csv/empty.csv: empty file", "expected a header 't,<dof names>'"]
- name: csv_is_a_folder
  kind: csv
  input: csv
  args: dmp fit {in}/csv --out {out}/m.json
  expect: ["bad_inputs/csv: cannot open file (a folder, not a file)"]
- name: csv_header_not_t
  kind: csv
  input: csv/bad_header.csv
  args: dmp fit {in}/csv/bad_header.csv --out {out}/m.json
  expect: ["bad_header.csv: line 1: column 1", "expected the header 't', got 'time'"]
- name: csv_duplicate_column
  kind: csv
  input: csv/duplicate_column.csv
  args: dmp fit {in}/csv/duplicate_column.csv --out {out}/m.json
  expect: ["duplicate_column.csv: line 1", "duplicate column 'x'"]
- name: csv_no_dof_column
  kind: csv
  input: csv/no_dof_column.csv
  args: dmp fit {in}/csv/no_dof_column.csv --out {out}/m.json
  expect: ["no_dof_column.csv: line 1", "expected at least one DoF column after 't'"]
- name: csv_ragged_row
  kind: csv
  input: csv/ragged_row.csv
  args: dmp fit {in}/csv/ragged_row.csv --out {out}/m.json
  expect: ["ragged_row.csv: line 6", "expected 4 cells, got 3"]
- name: csv_non_numeric_cell
  kind: csv
  input: csv/non_numeric_cell.csv
  args: dmp fit {in}/csv/non_numeric_cell.csv --out {out}/m.json
  expect: ["non_numeric_cell.csv: line 9", "column 'y'", "expected a number, got 'abc'"]
- name: csv_nan_cell
  kind: csv
  input: csv/nan_cell.csv
  args: dmp fit {in}/csv/nan_cell.csv --out {out}/m.json
  expect: ["nan_cell.csv: line 10", "column 'z'", "value is nan, expected a finite number"]
- name: csv_overflowing_cell
  kind: csv
  input: csv/overflow_cell.csv
  args: dmp fit {in}/csv/overflow_cell.csv --out {out}/m.json
  expect: ["overflow_cell.csv: line 11", "column 'x'", "value 1e999 is out of the range of a double"]
- name: csv_time_goes_back
  kind: csv
  input: csv/time_goes_back.csv
  args: dmp fit {in}/csv/time_goes_back.csv --out {out}/m.json
  expect: ["time_goes_back.csv: line 13", "column 't'", "time 0.5 is not greater than the previous 0.5"]
- name: csv_non_uniform_time
  kind: csv
  input: csv/non_uniform_time.csv
  args: dmp fit {in}/csv/non_uniform_time.csv --out {out}/m.json
  expect: ["non_uniform_time.csv: line 21", "column 't'", "step 0.15", "differs from the first 0.05 s"]
- name: csv_too_few_samples
  kind: csv
  input: csv/too_few_samples.csv
  args: dmp fit {in}/csv/too_few_samples.csv --out {out}/m.json
  expect: ["too_few_samples.csv", "expected at least 10 samples, got 6"]
- name: csv_start_equals_goal_ijspeert
  kind: csv
  input: csv/start_equals_goal.csv
  args: dmp fit {in}/csv/start_equals_goal.csv --out {out}/m.json
  expect: ["start_equals_goal.csv: DoF 'y': start equals goal (-0.2)"]
- name: csv_generalize_start_equals_goal
  kind: csv
  input: csv/start_equals_goal.csv
  args: dmp generalize --method conventional-1 --demo {in}/csv/start_equals_goal.csv --goal 0.7 -0.2 0.5 --out {out}/plan.csv
  expect: ["start_equals_goal.csv: DoF 'y': start equals goal (-0.2)", "Ijspeert scaling"]
- name: csv_import_missing_joint_column
  kind: csv
  input: csv/joints_missing_column.csv
  args: demos --import {in}/csv/joints_missing_column.csv --out {out}/demos
  expect: ["joints_missing_column.csv", "missing joint column 'arm_2_joint'"]
# ---- demonstration folders (furrow episode --demos DIR) ------------------------------------------
- name: demos_no_index
  kind: demos
  input: demos/no_index
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/no_index
  expect: ["demos/no_index/index.csv: cannot open file"]
- name: demos_short_row
  kind: demos
  input: demos/short_row
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/short_row
  expect: ["short_row/index.csv: line 2", "expected 9 to 12 cells, got 5"]
- name: demos_target_not_a_number
  kind: demos
  input: demos/bad_target_x
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/bad_target_x
  expect: ["bad_target_x/index.csv: line 2", "column 'target_x'", "got 'abc'"]
- name: demos_event_sample_not_a_number
  kind: demos
  input: demos/bad_event
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/bad_event
  expect: ["bad_event/index.csv: line 2", "column 'events'", "got 'x'"]
- name: demos_segment_end_empty
  kind: demos
  input: demos/bad_segment_end
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/bad_segment_end
  expect: ["bad_segment_end/index.csv: line 2", "column 'segment_ends'", "got ''"]
- name: demos_of_another_task
  kind: demos
  input: demos/wrong_segments
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/wrong_segments
  expect: ["wrong_segments/index.csv: line 2", "column 'segment_names'", "'reaching;placing;homing'", "task 'seeding'"]
- name: demos_missing_files
  kind: demos
  input: demos/missing_files
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/missing_files
  expect: ["missing_files/seeding_0_joints.csv: cannot open file"]
- name: demos_segment_ends_out_of_order
  kind: demos
  input: demos/segments_out_of_order
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/segments_out_of_order
  expect: ["segments_out_of_order/index.csv: line 2", "column 'segment_ends'", "segment 1 ends at sample 5, not after 10"]
- name: demos_event_past_the_end
  kind: demos
  input: demos/event_past_the_end
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/event_past_the_end
  expect: ["event_past_the_end/index.csv: line 2", "column 'events'", "release@40 is outside samples 0..29"]
- name: demos_joints_shorter_than_tool
  kind: demos
  input: demos/joints_shorter_than_tool
  args: episode --task seeding --method proposed-2 --target-id 0 --demos {in}/demos/joints_shorter_than_tool
  expect: ["joints_shorter_than_tool/index.csv: line 2", "seeding_0_joints.csv has 25 samples, seeding_0_tool.csv 30"]
# ---- task YAML (furrow demos --task FILE) ---------------------------------------------------------
- name: task_unknown_key
  kind: task
  input: task/unknown_key.yaml
  args: demos --task {in}/task/unknown_key.yaml --out {out}/demos
  expect: ["task/unknown_key.yaml:15", "key 'speed'", "unknown key"]
- name: task_is_a_folder
  kind: task
  input: task
  args: demos --task {in}/task --out {out}/demos
  expect: ["bad_inputs/task: cannot open file (a folder, not a file)"]
- name: task_missing_scene_file
  kind: task
  input: task/missing_scene_file.yaml
  args: demos --task {in}/task/missing_scene_file.yaml --out {out}/demos
  expect: ["missing_scene_file.yaml:3", "key 'scene'", "scenes/weeding.xml"]
- name: task_scene_name_too_long
  kind: task
  input: task/scene_name_too_long.yaml
  args: demos --task {in}/task/scene_name_too_long.yaml --out {out}/demos
  expect: ["scene_name_too_long.yaml:4", "key 'scene'", "no such file", "aaaa.xml"]
- name: task_rows_not_an_integer
  kind: task
  input: task/rows_not_integer.yaml
  args: demos --task {in}/task/rows_not_integer.yaml --out {out}/demos
  expect: ["rows_not_integer.yaml:8", "key 'grid.rows'", "expected an integer, got 'five'"]
- name: task_malformed_yaml
  kind: task
  input: task/malformed_yaml.yaml
  args: demos --task {in}/task/malformed_yaml.yaml --out {out}/demos
  expect: ["malformed_yaml.yaml:", "malformed YAML"]
- name: task_workspace_inverted
  kind: task
  input: task/workspace_inverted.yaml
  args: demos --task {in}/task/workspace_inverted.yaml --out {out}/demos
  expect: ["workspace_inverted.yaml:12", "key 'workspace'", "max must exceed min", "z: min 0.45, max 0.4"]
- name: task_grid_too_large
  kind: task
  input: task/huge_grid.yaml
  args: demos --task {in}/task/huge_grid.yaml --out {out}/demos
  expect: ["huge_grid.yaml:8", "key 'grid.rows'", "expected at most 101, got 2147483647"]
- name: task_unknown_pose
  kind: task
  input: task/unknown_pose.yaml
  args: demos --task {in}/task/unknown_pose.yaml --out {out}/demos
  expect: ["unknown_pose.yaml:", "key 'segments[0].to.pose'", "no pose named 'sead'"]
- name: task_unknown_event
  kind: task
  input: task/unknown_event.yaml
  args: demos --task {in}/task/unknown_event.yaml --out {out}/demos
  expect: ["unknown_event.yaml:", "key 'segments[0].to.event'", "got 'grab'"]
- name: task_unknown_goal_type
  kind: task
  input: task/unknown_goal_type.yaml
  args: demos --task {in}/task/unknown_goal_type.yaml --out {out}/demos
  expect: ["unknown_goal_type.yaml:45", "key 'goal.type'", "unknown goal type 'seed_in_bed'"]
- name: task_unknown_fit
  kind: task
  setup: ["sed '5a fit: ridge' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/demos
  expect: ["t.yaml:6", "key 'fit'", "expected lwr or ls, got 'ridge'"]
- name: task_same_boundary_targets
  kind: task
  input: task/same_boundary_targets.yaml
  args: demos --task {in}/task/same_boundary_targets.yaml --out {out}/demos
  expect: ["same_boundary_targets.yaml:10", "key 'boundary_targets'", "must differ, got 24 twice"]
- name: task_target_id_outside_grid
  kind: task
  input: task/target_id_outside_grid.yaml
  args: demos --task {in}/task/target_id_outside_grid.yaml --out {out}/demos
  expect: ["target_id_outside_grid.yaml:11", "key 'middle_target'", "expected a target id in 0..24, got 25"]
- name: task_nan_coordinate
  kind: task
  input: task/nan_grid_origin.yaml
  args: demos --task {in}/task/nan_grid_origin.yaml --out {out}/demos
  expect: ["nan_grid_origin.yaml:5", "key 'grid.origin[0]'", "expected a finite number, got '.nan'"]
- name: task_negative_rate
  kind: task
  input: task/negative_rate.yaml
  args: demos --task {in}/task/negative_rate.yaml --out {out}/demos
  expect: ["negative_rate.yaml:", "key 'demonstrator.rate_hz'", "expected a positive number, got '-100'"]
- name: task_two_key_poses
  kind: task
  input: task/two_key_poses.yaml
  args: demos --task {in}/task/two_key_poses.yaml --out {out}/demos
  expect: ["two_key_poses.yaml:", "key 'segments'", "exactly one pose marked 'key: true', got 2"]
- name: task_not_a_map
  kind: task
  input: task/not_a_map.yaml
  args: demos --task {in}/task/not_a_map.yaml --out {out}/demos
  expect: ["not_a_map.yaml", "expected a YAML map at the top level, got a list"]
- name: task_demonstration_not_clean
  kind: task
  input: task/colliding_demo.yaml
  args: demos --task {in}/task/colliding_demo.yaml --out {out}/demos
  expect: ["colliding_demo.yaml", "the demonstration at target 0", "is not clean", "segment 'seed_reaching'", "(collision)", "against tray_"]
- name: task_grid_out_of_reach
  kind: task
  input: task/unreachable_grid.yaml
  args: demos --task {in}/task/unreachable_grid.yaml --out {out}/demos
  expect: ["unreachable_grid.yaml", "cannot reach target 12"]
# ---- suite YAML (furrow run FILE) -----------------------------------------------------------------
- name: suite_unknown_key
  kind: suite
  input: suite/unknown_key.yaml
  args: run {in}/suite/unknown_key.yaml --out {out}/results
  expect: ["suite/unknown_key.yaml:7", "key 'repeats'", "unknown key"]
- name: suite_unknown_task
  kind: suite
  input: suite/unknown_task.yaml
  args: run {in}/suite/unknown_task.yaml --out {out}/results
  expect: ["unknown_task.yaml:4", "key 'tasks'", "unknown task 'weeding'"]
- name: suite_db_size_past_the_grid
  kind: suite
  input: suite/db_size_too_big.yaml
  args: run {in}/suite/db_size_too_big.yaml --out {out}/results
  expect: ["db_size_too_big.yaml:", "key 'methods[1].db_size'", "expected 1..25 demonstrations, got 30"]
- name: suite_empty_targets
  kind: suite
  input: suite/empty_targets.yaml
  args: run {in}/suite/empty_targets.yaml --out {out}/results
  expect: ["empty_targets.yaml:5", "key 'targets'", "expected a non-empty list"]
- name: suite_session_four
  kind: suite
  input: suite/session_four.yaml
  args: run {in}/suite/session_four.yaml --out {out}/results
  expect: ["session_four.yaml:3", "key 'sessions'", "got 4"]
- name: suite_unknown_method
  kind: suite
  input: suite/unknown_method.yaml
  args: run {in}/suite/unknown_method.yaml --out {out}/results
  expect: ["unknown_method.yaml:", "key 'methods[3]'", "nearest-neighbour"]
- name: suite_target_past_the_grid
  kind: suite
  input: suite/target_past_grid.yaml
  args: run {in}/suite/target_past_grid.yaml --out {out}/results
  expect: ["target_past_grid.yaml:5", "key 'targets'", "expected a target id in 0..24, got 25"]
- name: suite_guard_not_a_boolean
  kind: suite
  input: suite/guard_not_bool.yaml
  args: run {in}/suite/guard_not_bool.yaml --out {out}/results
  expect: ["guard_not_bool.yaml:7", "key 'workspace_guard'", "expected true or false, got 'maybe'"]
- name: suite_malformed_yaml
  kind: suite
  input: suite/malformed_yaml.yaml
  args: run {in}/suite/malformed_yaml.yaml --out {out}/results
  expect: ["malformed_yaml.yaml:", "malformed YAML"]
- name: suite_method_entry_not_a_map
  kind: suite
  input: suite/method_not_a_map.yaml
  args: run {in}/suite/method_not_a_map.yaml --out {out}/results
  expect: ["method_not_a_map.yaml:11", "key 'methods[2]'", "expected a map"]
- name: suite_no_methods
  kind: suite
  input: suite/missing_methods.yaml
  args: run {in}/suite/missing_methods.yaml --out {out}/results
  expect: ["missing_methods.yaml", "key 'methods'", "missing"]
# ---- URDF (load_probe urdf FILE ROOT TIP: the kinematics loader) ----------------------------------
- name: urdf_malformed_xml
  kind: urdf
  input: urdf/malformed_xml.urdf
  program: load_probe
  args: urdf {in}/urdf/malformed_xml.urdf base tool
  expect: ["urdf/malformed_xml.urdf: malformed URDF"]
- name: urdf_unknown_parent_link
  kind: urdf
  input: urdf/unknown_parent.urdf
  program: load_probe
  args: urdf {in}/urdf/unknown_parent.urdf base tool
  expect: ["unknown_parent.urdf: malformed URDF", "parent link [uper] of joint [elbow] not found"]
- name: urdf_zero_axis
  kind: urdf
  input: urdf/zero_axis.urdf
  program: load_probe
  args: urdf {in}/urdf/zero_axis.urdf base tool
  expect: ["zero_axis.urdf: joint 'elbow' has a zero or non-finite axis"]
- name: urdf_joint_loop
  kind: urdf
  input: urdf/joint_loop.urdf
  program: load_probe
  args: urdf {in}/urdf/joint_loop.urdf base tool
  expect: ["joint_loop.urdf: joints form a loop through link 'bracket'"]
- name: urdf_link_with_two_parents
  kind: urdf
  input: urdf/two_parents.urdf
  program: load_probe
  args: urdf {in}/urdf/two_parents.urdf base tool
  expect: ["two_parents.urdf: link 'upper' is the child of more than one joint"]
- name: urdf_cut_inside_a_character
  kind: urdf
  input: urdf/cut_character.urdf
  program: load_probe
  args: urdf {in}/urdf/cut_character.urdf base tool
  expect: ["cut_character.urdf:2: not UTF-8 text: byte 0xD2 (at offset 54)"]
- name: urdf_revolute_without_limit
  kind: urdf
  input: urdf/no_limit.urdf
  program: load_probe
  args: urdf {in}/urdf/no_limit.urdf base tool
  expect: ["no_limit.urdf: malformed URDF", "Joint [elbow] is of type REVOLUTE but it does not specify limits"]
- name: urdf_lower_above_upper
  kind: urdf
  input: urdf/lower_above_upper.urdf
  program: load_probe
  args: urdf {in}/urdf/lower_above_upper.urdf base tool
  expect: ["lower_above_upper.urdf", "joint 'elbow'", "lower limit 2 > upper limit -2"]
- name: urdf_origin_not_a_number
  kind: urdf
  input: urdf/bad_number.urdf
  program: load_probe
  args: urdf {in}/urdf/bad_number.urdf base tool
  expect: ["bad_number.urdf: malformed URDF", "Unable to parse component [zero] to a double", "origin element for joint [elbow]"]
- name: urdf_floating_joint_on_the_chain
  kind: urdf
  input: urdf/unsupported_joint.urdf
  program: load_probe
  args: urdf {in}/urdf/unsupported_joint.urdf base tool
  expect: ["unsupported_joint.urdf", "joint 'elbow'", "unsupported type"]
- name: urdf_an_mjcf_file
  kind: urdf
  input: urdf/not_urdf.urdf
  program: load_probe
  args: urdf {in}/urdf/not_urdf.urdf base tool
  expect: ["not_urdf.urdf: malformed URDF", "Could not find the 'robot' element"]
- name: urdf_unknown_tip_link
  kind: urdf
  input: urdf/good_arm2.urdf
  program: load_probe
  args: urdf {in}/urdf/good_arm2.urdf base gripper
  expect: ["good_arm2.urdf", "unknown link 'gripper' (chain tip)"]
# ---- MJCF (furrow scene render FILE) --------------------------------------------------------------
- name: mjcf_malformed_xml
  kind: mjcf
  input: mjcf/malformed_xml.xml
  args: scene render {in}/mjcf/malformed_xml.xml --out {out}/scene.png
  expect: ["mjcf/malformed_xml.xml: cannot load model: XML parse error", "Line number=6: XMLElement name=body"]
- name: mjcf_unknown_element
  kind: mjcf
  input: mjcf/unknown_element.xml
  args: scene render {in}/mjcf/unknown_element.xml --out {out}/scene.png
  expect: ["unknown_element.xml: cannot load model", "unrecognized element; Element 'wheel', line 8"]
- name: mjcf_attribute_not_a_number
  kind: mjcf
  input: mjcf/bad_attribute_value.xml
  args: scene render {in}/mjcf/bad_attribute_value.xml --out {out}/scene.png
  expect: ["bad_attribute_value.xml: cannot load model", "problem reading attribute 'size'; Element 'geom', line 8"]
- name: mjcf_unknown_attribute
  kind: mjcf
  input: mjcf/unknown_attribute.xml
  args: scene render {in}/mjcf/unknown_attribute.xml --out {out}/scene.png
  expect: ["unknown_attribute.xml: cannot load model", "unrecognized attribute: 'colour'; Element 'geom', line 8"]
- name: mjcf_negative_mass
  kind: mjcf
  input: mjcf/negative_mass.xml
  args: scene render {in}/mjcf/negative_mass.xml --out {out}/scene.png
  expect: ["negative_mass.xml: cannot load model", "mass, inertia or density are negative in geom 'cube'", "line = 8"]
- name: mjcf_missing_include
  kind: mjcf
  input: mjcf/missing_include.xml
  args: scene render {in}/mjcf/missing_include.xml --out {out}/scene.png
  expect: ["missing_include.xml: cannot load model", "XML_ERROR_FILE_NOT_FOUND", "no_such_robot.xml", "Element 'include', line 4"]
# ---- DMP model JSON (furrow dmp rollout FILE) -----------------------------------------------------
- name: dmp_truncated_json
  kind: dmp
  input: dmp/truncated.json
  args: dmp rollout {in}/dmp/truncated.json --out {out}/r.csv
  expect: ["dmp/truncated.json: malformed JSON", "parse error at line 30, column 15", "unexpected end of input"]
- name: dmp_wrong_format
  kind: dmp
  input: dmp/wrong_format.json
  args: dmp rollout {in}/dmp/wrong_format.json --out {out}/r.csv
  expect: ["wrong_format.json: field 'format'", "expected \"furrow-dmp\", got \"dmpbbo\""]
- name: dmp_wrong_version
  kind: dmp
  input: dmp/wrong_version.json
  args: dmp rollout {in}/dmp/wrong_version.json --out {out}/r.csv
  expect: ["wrong_version.json: field 'version'", "expected 1, got 7"]
- name: dmp_tau_not_a_number
  kind: dmp
  input: dmp/tau_not_a_number.json
  args: dmp rollout {in}/dmp/tau_not_a_number.json --out {out}/r.csv
  expect: ["tau_not_a_number.json: field 'tau'", "expected a number, got \"fast\""]
- name: dmp_negative_tau
  kind: dmp
  input: dmp/negative_tau.json
  args: dmp rollout {in}/dmp/negative_tau.json --out {out}/r.csv
  expect: ["negative_tau.json", "tau -2 [s] must be > 0"]
- name: dmp_tau_overflows
  kind: dmp
  input: dmp/huge_tau.json
  args: dmp rollout {in}/dmp/huge_tau.json --out {out}/r.csv
  expect: ["huge_tau.json: malformed JSON", "number overflow parsing '1e999'"]
- name: dmp_weights_of_the_wrong_length
  kind: dmp
  input: dmp/weights_length.json
  args: dmp rollout {in}/dmp/weights_length.json --out {out}/r.csv
  expect: ["weights_length.json: field 'dofs[1].weights'", "expected 5 values, got 4"]
- name: dmp_missing_dofs
  kind: dmp
  input: dmp/missing_dofs.json
  args: dmp rollout {in}/dmp/missing_dofs.json --out {out}/r.csv
  expect: ["missing_dofs.json: field 'dofs'", "missing"]
- name: dmp_unknown_formulation
  kind: dmp
  input: dmp/unknown_formulation.json
  args: dmp rollout {in}/dmp/unknown_formulation.json --out {out}/r.csv
  expect: ["unknown_formulation.json: field 'formulation'", "got \"hoffmann\""]
- name: dmp_top_level_array
  kind: dmp
  input: dmp/top_level_array.json
  args: dmp rollout {in}/dmp/top_level_array.json --out {out}/r.csv
  expect: ["top_level_array.json: expected a JSON object, got array"]
- name: dmp_null_start
  kind: dmp
  input: dmp/null_start.json
  args: dmp rollout {in}/dmp/null_start.json --out {out}/r.csv
  expect: ["null_start.json: field 'dofs[2].y0'", "expected a number, got null"]
- name: dmp_negative_kernel_width
  kind: dmp
  input: dmp/negative_width.json
  args: dmp rollout {in}/dmp/negative_width.json --out {out}/r.csv
  expect: ["negative_width.json", "kernel 2 has width -1520, expected > 0"]
- name: dmp_duplicate_dof_name
  kind: dmp
  input: dmp/duplicate_dof_name.json
  args: dmp rollout {in}/dmp/duplicate_dof_name.json --out {out}/r.csv
  expect: ["duplicate_dof_name.json", "DoF name 'x' appears twice"]
- name: dmp_zero_quaternion
  kind: dmp
  input: dmp/zero_quaternion.json
  args: dmp rollout {in}/dmp/zero_quaternion.json --out {out}/r.csv
  expect: ["zero_quaternion.json", "quaternion is not unit", "|q0| = 0"]
# ---- command-line arguments -----------------------------------------------------------------------
- name: cli_missing_demo_file
  kind: cli
  args: dmp fit {in}/csv/no_such_demo.csv --out {out}/m.json
  expect: ["csv/no_such_demo.csv: cannot open file (No such file or directory)"]
- name: cli_unknown_formulation
  kind: cli
  args: dmp fit {in}/csv/good_near.csv --formulation hoffmann --out {out}/m.json
  expect: ["formulation: expected ijspeert, relative or pastor2009, got 'hoffmann'"]
- name: cli_unknown_fit
  kind: cli
  args: dmp fit {in}/csv/good_near.csv --fit ridge --out {out}/m.json
  expect: ["--fit: expected lwr or ls, got 'ridge'"]
- name: cli_episode_unknown_fit
  kind: cli
  args: episode --task seeding --target-id 0 --fit ridge
  expect: ["--fit: expected lwr or ls, got 'ridge'"]
- name: cli_too_few_kernels
  kind: cli
  args: dmp fit {in}/csv/good_near.csv --kernels 1 --out {out}/m.json
  expect: ["good_near.csv: number of kernels 1 must be >= 2"]
- name: cli_goal_of_the_wrong_length
  kind: cli
  args: dmp generalize --method proposed-2 --demo {in}/csv/good_near.csv --demo {in}/csv/good_near.csv --goal 0.7 -0.5 --out {out}/plan.csv
  expect: ["--goal: expected 3 values (x y z), got 2"]
- name: cli_nan_goal
  kind: cli
  args: dmp rollout {in}/dmp/good_reach.json --goal nan 0.1 0.2 --out {out}/r.csv
  expect: ["--goal: value for 'x' is nan, expected a finite number"]
- name: cli_negative_dt
  kind: cli
  args: dmp rollout {in}/dmp/good_reach.json --dt -0.01 --out {out}/r.csv
  expect: ["--dt: expected a positive number of seconds, got -0.01"]
- name: cli_unknown_method
  kind: cli
  args: episode --task seeding --method nearest --target-id 0
  expect: ["method: expected one of conventional-1", "got 'nearest'"]
- name: cli_target_id_past_the_grid
  kind: cli
  args: episode --task seeding --method proposed-2 --target-id 25
  expect: ["models/tasks/seeding.yaml: target id 25 outside 0..24"]
- name: cli_db_size_past_the_grid
  kind: cli
  args: episode --task seeding --method conventional-db --db-size 30 --target-id 0
  expect: ["conventional-db: db_size 30 must be in 1..25"]
- name: cli_unknown_task
  kind: cli
  args: demos --task weeding --out {out}/demos
  expect: ["task 'weeding': no such file and no models/tasks/weeding.yaml"]
- name: cli_plan_nan_target
  kind: cli
  args: plan --task seeding --method proposed-2 --target nan -0.3 0.5 --out {out}/plan.csv
  expect: ["--target: expected three finite numbers"]
- name: cli_target_id_not_a_number
  kind: cli
  args: episode --task seeding --method proposed-2 --target-id five
  expect: ["Could not convert: --target-id = five"]
- name: cli_bad_shard
  kind: cli
  args: run quick --shard 3/x --out {out}/results
  expect: ["--shard: expected I/N, got '3/x'"]
- name: cli_unknown_suite
  kind: cli
  args: run nightly --out {out}/results
  expect: ["suite 'nightly': no such file and no models/suites/nightly.yaml"]
- name: cli_unknown_scene
  kind: cli
  args: scene render orchard --out {out}/scene.png
  expect: ["scene 'orchard': no such file"]
- name: cli_unknown_camera
  kind: cli
  args: scene render seeding --camera drone --out {out}/scene.png
  expect: ["models/scenes/seeding.xml: no camera named 'drone' in the model"]
# ---- injection: no string from a file or the command line reaches a shell or a gnuplot command ---
# ({marker} is a file that only an injected command would create; every case checks it is absent)
- name: inject_suite_name_command_substitution
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: "x$(touch {marker})"
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:1", "key 'suite'", "expected a name", "got 'x$(touch"]
- name: inject_suite_name_backticks
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: "x`touch {marker}`"
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:1", "key 'suite'", "got 'x`touch"]
- name: inject_suite_name_gnuplot_newline_command
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: "a\n!touch {marker}\nb"
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:1", "key 'suite'", "got 'a\\x0a!touch"]
- name: inject_suite_name_gnuplot_quote
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: "a'; system('touch {marker}'); b='"
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:1", "key 'suite'", "expected a name", "system("]
- name: inject_task_name_backticks_demos_plot
  kind: inject
  setup: ["sed 's|^task: seeding|task: \"s`touch {marker}`\"|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --plot --out {out}/d
  expect: ["t.yaml:5", "key 'task'", "expected a name", "got 's`touch"]
- name: inject_task_name_command_substitution_episode
  kind: inject
  setup: ["sed 's|^task: seeding|task: \"s$(touch {marker})\"|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: episode --task {scratch}/t.yaml --method proposed-2 --target-id 0
  expect: ["t.yaml:5", "key 'task'", "got 's$(touch"]
- name: inject_task_name_quote_demos_plot
  kind: inject
  setup: ["sed \"s|^task: seeding|task: \\\"it's\\\"|\" {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --plot --out {out}/d
  expect: ["t.yaml:5", "key 'task'", "got 'it's'"]
- name: inject_segment_name_with_a_comma
  kind: inject
  setup: ["sed 's|name: seed_reaching|name: \"seed,reaching\"|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:", "key 'segments[0].name'", "got 'seed,reaching'"]
- name: inject_method_name_in_a_suite
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: "p$(touch {marker})"}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:6", "key 'methods[0].method'", "got 'p$(touch"]
- name: inject_task_of_a_suite
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: ["seeding;touch {marker}"]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:3", "key 'tasks'", "no such task file", "seeding;touch"]
- name: inject_out_folder_with_command_substitution
  kind: inject
  input: suite/unknown_task.yaml
  args: "run {in}/suite/unknown_task.yaml --out '{out}/o$(touch {marker})'"
  expect: ["unknown_task.yaml:4", "unknown task 'weeding'"]
- name: inject_seed_with_a_command
  kind: inject
  args: "run {in}/suite/good_one.yaml --seed '1;touch {marker}' --out {out}/r"
  expect: ["--seed: expected a seed, an integer 0..4294967295, got '1;touch"]
- name: inject_suite_name_with_a_space
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: my suite
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:1", "key 'suite'", "got 'my suite'"]
- name: suite_unknown_fit
  kind: suite
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      fit: [ls]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:6", "key 'fit'"]
- name: inject_unknown_key_with_a_newline
  kind: inject
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      "col\nour": 1
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:2", "key 'col\\x0aour'", "unknown key"]
# ---- paths: every output under its folder, every input inside models/ or beside its file ---------
- name: path_task_name_climbs_out_of_demos_out
  kind: path
  setup: ["sed 's|^task: seeding|task: ../../escaped/seeding|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:5", "key 'task'", "got '../../escaped/seeding'"]
  absent: ["{scratch}/escaped", "{scratch}/../escaped"]
- name: path_suite_name_climbs_out_with_update_baseline
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: ../../../../../../tmp/furrow-baseline-escape
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --update-baseline
  expect: ["s.yaml:1", "key 'suite'", "got '../../../../../../tmp/furrow-baseline-escape'"]
  absent: ["/tmp/furrow-baseline-escape.json", "{scratch}/results"]
- name: path_suite_name_empty
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: ""
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml
  expect: ["s.yaml:1", "key 'suite'", "got ''"]
  absent: ["{scratch}/results"]
- name: path_suite_name_dot_dot
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: ..
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml
  expect: ["s.yaml:1", "key 'suite'", "got '..'"]
- name: path_suite_name_with_a_slash
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: a/b
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml
  expect: ["s.yaml:1", "key 'suite'", "got 'a/b'"]
- name: path_suite_name_too_long
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml
  expect: ["s.yaml:1", "key 'suite'", "1 to 64 letters"]
- name: path_suite_name_starts_with_a_dash
  kind: path
  input: s.yaml
  files:
    s.yaml: |
      suite: -x
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml
  expect: ["s.yaml:1", "key 'suite'", "got '-x'"]
- name: path_scene_climbs_to_etc_passwd
  kind: path
  setup: ["sed 's|^scene: .*|scene: ../../../../../../../../../../../../etc/passwd|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:6", "key 'scene'", "leaves models/ and the task file's folder"]
- name: path_scene_absolute
  kind: path
  setup: ["sed 's|^scene: .*|scene: /etc/hostname|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: episode --task {scratch}/t.yaml --method proposed-2 --target-id 0
  expect: ["t.yaml:6", "key 'scene'", "'/etc/hostname' leaves models/"]
- name: path_scene_a_link_out_of_the_folder
  kind: path
  setup: ["sed 's|^scene: .*|scene: linked.xml|' {models}/tasks/seeding.yaml > {scratch}/t.yaml", "ln -s /etc/passwd {scratch}/linked.xml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:6", "key 'scene'", "'linked.xml' leaves models/"]
- name: path_mjcf_include_climbs_out
  kind: path
  input: inc.xml
  files:
    inc.xml: |
      <mujoco>
        <include file="../../../../../../../../../../../etc/passwd"/>
        <worldbody><geom type="box" size=".1 .1 .1"/></worldbody>
      </mujoco>
  args: scene render {files}/inc.xml --out {out}/s.png
  expect: ["inc.xml:2", "<include file> '../../../../../../../../../../../etc/passwd' leaves the model's folder and models/"]
- name: path_mjcf_include_absolute
  kind: path
  input: inc.xml
  files:
    inc.xml: |
      <mujoco>
        <worldbody><geom type="box" size=".1 .1 .1"/></worldbody>
        <include file='/etc/hostname'/>
      </mujoco>
  args: scene render {files}/inc.xml --out {out}/s.png
  expect: ["inc.xml:3", "<include file> '/etc/hostname' leaves"]
- name: path_mjcf_mesh_outside
  kind: path
  input: mesh.xml
  files:
    mesh.xml: |
      <mujoco>
        <asset>
          <mesh name="m" file="/etc/passwd"/>
        </asset>
        <worldbody><geom type="box" size=".1 .1 .1"/></worldbody>
      </mujoco>
  args: scene render {files}/mesh.xml --out {out}/s.png
  expect: ["mesh.xml:3", "<mesh file> '/etc/passwd' leaves"]
- name: path_mjcf_meshdir_outside
  kind: path
  input: meshdir.xml
  files:
    meshdir.xml: |
      <mujoco>
        <compiler meshdir="../../../../../../../../../../../etc"/>
        <worldbody><geom type="box" size=".1 .1 .1"/></worldbody>
      </mujoco>
  args: scene render {files}/meshdir.xml --out {out}/s.png
  expect: ["meshdir.xml:2", "<compiler meshdir>", "leaves"]
- name: path_mjcf_include_of_a_task_scene
  kind: path
  setup:
    - "printf '<mujoco>\\n  <include file=\"/etc/hostname\"/>\\n</mujoco>\\n' > {scratch}/scene.xml"
    - "sed 's|^scene: .*|scene: scene.xml|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["scene.xml:2", "<include file> '/etc/hostname' leaves"]
- name: path_demos_index_names_a_file_elsewhere
  kind: path
  setup:
    - "{furrow} demos --task seeding --out {scratch}/dm"
    - "sed -i '2s|seeding_0_joints.csv|../../../../../../../../etc/passwd|' {scratch}/dm/index.csv"
  args: episode --task seeding --demos {scratch}/dm --method proposed-2 --target-id 0
  expect: ["dm/index.csv: line 2", "column 'joints_file'", "got '../../../../../../../../etc/passwd'"]
- name: path_render_row_names_a_task_file
  kind: path
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "sed -i '2s|,seeding,|,../../../../../../tmp/evil,|' {out}/r/episodes.csv"
  args: render --results {out}/r --episode 0 --out {out}/renders
  expect: ["r/episodes.csv:2", "column 'task'", "'../../../../../../tmp/evil' is not a task of"]
- name: path_render_row_names_a_method_path
  kind: path
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "sed -i '2s|,conventional-1,|,../x,|' {out}/r/episodes.csv"
  args: render --results {out}/r --episode 0 --out {out}/renders
  expect: ["r/episodes.csv:2", "column 'method'", "got '../x'"]
# ---- output folders and files: furrow's own, never through a link, never over an input ----------
- name: output_dmp_fit_over_its_demonstration
  kind: output
  setup: ["cp {in}/csv/good_near.csv {out}/d.csv"]
  args: dmp fit {out}/d.csv --out {out}/d.csv
  expect: ["--out {out}/d.csv: is the input {out}/d.csv; furrow never writes over its input"]
- name: output_dmp_rollout_over_its_model
  kind: output
  setup: ["cp {in}/dmp/good_reach.json {out}/m.json"]
  args: dmp rollout {out}/m.json --out {out}/m.json
  expect: ["--out {out}/m.json: is the input {out}/m.json"]
- name: output_dmp_generalize_over_a_demonstration
  kind: output
  setup: ["cp {in}/csv/good_near.csv {out}/d.csv"]
  args: dmp generalize --method proposed-2 --demo {in}/csv/good_near.csv --demo {out}/d.csv --goal 0.7 -0.5 0.5 --out {out}/d.csv
  expect: ["--out {out}/d.csv: is the input {out}/d.csv"]
- name: output_dmp_fit_over_a_link_to_the_demonstration
  kind: output
  setup: ["cp {in}/csv/good_near.csv {out}/d.csv", "ln -s d.csv {out}/alias.csv"]
  args: dmp fit {out}/d.csv --out {out}/alias.csv
  expect: ["--out {out}/alias.csv: is the input {out}/d.csv"]
- name: output_plan_over_a_demonstration
  kind: output
  setup: ["{furrow} demos --task seeding --out {scratch}/dm"]
  args: plan --task seeding --demos {scratch}/dm --method proposed-2 --target-id 0 --out {scratch}/dm/seeding_0_tool.csv
  expect: ["--out {scratch}/dm/seeding_0_tool.csv: is the input"]
- name: output_scene_render_over_the_scene
  kind: output
  input: box.xml
  files:
    box.xml: |
      <mujoco><worldbody><geom type="box" size=".1 .1 .1"/></worldbody></mujoco>
  args: scene render {files}/box.xml --out {files}/box.xml
  expect: ["--out {files}/box.xml: is the input {files}/box.xml"]
- name: output_dmp_fit_through_a_link
  kind: output
  setup: ["echo mine > {scratch}/victim.json", "ln -s {scratch}/victim.json {out}/m.json"]
  args: dmp fit {in}/csv/good_near.csv --out {out}/m.json
  expect: ["{out}/m.json: is a symbolic link; furrow never writes through one"]
- name: output_dmp_rollout_through_a_dangling_link
  kind: output
  setup: ["ln -s {scratch}/nowhere.csv {out}/r.csv"]
  args: dmp rollout {in}/dmp/good_reach.json --out {out}/r.csv
  expect: ["{out}/r.csv: is a symbolic link"]
  absent: ["{scratch}/nowhere.csv"]
- name: output_timings_csv_a_link_on_resume
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "echo mine > {scratch}/victim.csv && rm {out}/r/timings.csv && ln -s {scratch}/victim.csv {out}/r/timings.csv"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/timings.csv: is a symbolic link"]
- name: output_journal_a_link_on_resume
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "mv {out}/r/journal.csv {scratch}/journal.csv && ln -s {scratch}/journal.csv {out}/r/journal.csv"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv: is a symbolic link"]
- name: output_episodes_csv_a_link_on_resume
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "rm {out}/r/episodes.csv && ln -s {scratch}/victim.csv {out}/r/episodes.csv"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/episodes.csv: is a symbolic link"]
  absent: ["{scratch}/victim.csv"]
- name: output_manifest_a_link_on_resume
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "mv {out}/r/manifest.json {scratch}/m.json && ln -s {scratch}/m.json {out}/r/manifest.json"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/manifest.json: is a symbolic link"]
- name: output_plots_folder_a_link_on_report
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "mv {out}/r/plots {scratch}/elsewhere && ln -s {scratch}/elsewhere {out}/r/plots"
  args: report {out}/r
  expect: ["{out}/r/plots: is a symbolic link"]
- name: output_a_plot_a_link_on_resume
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "rm {out}/r/plots/fig9_indices.png && ln -s {scratch}/victim.png {out}/r/plots/fig9_indices.png"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/plots/fig9_indices.png: is a symbolic link"]
- name: output_lock_a_link
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/r"
    - "ln -s {scratch}/victim {out}/r/.lock"
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r/.lock: is a symbolic link"]
- name: output_folder_holds_the_users_report
  kind: output
  setup: ["mkdir {out}/r && echo 'my notes' > {out}/r/report.md"]
  args: run {in}/suite/good_one.yaml --out {out}/r
  expect: ["{out}/r: the folder holds 'report.md' and no manifest.json of furrow's", "--force"]
- name: output_folder_holds_the_users_summary
  kind: output
  setup: ["mkdir {out}/r && echo '{}' > {out}/r/summary.json"]
  args: run {in}/suite/good_one.yaml --resume --out {out}/r
  expect: ["{out}/r: the folder holds 'summary.json'"]
- name: output_folder_holds_a_manifest_of_another_program
  kind: output
  setup: ["mkdir {out}/r && echo '{\"name\": \"mine\"}' > {out}/r/manifest.json"]
  args: run {in}/suite/good_one.yaml --out {out}/r
  expect: ["{out}/r: the folder holds 'manifest.json' and no manifest.json of furrow's"]
- name: output_merge_into_the_users_folder
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "mkdir {out}/m && echo mine > {out}/m/notes.txt"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["{out}/m: the folder holds 'notes.txt'"]
- name: output_merge_into_a_shards_folder
  kind: output
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
  args: merge {out}/s1 {out}/s2 --out {out}/s1
  expect: ["merge: --out {out}/s1 is one of the shards' folders"]
- name: output_demos_into_the_users_folder
  kind: output
  setup: ["mkdir {out}/d && echo mine > {out}/d/notes.txt"]
  args: demos --task seeding --out {out}/d
  expect: ["{out}/d: the folder holds 'notes.txt' and no index.csv of furrow's"]
- name: output_out_is_a_file
  kind: output
  setup: ["echo mine > {out}/f"]
  args: run {in}/suite/good_one.yaml --out {out}/f
  expect: ["{out}/f: is not a folder"]
- name: output_out_empty
  kind: output
  args: "run {in}/suite/good_one.yaml --out ''"
  expect: ["--out: expected a folder, got ''"]
- name: output_a_journal_is_there_without_resume
  kind: output
  setup: ["{furrow} run {in}/suite/good_one.yaml --out {out}/r"]
  args: run {in}/suite/good_one.yaml --out {out}/r
  expect: ["{out}/r/journal.csv: a journal is already there; use --resume"]
- name: output_update_baseline_of_a_shard
  kind: output
  args: run {in}/suite/good_two.yaml --shard 1/2 --update-baseline --out {out}/r
  expect: ["--update-baseline: a shard (--shard 1/2) is not the whole suite"]
# ---- a damaged journal: only a cut last line is dropped; any other damage refuses the resume -----
# (good_two's journal, run with --jobs 1: line 1 the header, line 2 episode 0, line 3 episode 1)
- name: journal_line_changed_in_the_middle
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -i '2s/,seeding,/,seedinG,/' {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:2: damaged line '0,2,seedinG,", "its check does not match"]
- name: journal_garbage_line_in_the_middle
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -i '1a abc,garbage' {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:2: damaged line 'abc,garbage'"]
- name: journal_garbage_last_line_with_its_newline
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "echo 'abc,garbage' >> {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:4: damaged line 'abc,garbage'"]
- name: journal_binary_bytes
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "printf '\\000\\377\\001\\n' >> {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:4: damaged line '\\x00\\xff\\x01'"]
- name: journal_index_not_a_number
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sh {in}/tools/journal_line.sh 'abc,garbage' >> {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:4: the episode index of 'abc,garbage,", "is not a number"]
- name: journal_row_of_four_fields
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r"
    - "sed -i '3d' {out}/r/journal.csv && sh {in}/tools/journal_line.sh '1,2,seeding,x' >> {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:3: expected 27 cells (the columns of episodes.csv), got 3 in '2,seeding,x'"]
- name: journal_index_out_of_range
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r"
    - "row=$(sed -n '3s/^1,\\(.*\\),[0-9a-f]*$/\\1/p' {out}/r/journal.csv) && sed -i '3d' {out}/r/journal.csv && sh {in}/tools/journal_line.sh \"999999,$row\" >> {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:3: episode index 999999 is outside the suite's 0..1"]
- name: journal_index_negative
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r"
    - "row=$(sed -n '3s/^1,\\(.*\\),[0-9a-f]*$/\\1/p' {out}/r/journal.csv) && sed -i '3d' {out}/r/journal.csv && sh {in}/tools/journal_line.sh \"-1,$row\" >> {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:3: episode index -1 is outside the suite's 0..1"]
- name: journal_index_outside_the_shard
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/r"
    - "{furrow} run {in}/suite/good_two.yaml --out {out}/whole"
    - "grep '^1,' {out}/whole/journal.csv >> {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --shard 1/2 --resume --out {out}/r
  expect: ["{out}/r/journal.csv:3: episode 1 is not shard 1/2's (furrow run --shard)"]
- name: journal_episode_twice
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -n '2p' {out}/r/journal.csv >> {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:4: episode 0 is already on line 2"]
- name: journal_row_of_another_episode
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r"
    - "row=$(sed -n '2s/^0,\\(.*\\),[0-9a-f]*$/\\1/p' {out}/r/journal.csv) && sed -i '3d' {out}/r/journal.csv && sh {in}/tools/journal_line.sh \"1,$row\" >> {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:3: the row is not the suite's episode 1 (session 2, seeding, conventional-1, seed 1, target 24)"]
- name: journal_header_changed
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -i '1s/\"shard\":\"1\\/1\"/\"shard\":\"1\\/2\"/' {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:1: damaged line '#furrow-journal"]
- name: journal_of_an_older_furrow_without_a_header
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -i '1d' {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:1: not the header of a furrow journal", "start a new --out"]
- name: journal_empty_file
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", ": > {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv: empty: not a furrow journal"]
- name: journal_header_cut
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "head -c 40 {out}/r/journal.csv > {scratch}/j && cp {scratch}/j {out}/r/journal.csv"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:1: the header line is cut"]
- name: journal_forged_header_shard
  kind: journal
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r"
    - "h=$(sed -n '1s/,[0-9a-f]*$//p' {out}/r/journal.csv | sed 's/\"shard\":\"1\\/1\"/\"shard\":\"x\"/') && sed -i '1d' {out}/r/journal.csv && { sh {in}/tools/journal_line.sh \"$h\"; cat {out}/r/journal.csv; } > {scratch}/j && cp {scratch}/j {out}/r/journal.csv"
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv:1: not the header of a furrow journal"]
- name: journal_of_another_suite
  kind: journal
  setup: ["{furrow} run {in}/suite/good_one.yaml --out {out}/r"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv: the journal is another run's:", "suite.suite: \"one\" in the journal, \"two\" now", "suite.targets: [12] in the journal, [0,24] now"]
- name: journal_suite_edited_then_resumed
  kind: journal
  setup:
    - "cp {in}/suite/good_two.yaml {scratch}/s.yaml && {furrow} run {scratch}/s.yaml --jobs 1 --out {out}/r"
    - "sed -i 's/targets: \\[0, 24\\]/targets: [24, 0]/' {scratch}/s.yaml"
  args: run {scratch}/s.yaml --resume --out {out}/r
  expect: ["{out}/r/journal.csv: the journal is another run's: suite.targets: [0,24] in the journal, [24,0] now"]
- name: journal_other_seed_on_resume
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --seed 2 --out {out}/r"]
  args: run {in}/suite/good_two.yaml --resume --out {out}/r
  expect: ["the journal is another run's: suite.demo_seeds: [2] in the journal, [1] now"]
- name: journal_other_shard_on_resume
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/r"]
  args: run {in}/suite/good_two.yaml --shard 2/2 --resume --out {out}/r
  expect: ["{out}/r/journal.csv: the journal is shard 1/2's, this run is shard 2/2's"]
- name: journal_report_of_another_suite
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "cp {in}/suite/good_one.yaml {out}/r/suite.yaml"]
  args: report {out}/r
  expect: ["{out}/r/journal.csv: the journal ran another suite than its folder's suite.yaml", "suite.suite: \"two\" in the journal, \"one\" in suite.yaml"]
- name: journal_report_of_a_damaged_journal
  kind: journal
  setup: ["{furrow} run {in}/suite/good_two.yaml --jobs 1 --out {out}/r", "sed -i '3s/,seeding,/,seedinG,/' {out}/r/journal.csv"]
  args: report {out}/r
  expect: ["{out}/r/journal.csv:3: damaged line"]
# ---- merge: the shards of one run, each once, none missing ---------------------------------------
- name: merge_shards_of_other_seeds
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --seed 2 --out {out}/s2"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["merge: {out}/s2 is another run than {out}/s1: suite.demo_seeds: [2] in {out}/s2, [1] in {out}/s1"]
- name: merge_shards_of_another_suite
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_one.yaml --shard 2/2 --out {out}/s2"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["merge: {out}/s2 is another run than {out}/s1:", "suite.suite: \"one\" in {out}/s2, \"two\" in {out}/s1"]
- name: merge_a_folder_twice
  kind: merge
  setup: ["{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"]
  args: merge {out}/s1 {out}/s1 --out {out}/m
  expect: ["merge: {out}/s1 is given twice"]
- name: merge_an_extra_copy_of_a_shard
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "cp -r {out}/s1 {out}/s1-copy"
  args: merge {out}/s1 {out}/s2 {out}/s1-copy --out {out}/m
  expect: ["merge: {out}/s1 (shard 1/2) and {out}/s1-copy (shard 1/2) both hold episode 0"]
- name: merge_overlapping_splits
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "{furrow} run {in}/suite/good_two.yaml --out {out}/whole"
  args: merge {out}/whole {out}/s2 --out {out}/m
  expect: ["merge: {out}/whole (shard 1/1) and {out}/s2 (shard 2/2) both hold episode 1"]
- name: merge_a_missing_shard
  kind: merge
  setup: ["{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"]
  args: merge {out}/s1 --out {out}/m
  expect: ["merge: the folders hold 1 of the suite's 2 episodes; episodes 1..1 are in none of them (shard 2/2"]
- name: merge_an_unfinished_shard
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "sed -i '2d' {out}/s2/journal.csv"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["episodes 1..1 are in none of them", "not finished: --resume it"]
- name: merge_a_folder_without_a_journal
  kind: merge
  setup: ["{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1", "mkdir {out}/empty"]
  args: merge {out}/s1 {out}/empty --out {out}/m
  expect: ["merge: {out}/empty: no journal.csv"]
- name: merge_a_damaged_shard
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "sed -i '2s/,seeding,/,seedinG,/' {out}/s2/journal.csv"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["{out}/s2/journal.csv:2: damaged line"]
- name: merge_into_another_runs_results
  kind: merge
  setup:
    - "{furrow} run {in}/suite/good_two.yaml --shard 1/2 --out {out}/s1"
    - "{furrow} run {in}/suite/good_two.yaml --shard 2/2 --out {out}/s2"
    - "{furrow} run {in}/suite/good_one.yaml --out {out}/m"
  args: merge {out}/s1 {out}/s2 --out {out}/m
  expect: ["{out}/m/journal.csv: the folder holds another run:", "use another --out"]
# ---- bounds: sizes, counts and seeds a run can hold, each a clear error --------------------------
- name: bounds_suite_of_a_hundred_million_episodes
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: huge
      sessions: [1]
      tasks: [seeding]
      grid: {rows: 101, columns: 101}
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: conventional-db}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml: the suite has 104060401 episodes, more than the 4000000 furrow lists at once"]
- name: bounds_run_too_big_for_one_shard
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: big
      sessions: [1]
      tasks: [seeding]
      grid: {rows: 27, columns: 27}
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: conventional-db}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml: this run would hold 531441 of the suite's 531441 episodes, more than 500000 in one run: split it with --shard 1/2 .. --shard 2/2"]
- name: bounds_grid_rows_past_101
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: g
      sessions: [2]
      tasks: [seeding]
      grid: {rows: 103, columns: 5}
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'grid.rows'", "expected an odd number 3..101 (the grid has a middle), got 103"]
- name: bounds_grid_extent_zero
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: g
      sessions: [2]
      tasks: [seeding]
      grid: {extent: 0}
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'grid.extent'", "expected a factor in (0, 4]", "got 0"]
- name: bounds_task_grid_past_101
  kind: bounds
  setup: ["sed 's|^  rows: 5|  rows: 102|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:15", "key 'grid.rows'", "expected at most 101, got 102"]
- name: bounds_jobs_zero
  kind: bounds
  args: run {in}/suite/good_one.yaml --jobs 0 --out {out}/r
  expect: ["--jobs: expected 1..", "(4 x the cores), got 0"]
- name: bounds_jobs_negative
  kind: bounds
  args: run {in}/suite/good_one.yaml --jobs -1 --out {out}/r
  expect: ["--jobs: expected 1..", "got -1"]
- name: bounds_jobs_ten_thousand
  kind: bounds
  args: run {in}/suite/good_one.yaml --jobs 10000 --out {out}/r
  expect: ["--jobs: expected 1..", "got 10000"]
- name: bounds_kernels_a_hundred_million
  kind: bounds
  args: dmp fit {in}/csv/good_near.csv --kernels 100000000 --out {out}/m.json
  expect: ["--kernels: expected at most 1000 kernels per DoF, got 100000000"]
  absent: ["{out}/m.json"]
- name: bounds_kernels_of_generalize
  kind: bounds
  args: dmp generalize --method proposed-2 --demo {in}/csv/good_near.csv --demo {in}/csv/good_near.csv --goal 0.7 -0.5 0.5 --kernels 5000 --out {out}/p.csv
  expect: ["--kernels: expected at most 1000 kernels per DoF, got 5000"]
- name: bounds_rollout_of_a_billion_samples
  kind: bounds
  args: dmp rollout {in}/dmp/good_reach.json --dt 1e-9 --out {out}/r.csv
  expect: ["--dt 1e-09 over", "samples, more than 10000000"]
- name: bounds_seed_negative_on_the_command_line
  kind: bounds
  args: run {in}/suite/good_one.yaml --seed -1 --out {out}/r
  expect: ["--seed: expected a seed, an integer 0..4294967295, got '-1'"]
- name: bounds_seed_past_two_to_the_32
  kind: bounds
  args: run {in}/suite/good_one.yaml --seed 4294967296 --out {out}/r
  expect: ["--seed: expected a seed, an integer 0..4294967295, got '4294967296'"]
- name: bounds_seed_not_a_number
  kind: bounds
  args: run {in}/suite/good_one.yaml --seed abc --out {out}/r
  expect: ["--seed: expected a seed", "got 'abc'"]
- name: bounds_seed_given_twice
  kind: bounds
  args: run {in}/suite/good_one.yaml --seed 3 --seed 3 --out {out}/r
  expect: ["--seed: 3 is given twice"]
- name: bounds_demos_seed_past_two_to_the_32
  kind: bounds
  args: demos --task seeding --seed 4294967296 --out {out}/d
  expect: ["--seed: expected a seed, an integer 0..4294967295, got 4294967296"]
- name: bounds_yaml_seed_negative
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [-1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'demo_seeds'", "expected a seed, an integer 0..4294967295, got '-1'"]
- name: bounds_yaml_seed_past_two_to_the_32
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [4294967296]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'demo_seeds'", "got '4294967296'"]
- name: bounds_yaml_seed_a_fraction
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1.5]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'demo_seeds'", "got '1.5'"]
- name: bounds_target_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      targets: [12, 12]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'targets'", "'12' is listed twice"]
- name: bounds_task_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding, seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:3", "key 'tasks'", "'seeding' is listed twice"]
- name: bounds_seed_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1, 1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:4", "key 'demo_seeds'", "'1' is listed twice"]
- name: bounds_guard_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false, false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:5", "key 'workspace_guard'", "'false' is listed twice"]
- name: bounds_session_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2, 2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:2", "key 'sessions'", "'2' is listed twice"]
- name: bounds_method_twice
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods:
        - {method: conventional-db, db_size: 9}
        - {method: conventional-db, db_size: 9}
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:8", "key 'methods[1]'", "'conventional-db/9' is listed twice"]
- name: bounds_yaml_key_twice_at_the_top
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      tasks: [digging]
      methods: [{method: proposed-2}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:6", "key 'tasks'", "appears twice in the same map"]
- name: bounds_yaml_key_twice_in_a_method
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2, method: conventional-1}]
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:6", "key 'methods[0].method'", "appears twice"]
- name: bounds_yaml_key_twice_in_a_task
  kind: bounds
  setup: ["sed '/^  rows: 5/p' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:16", "key 'grid.rows'", "appears twice in the same map"]
- name: bounds_yaml_pose_twice_in_a_task
  kind: bounds
  setup: ["sed '/^  seed: /p' {models}/tasks/seeding.yaml > {scratch}/t.yaml"]
  args: demos --task {scratch}/t.yaml --out {out}/d
  expect: ["t.yaml:31", "key 'poses.seed'", "appears twice"]
- name: bounds_dbt_minutes_negative
  kind: bounds
  input: s.yaml
  files:
    s.yaml: |
      suite: s
      sessions: [2]
      tasks: [seeding]
      demo_seeds: [1]
      workspace_guard: [false]
      methods: [{method: proposed-2}]
      dbt_minutes_per_demo: -5
  args: run {files}/s.yaml --out {out}/r
  expect: ["s.yaml:7", "key 'dbt_minutes_per_demo'", "expected minutes >= 0, got -5"]
# ---- models with numbers that are not finite ----------------------------------------------------
- name: mjcf_nan_position
  kind: mjcf
  input: nan.xml
  files:
    nan.xml: |
      <mujoco>
        <worldbody>
          <body name="cube" pos="nan 0 0"><geom type="box" size=".1 .1 .1"/></body>
        </worldbody>
      </mujoco>
  args: scene render {files}/nan.xml --out {out}/s.png
  expect: ["nan.xml:3: <body pos> 'nan 0 0' holds a number that is not finite: a model must hold finite numbers"]
- name: mjcf_infinite_size
  kind: mjcf
  input: inf.xml
  files:
    inf.xml: |
      <mujoco>
        <worldbody><geom name="slab" type="box" size="inf .1 .1"/></worldbody>
      </mujoco>
  args: scene render {files}/inf.xml --out {out}/s.png
  expect: ["inf.xml:2: <geom size> 'inf .1 .1' holds a number that is not finite"]
- name: mjcf_nan_gravity
  kind: mjcf
  input: gravity.xml
  files:
    gravity.xml: |
      <mujoco>
        <option gravity="0 0 nan"/>
        <worldbody><geom type="box" size=".1 .1 .1"/></worldbody>
      </mujoco>
  args: scene render {files}/gravity.xml --out {out}/s.png
  expect: ["gravity.xml:2: <option gravity> '0 0 nan' holds a number that is not finite"]
- name: mjcf_nan_in_a_task_scene
  kind: mjcf
  setup:
    - "printf '<mujoco>\\n  <worldbody>\\n    <body name=\"bed\" pos=\"0 nan 0\"><geom type=\"box\" size=\".1 .1 .1\"/></body>\\n  </worldbody>\\n</mujoco>\\n' > {scratch}/scene.xml"
    - "sed 's|^scene: .*|scene: scene.xml|' {models}/tasks/seeding.yaml > {scratch}/t.yaml"
  args: episode --task {scratch}/t.yaml --method proposed-2 --target-id 0
  expect: ["scene.xml:3: <body pos> '0 nan 0' holds a number that is not finite"]
# ---- CSV: a byte order mark is stripped, or named where it is not the first bytes ----------------
- name: csv_bom_before_a_bad_header
  kind: csv
  input: bom.csv
  files:
    bom.csv: "\uFEFFtime,x\n0,1\n"
  args: dmp fit {files}/bom.csv --out {out}/m.json
  expect: ["bom.csv: line 1: column 1: expected the header 't', got 'time'"]
- name: csv_bom_inside_a_cell
  kind: csv
  input: bom_cell.csv
  files:
    bom_cell.csv: "t,x\n0,\uFEFF1\n"
  args: dmp fit {files}/bom_cell.csv --out {out}/m.json
  expect: ["bom_cell.csv: line 2", "column 'x': expected a number, got '<BOM>1'"]
# ---- more command lines ---------------------------------------------------------------------------
- name: cli_render_an_episode_past_the_end
  kind: cli
  setup: ["{furrow} run {in}/suite/good_one.yaml --out {out}/r"]
  args: render --results {out}/r --episode 999999 --out {out}/renders
  expect: ["{out}/r/episodes.csv: no episode 999999 (ids are 0-based rows, 0..0)"]
- name: cli_report_of_a_folder_without_a_run
  kind: cli
  args: report {out}
  expect: ["suite '{out}/suite.yaml': no such file"]
- name: cli_shard_zero
  kind: cli
  args: run {in}/suite/good_one.yaml --shard 0/2 --out {out}/r
  expect: ["--shard 0/2: expected I/N with 1 <= I <= N"]
