#pragma once
/// \file demonstrator.h
/// The simulated human demonstrator: it stands in for the person who moves Tiago's arm by hand
/// (paper Sec. IV.B.3) and produces the kinesthetic recordings every method is measured against.
///
/// Model, per segment of the task (parameters in the task YAML, with their reasons):
///   1. Hand path. The tool-frame path is a C2 cubic spline through the segment's start, its via
///      points and its end, in its chord-length parameter. Transfers (`lift: true`) arc over the
///      scene: two knots at a quarter and three quarters of the way, clearance +
///      clearance_per_m * (horizontal distance) above the lower end point (and no lower than the
///      higher one), so longer transports lift higher. The tool's yaw turns toward the point it
///      heads for (tool_orientation below); scoop depth and can tilt are constants of the poses.
///      The tucked arm unfolds from home to the first knot in joint space, and folds back the
///      same way (through the configuration it unfolded into); knots marked `joint_space` (a
///      change of grip) are also reached in joint space, each in the nearest configuration.
///   2. Timing. Sub-movements end at the knots marked `stop` (where a person pauses: over the
///      hole, before the scoop). Each follows a minimum-jerk profile (Flash & Hogan 1985) over a
///      duration from Fitts' law in its Shannon form (MacKenzie 1992): T = a + b log2(1 + D / W),
///      D the path length [m] (a rotation counts kRotationLength metres per radian, a joint-space
///      reconfiguration kReconfigurationLength per radian of joint travel).
///   3. Variation. Seeded person-to-person variation: every via point and end point is jittered
///      by an isotropic Gaussian (SD via_jitter_m) and every duration scaled by 1 + N(0, SD
///      duration_jitter), both clipped at 3 SD.
///   4. Recording. The path is mapped onto the robot by warm-started IK (torso and 7 arm joints,
///      position and orientation, inside the joint limits, the null space leaning toward a working
///      posture for the target), sampled at rate_hz, with Gaussian encoder noise; the Cartesian
///      demo is the FK of the noisy joints, as the paper's pipeline does (Fig. 1). Knots are
///      reached to 0.1 mm; between them the wrist may give up to 0.5 rad and the hand may be held
///      off the path by up to 2 cm by a joint limit, as a person pushing an arm against its stop.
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
#include "furrow/sim/engine.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// Length charged per radian of tool rotation in path lengths and Fitts' D [m/rad]: a wrist
/// turn of 1 rad takes about as long as moving the hand 10 cm.
inline constexpr double kRotationLength = 0.1;

/// Length charged per radian of joint travel in a joint-space move [m/rad]: about the lever of
/// Tiago's forearm, so a reconfiguration takes as long as moving the hand that far.
inline constexpr double kReconfigurationLength = 0.3;

/// Between knots the hand may be held off the intended path by this much, by a joint limit or a
/// joint's speed, as a person pushing a robot arm against its stop would be; the recording is
/// what the arm did [m]. Knots themselves are reached to 0.1 mm.
inline constexpr double kDemoTransitTol = 0.02;

/// Takes of one demonstration at most: a person repeats a demonstration that failed, and a
/// target whose three takes all fail is a problem of the task, not bad luck (a take that is not
/// clean is rare: a few in several thousand on fine grids, a pour at the bed's edge).
inline constexpr int kMaxTakes = 3;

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

/// A sub-movement of a demonstration: a hand path, or a joint-space move (the unfold, a change of
/// grip, the fold), as the task describes it; consecutive ones of the same kind in a segment are
/// one move.
struct DemoMove {
  int last = 0;              ///< its last sample; it starts at the previous move's last (0 first)
  bool joint_space = false;  ///< a joint-space move
  int knot = -1;             ///< the segment's pose it ends at (index into via..., then the end); -1: home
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
  /// The sub-movements in order (the last ends at the last sample). Empty for a recording that
  /// does not say (imported joints): then each segment counts as one hand path.
  std::vector<DemoMove> moves;
  int key_sample = 0;  ///< sample at the task's key pose (errors are measured there)
  /// Plain transfers the arm could not follow by hand path within its joint limits, recorded as
  /// joint-space moves to their end instead (see Demonstrator).
  int joint_space_fallbacks = 0;
  /// Which take this is: 0, the first, unless a replay in the scene found an earlier one not
  /// clean and the person demonstrated again (Demonstrator::record).
  int take = 0;
  /// Time a person needs to record it [s]: the motion itself (DBT uses its own parameter).
  double duration() const { return joints.duration(); }
};

/// Records demonstrations of one task. Holds the chain and an IK solver: one per thread.
class Demonstrator {
 public:
  /// `chain` from base_footprint to gripper_grasping_frame of models/tiago/tiago.urdf. Records
  /// are not checked in a scene (kinematics only).
  Demonstrator(const TaskSpec& task, const kinematics::Chain& chain);
  /// The same, replaying every recording in `scene` (the task's MJCF, kept by reference: it must
  /// outlive the demonstrator) under the execution's own rules (judge.h): a recording that is not
  /// clean (a collision, a tracking failure, a missed goal) is never a demonstration. As a person
  /// whose demonstration visibly failed does, the demonstrator then demonstrates again: a new
  /// take, a fresh draw of its variation, up to kMaxTakes.
  Demonstrator(const TaskSpec& task, const kinematics::Chain& chain, const ModelPtr& scene);
  ~Demonstrator();

  /// Records the demonstration at target `target_id` for demonstrator seed `seed`: without a
  /// scene, or not `checked`, the first take; with one the first clean take. A take depends on
  /// its own replay only, so a recording checked is the same whichever others are. Throws
  /// furrow::Error if the target id is out of range, the path cannot be recorded, or (checked in
  /// a scene) no take is clean: the message names the task, target, segment and contact of the
  /// first.
  Demonstration record(int target_id, std::uint64_t seed, bool checked = true);

  /// Records at an arbitrary target position [m] (tests, session 3). `target_id` labels it.
  Demonstration record_at(const Eigen::Vector3d& target, int target_id, std::uint64_t seed, bool checked = true);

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
