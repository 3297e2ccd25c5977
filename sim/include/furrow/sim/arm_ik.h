#pragma once
/// \file arm_ik.h
/// The one rule that maps hand poses onto Tiago's arm: used by the simulated demonstrator as it
/// records and by the execution of every method's plan, so that a plan equal to a demonstrated
/// hand path is executed in the demonstrated configuration, whichever method made it.
///
///  - Working posture. A person keeps the arm in one working posture over a task's targets and
///    moves it continuously from one target to the next: no elbow flips between neighbours.
///    WorkingPostures chooses that posture once, at the grid's middle target (of the
///    configurations that hold the task's key pose there, the one farthest from every joint
///    limit, relative to its range, that can be carried over the whole grid), then propagates
///    it by warm start, neighbour by neighbour in breadth-first order from
///    the middle, never by more than kNeighbourJointStep on a joint. Any other position starts
///    from the nearest grid target's posture.
///  - Following a path (ArmIk::follow). Each sample warm-starts from the previous configuration,
///    the null space leaning toward the working posture of the episode's target, never restarts
///    elsewhere (a restart would jump to another branch) and stays within kPathSpeedShare of
///    every joint's velocity limit from the previous sample. Position and orientation first;
///    where the arm cannot hold the orientation exactly, the position comes first and the wrist
///    gives (orientation weighted by kWristWeight, up to kWristGive).
///  - Joint-space moves (ArmIk::nearest): of the configurations that hold a pose, the one
///    nearest to a given configuration (seeds: that configuration, then a fixed, seeded spread).
/// Same inputs give bit-identical outputs.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "furrow/kinematics/chain.h"
#include "furrow/kinematics/ik.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// Orientation weight of the second, position-first IK solve [m/rad]: a 0.1 rad wrist deviation
/// weighs like 0.5 mm of position.
inline constexpr double kWristWeight = 0.005;
/// The wrist may give this much orientation where the arm cannot hold it [rad].
inline constexpr double kWristGive = 0.5;
/// Along a path every joint stays under this share of its URDF velocity limit: each sample's IK
/// is bounded to a box of that speed around the previous sample (the slow lift column, 0.07 m/s,
/// then leaves the hand path to the arm). The servos keep the rest as margin.
inline constexpr double kPathSpeedShare = 0.8;

/// The IK rule of the file comment, for the grasp frame of `chain`. Not thread-safe.
class ArmIk {
 public:
  /// `dt`: the period of the paths it follows [s] (the speed bound per sample).
  ArmIk(const kinematics::Chain& chain, double dt);
  const kinematics::Chain& chain() const { return ik_.chain(); }
  /// The posture the null space leans toward.
  void set_posture(const Eigen::VectorXd& posture) { ik_.set_posture(posture); }
  const Eigen::VectorXd& posture() const { return ik_.posture(); }
  /// One sample of a path from `previous`: the pose exactly if the arm can hold it, else the
  /// position first with the wrist giving. `q` may alias `previous`.
  kinematics::IkStatus follow(const Eigen::Isometry3d& pose, const Eigen::VectorXd& previous, Eigen::VectorXd& q);
  /// Of the configurations that hold `pose` exactly, the one nearest to `from`; nothing when
  /// none is found.
  std::optional<Eigen::VectorXd> nearest(const Eigen::Isometry3d& pose, const Eigen::VectorXd& from);

 private:
  kinematics::IkSolver ik_;
  kinematics::IkOptions strict_, wrist_gives_;
  Eigen::VectorXd max_step_;  ///< per joint and sample [rad]/[m]
};

/// Neighbouring targets' working postures differ by at most this much on every joint [rad]/[m]:
/// a person carries the posture over, so a larger step is a branch switch.
inline constexpr double kNeighbourJointStep = 0.5;

/// The working posture over a task's target grid (see the file comment).
class WorkingPostures {
 public:
  WorkingPostures(const TaskSpec& task, const kinematics::Chain& chain);
  /// "" when every grid target has its posture; else why not, naming the task and the target.
  const std::string& error() const { return error_; }
  /// The posture at grid target `id` (where it could not be carried, the nearest target's, or
  /// home when there is none: the IK then says what it cannot reach).
  const Eigen::VectorXd& at(int id) const;
  /// The posture at any position: warm-started from the nearest grid target's.
  Eigen::VectorXd at(const Eigen::Vector3d& target) const;

 private:
  /// Fills the grid from the posture at the middle target: "" when every target is reached,
  /// else which one was not.
  std::string carry_over(const Eigen::VectorXd& middle);
  /// The configuration holding the working pose at `target` within kNeighbourJointStep of
  /// `from` on every joint, warm-started from it; nothing when there is none.
  std::optional<Eigen::VectorXd> propagate(const Eigen::Vector3d& target, const Eigen::VectorXd& from) const;
  const Eigen::VectorXd& nearest_found(const Eigen::Vector3d& target) const;

  TaskSpec task_;
  kinematics::Chain chain_;
  mutable kinematics::IkSolver ik_;
  mutable ArmIk arm_;
  std::vector<Eigen::VectorXd> grid_;
  std::string error_;
};

}  // namespace furrow::sim
