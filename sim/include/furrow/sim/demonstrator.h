#pragma once
/// \file demonstrator.h
/// The simulated human demonstrator: it stands in for the person who moves Tiago's arm by hand
/// (paper Sec. IV.B.3) and produces the kinesthetic recordings every method is measured against.
///
/// Model, per segment of the task (parameters in the task YAML, with their reasons):
///   1. Hand path. The tool-frame path is a C2 cubic spline through the segment's start, its via
///      points and its end. Transfers (`lift: true`) arc over the scene: two knots at a quarter
///      and three quarters of the way, clearance + clearance_per_m * (horizontal distance) above
///      the lower end point (and no lower than the higher one), so longer transports lift
///      higher. The tool's
///      yaw turns toward the point it is heading for (tool_orientation below); scoop depth and
///      can tilt are constants of the task's poses.
///   2. Timing. The hand moves along the path, in sub-movements that end at the knots marked
///      `stop` (where a person pauses: over the hole, before the scoop), each with a minimum-jerk profile in path length
///      (Flash & Hogan 1985) in the spline parameter, over a duration from Fitts' law in its Shannon form
///      (MacKenzie 1992): T = a + b log2(1 + D / W), D the path length [m] (a rotation counts
///      kRotationLength metres per radian).
///   3. Variation. Seeded person-to-person variation: every via point and end point is jittered
///      by an isotropic Gaussian (SD via_jitter_m) and every duration scaled by 1 + N(0, SD
///      duration_jitter), both clipped at 3 SD.
///   4. Recording. The path is mapped onto the robot by warm-started trajectory IK (torso and
///      7 arm joints, position and orientation, inside the joint limits), sampled at rate_hz,
///      with Gaussian encoder noise; the Cartesian demo is the FK of the noisy joints, as the
///      paper's pipeline does (Fig. 1).
///   5. Checks. A transfer with a single knot that the arm cannot follow within its joint limits
///      is moved in joint space instead and counted (Demonstration::joint_space_fallbacks, printed
///      by `furrow demos`); any other unreachable sample, or a tool position outside the task's
///      workspace box, is an error (furrow::Error naming the task, target, segment and time),
///      never a silent clip.
/// Same task, target and seed give bit-identical recordings (the generator is SplitMix64 with
/// Box-Muller, not the standard library's distributions).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "furrow/kinematics/chain.h"
#include "furrow/planner/trajectory.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// Length charged per radian of tool rotation in path lengths and Fitts' D [m/rad]: a wrist
/// turn of 1 rad takes about as long as moving the hand 10 cm.
inline constexpr double kRotationLength = 0.1;

/// Home posture of the recorded chain (torso, arm_1..7) [m, rad]: PAL's home.
Eigen::VectorXd chain_home();

/// Tool orientation for `approach` with the tool's yaw toward `position` as seen from the
/// shoulder (plus yaw_offset), then tilted by `tilt` about the tool's own y axis [rad].
Eigen::Quaterniond tool_orientation(Approach approach, const Eigen::Vector3d& position,
                                    double yaw_offset, double tilt);

/// Nominal pose of the grasp frame for `pose` at `target` (before the demonstrator's jitter):
/// home, a fixed pose or a target offset, with the tool orientation of the task's approach and
/// the pose's tool_point moved onto the position. `home` is the grasp frame at the home posture.
Eigen::Isometry3d nominal_pose(const TaskSpec& task, const PoseSpec& pose, const Eigen::Vector3d& target,
                               const Eigen::Isometry3d& home);

/// A timed event of a demonstration (grasp, release, detach).
struct DemoEvent {
  int sample = 0;      ///< sample index at which the hand passes the event's pose
  int segment = 0;     ///< segment index
  std::string name;    ///< grasp | release | detach
};

/// One recorded demonstration.
struct Demonstration {
  std::string task;
  int target_id = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< [m]
  Trajectory joints;  ///< t + the chain's joint names (rate_hz, with encoder noise)
  Trajectory tool;    ///< t,x,y,z,qw,qx,qy,qz of gripper_grasping_frame: FK of `joints`
  Trajectory hand;    ///< the demonstrator's intended hand path (same columns as `tool`)
  std::vector<std::string> segment_names;  ///< (n_segments)
  std::vector<int> segment_end;            ///< last sample index of each segment (n_segments)
  std::vector<DemoEvent> events;
  int key_sample = 0;  ///< sample at the task's key pose (errors are measured there)
  /// Plain transfers the arm could not follow by hand path within its joint limits, recorded as
  /// joint-space moves to their end instead (see Demonstrator).
  int joint_space_fallbacks = 0;
  /// Time a person needs to record it [s]: the motion itself (DBT uses its own parameter).
  double duration() const { return joints.duration(); }
};

/// Records demonstrations of one task. Holds the chain and an IK solver: one per thread.
class Demonstrator {
 public:
  /// `chain` from base_footprint to gripper_grasping_frame of models/tiago/tiago.urdf.
  Demonstrator(const TaskSpec& task, const kinematics::Chain& chain);
  ~Demonstrator();

  /// Records the demonstration at target `target_id` for demonstrator seed `seed`.
  /// Throws furrow::Error if the target id is out of range or the path cannot be recorded.
  Demonstration record(int target_id, std::uint64_t seed);

  /// Records at an arbitrary target position [m] (tests, session 3). `target_id` labels it.
  Demonstration record_at(const Eigen::Vector3d& target, int target_id, std::uint64_t seed);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// FK of a joint recording (t + joint names of `chain`, in any column order) into the tool CSV
/// columns t,x,y,z,qw,qx,qy,qz. Throws furrow::Error naming a missing joint column or a value
/// outside the joint limits.
Trajectory tool_from_joints(const kinematics::Chain& chain, const Trajectory& joints,
                            const std::string& source);

}  // namespace furrow::sim
