#pragma once
/// \file task.h
/// A task definition: the paper's subtasks as segments, the 5 x 5 target grid, the workspace
/// box, tolerances, the goal and the simulated demonstrator's parameters. Plain data, read from
/// models/tasks/<task>.yaml by furrow::io::load_task (experiments/io/include/furrow/io/task_yaml.h).
///
/// All positions are of `gripper_grasping_frame` in `base_footprint` [m]. A pose is either the
/// robot's home, a named fixed pose of the scene, or an offset from the episode's target.
/// Orientations follow from the task's approach (see tool_orientation in demonstrator.h): they
/// are not written down per pose, except an optional tilt.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "furrow/planner/dmp.h"

namespace furrow::sim {

/// Axis-aligned box in base_footprint [m].
struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  /// Distance [m] by which p lies outside the box (0 inside).
  double violation(const Eigen::Vector3d& p) const {
    return (min - p).cwiseMax(p - max).cwiseMax(0.0).norm();
  }
  bool contains(const Eigen::Vector3d& p) const { return violation(p) == 0.0; }
};

/// How the tool is held.
enum class Approach {
  kDown,     ///< approach axis pointing down (bed tasks)
  kForward,  ///< approach axis horizontal, away from the robot (harvesting)
};

/// Where a via point or segment end lies.
struct PoseSpec {
  enum class Frame { kHome, kFixed, kTarget };
  Frame frame = Frame::kHome;
  std::string name;                                 ///< the fixed pose's name (kFixed)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< kFixed: absolute; kTarget: offset [m]
  double tilt = 0.0;     ///< rotation of the tool about its own y axis [rad] (pouring, dumping)
  bool has_approach = false;           ///< override the task's approach at this pose
  Approach approach = Approach::kDown;  ///< used when has_approach
  std::string event;     ///< "" or what happens when the hand passes here: grasp, release, detach
  bool joint_space = false;  ///< reached by a joint-space move (a change of grip), not a hand path
  bool stop = false;  ///< the hand comes to rest here: a new minimum-jerk movement starts
  bool key = false;   ///< the task's key pose (errors are reported there); one per task
  /// A point of the tool (or of the object it holds) in the tool frame [m]: the pose puts this
  /// point, rather than the grasp frame, at `position` (the spout over the seeds, the fruit
  /// between the finger pads).
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();
};

/// One subtask: a hand path from where the previous segment ended, through `via`, to `end`.
struct SegmentSpec {
  std::string name;
  std::vector<PoseSpec> via;  ///< intermediate points, in order
  PoseSpec end;
  bool lift = false;  ///< arc over the scene (clearance rule of the demonstrator)
};

/// A contact the task means to make: the held `object` against the scene geom `geom` (the
/// trowel's blade in the soil). The contact rule never judges it (contacts.h).
struct IntendedContact {
  std::string object;  ///< free body name
  std::string geom;    ///< scene geom name
};

/// The simulated demonstrator's parameters; the reasoning for each value is beside it in YAML.
struct DemonstratorParams {
  double rate_hz = 100.0;             ///< recording rate [Hz]
  double fitts_a = 1.0;               ///< Fitts-law intercept [s]
  double fitts_b = 0.5;               ///< Fitts-law slope [s/bit]
  double fitts_width = 0.02;          ///< target width in the index of difficulty [m]
  double clearance = 0.05;            ///< lift above the lower end of a transfer [m]
  double clearance_per_metre = 0.2;   ///< extra lift per metre of horizontal transport [-]
  double via_jitter = 0.003;          ///< SD of the via-point jitter [m]
  double duration_jitter = 0.10;      ///< SD of the relative duration variation [-]
  double encoder_noise_arm = 5e-5;    ///< SD of the arm encoder noise [rad]
  double encoder_noise_torso = 1e-5;  ///< SD of the torso encoder noise [m]
  double yaw_offset = 0.0;            ///< tool yaw relative to the radial direction [rad]
};

/// A task's goal: a registered goal type (goal_types.h) and its parameters, each with its
/// reason beside it in YAML. How the goal is measured: sim/src/goals/<type>.cc.
struct GoalSpec {
  std::string type;                          ///< e.g. fruit_in_crate
  std::map<std::string, double> numbers;     ///< its numeric parameters, by name
  std::map<std::string, Box> boxes;          ///< its box parameters, by name
  std::map<std::string, std::string> segments;  ///< its segment parameters: a segment's name
};

/// A whole task.
struct TaskSpec {
  std::string name;    ///< digging, seeding, irrigation, harvesting
  std::string source;  ///< the YAML file it came from (for messages)
  std::string scene;   ///< MJCF scene path, resolved against models/

  // the 5 x 5 target grid: target id = row * columns + column
  Eigen::Vector3d grid_origin = Eigen::Vector3d::Zero();  ///< target 0 [m]
  Eigen::Vector3d row_step = Eigen::Vector3d::Zero();     ///< from row r to r + 1 [m]
  Eigen::Vector3d column_step = Eigen::Vector3d::Zero();  ///< from column c to c + 1 [m]
  int rows = 5;
  int columns = 5;
  int boundary_targets[2] = {0, 24};  ///< opposite corners (proposed-2's demonstrations)
  int middle_target = 12;             ///< conventional-1's demonstration

  Box workspace;                          ///< the paper's "reachable workspace for the task"
  double position_tolerance = 0.02;       ///< success tolerance at the task's key pose [m]
  double orientation_tolerance = 0.2;     ///< success tolerance at the key pose [rad]
  Approach approach = Approach::kDown;
  std::map<std::string, Eigen::Vector3d> poses;  ///< fixed poses by name [m]
  std::vector<SegmentSpec> segments;
  std::vector<IntendedContact> intended_contacts;
  GoalSpec goal;
  DemonstratorParams demonstrator;
  /// How the methods fit DMPs to the demonstrations: the task file's `fit:`, which a suite's
  /// `fit:` overrides (lwr: the paper's Eq. 6; ls: global ridge least squares).
  dmp::FitMethod fit = dmp::FitMethod::kLwr;

  int n_targets() const { return rows * columns; }
  /// Position of target `id` (0 .. n_targets - 1) [m].
  Eigen::Vector3d target(int id) const {
    return grid_origin + (id / columns) * row_step + (id % columns) * column_step;
  }
};

}  // namespace furrow::sim
