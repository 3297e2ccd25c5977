#pragma once
/// \file executor.h
/// Runs a joint-space plan on the MuJoCo Tiago in a task scene and says honestly what happened:
/// tracking, unintended contacts, instability, and whether the task's goal was met.
///
/// One model is shared read-only by every worker; each worker owns an Executor (its mjData and
/// the per-episode state of the held objects). Held objects (trowel, seed, watering can, fruit)
/// are carried by per-episode state, never by editing the shared mjModel.
///
/// What run() does (details and reasons in sim/src/executor.cc and sim/src/held_objects.h):
///  - Reset: the scene's 'home' keyframe every episode, then the per-episode placement (the
///    harvesting fruit at the target, held there by a virtual stem; the seed in its tray; the
///    hole / seed row is the target itself). The task object is the free object nearest to
///    the target (the only one, except on harvesting_plant.xml).
///  - Interpolation: the plan's q is interpolated to the 4 ms physics step by a cubic Hermite
///    spline whose knot velocities are central differences (Catmull-Rom; one-sided at the
///    ends); the feedforward acceleration is the linear interpolation of the knot accelerations
///    (central differences of the knot velocities: a 5-point stencil, 4x less encoder noise
///    than the spline's own second derivative).
///  - Speed limits (hold_to_speed_limits, which furrow's runs and the demonstrator's check set):
///    the plan's q as Tiago's controller passes it on, each sample's step held to the joint's
///    velocity limit, and the planned tool moved with it; a plan within the limits is unchanged.
///  - Control: ctrl = q_des(t) for the torso and arm servos, and on the robot dofs
///    qfrc_applied = qfrc_bias + (kv + damping) qd_des + M(q) qdd_des (gravity/Coriolis
///    compensation, the servo's and the joint's velocity lag, and the inertial load).
///    Fingers (servo targets): pre-shaped to the task object (kFingerClearance), closed on the
///    object at a grasp event (its half-width less kFingerSqueeze), opened again at release,
///    and back to their home width (0.02 m) in a last segment that ends at home (the tucked
///    arm puts the gripper beside the torso).
///  - Held objects: kinematic attachment to the grasp site from the grasp event to the release
///    event, only if the object's grasp point lies within kCaptureRadius of the finger pads.
///  - Stepping: step_checked() every step, through the model's ContactPass (collision.h: mj_step's
///    step, bit for bit, for less); any MuJoCo warning (or a MuJoCo error) stops the
///    episode with unstable = true. A non-finite plan value is unstable before any step.
///  - Contacts: judged by the contact rule of contacts.h (normal force for the robot, depth for
///    the held object; the task's intended contacts never count).
///  - After the plan's last sample the servos hold it for kSettleTime so that released objects
///    come to rest before the goal is evaluated.
///  - Goal: the task file names its goal type and parameters (TaskSpec::goal, goal_types.h);
///    sim/src/goals/<type>.cc finds its landmarks in the scene, watches every step (the trowel's
///    tip in the soil, the can pouring) and judges the end state (the trowel back in its rack,
///    the seed in the hole, the fruit in the crate).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "furrow/planner/trajectory.h"
#include "furrow/sim/contacts.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/sim/engine.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// A plan in joint space at a uniform rate, ready to execute.
struct JointPlan {
  Eigen::VectorXd t;                 ///< sample times (n) [s], uniform, t(0) = 0
  Eigen::MatrixXd q;                 ///< (n x 8) torso_lift_joint, arm_1..arm_7 [m, rad]
  Eigen::MatrixXd tool;              ///< (n x 3) planned gripper_grasping_frame position [m]
  std::vector<DemoEvent> events;     ///< grasp / release / detach, at sample indices
  std::vector<int> segment_end;      ///< last sample of each segment
  int key_sample = -1;               ///< the task's key pose (stop_at_failure runs past it)
};

/// Empty-handed, the fingers are pre-shaped to the task object: its grip half-width plus this
/// clearance per finger [m] (joint range 0 .. 0.045: a fruit, r 0.035, opens them fully; the
/// seed, r 0.008, to 0.018 so that the fingers clear the tray's rim).
inline constexpr double kFingerClearance = 0.01;
/// How far the closed fingers squeeze into the object's width [m] (finger kp 1000 N/m: 1 N).
inline constexpr double kFingerSqueeze = 0.001;
/// An object is grasped only if its grasp point lies within this distance of the finger pads'
/// axis (from 0.01 m behind to 0.10 m beyond the grasp frame along its x axis) [m].
inline constexpr double kCaptureRadius = 0.03;
/// Time the last plan sample is held after the plan's end [s].
inline constexpr double kSettleTime = 0.5;

/// A demonstration's joint recording as a plan (q from `joints`, tool positions from `tool`,
/// events and segment ends as recorded). \throws furrow::Error if a chain joint column is
/// missing or the two trajectories differ in length.
JointPlan plan_from_demonstration(const Demonstration& demo);

/// The whole simulation state that rendering needs at one instant: mjData's qpos (the robot
/// and every free object) and the fingers' and held objects' state follow from it.
struct StateFrame {
  double t = 0.0;             ///< simulation time [s]
  std::vector<double> qpos;   ///< (nq)
};

/// What an execution did.
struct ExecutionResult {
  bool unstable = false;          ///< MuJoCo raised a warning (or NaN): the run stopped there
  std::string unstable_message;   ///< e.g. "mjWARN_BADQACC at t = 3.2 s"
  double max_tracking_error = 0;  ///< max |grasp site - planned tool position (as held)| over the run [m]
  std::string speed_limited;      ///< "" or the first joint hold_to_speed_limits held back, when, how long
  Eigen::VectorXd peak_joint_speed;  ///< (8) largest |qd| of torso and arm_1..7 over the run [m/s, rad/s]
  std::vector<ContactEvent> contacts;    ///< every judged contact pair (contacts.h), first touch first
  std::vector<ContactEvent> collisions;  ///< those that broke the contact rule, earliest first
  bool goal_met = false;          ///< the task's goal (see goal_detail)
  bool detached = false;          ///< harvesting: the task's fruit came off its stem
  Eigen::Vector3d object_final = Eigen::Vector3d::Zero();  ///< task object's final position [m]
  std::string goal_detail;        ///< what was measured, e.g. "seed 0.004 m from the hole" (sim/src/goals/)
  Trajectory executed_tool;       ///< t,x,y,z,qw,qx,qy,qz of the grasp site at the plan's rate
  std::vector<StateFrame> frames; ///< every 1/fps of simulated time (Executor::record_frames)
  double stopped_at = -1.0;       ///< the time stop_at_failure stopped the run [s]; -1: it did not
  int n_steps = 0;                ///< physics steps (mj_step's, collision.h)
  double physics_ms = 0.0;        ///< wall time inside the physics steps [ms]
  double total_ms = 0.0;          ///< wall time of run() [ms]
};

/// Executes plans of one task. Not thread-safe: one per worker.
class Executor {
 public:
  /// `model` is the task's scene (task.scene), loaded once and shared.
  Executor(const TaskSpec& task, const ModelPtr& model);
  ~Executor();

  /// Runs `plan` for the episode at `target` [m] (which places the task's objects: the hole,
  /// the seed row, the fruit). Deterministic: the same plan and target give the same bytes.
  ExecutionResult run(const JointPlan& plan, const Eigen::Vector3d& target);

  /// Stop a run at its first unintended contact, or when the grasp site leaves the plan by more
  /// than `tracking_tolerance` [m], once the plan's key sample has been executed (its pose is
  /// measured): the episode has failed, and simulating the rest would only cost time (goal_met
  /// is then false, collisions hold the first one). 0 (the default): run every plan to its end.
  /// \throws furrow::Error if the tolerance is negative.
  void stop_at_failure(double tracking_tolerance);

  /// Pass the plan to the servos as Tiago's controller does (ros_control's position saturation):
  /// a joint's target moves by at most its velocity limit (`limits`, the URDF's, torso then
  /// arm_1..7 [m/s, rad/s]) per plan sample, and catches up with the plan when it slows. A plan
  /// a little too fast then lags a little; one far too fast leaves its path, and fails by a
  /// collision or its goal. Tracking is measured against the plan as held, the servos' command
  /// (each held sample's tool moved by as much as the hold moved the grasp site). A plan within
  /// the limits is executed exactly as before. Off by default.
  /// \throws furrow::Error unless there are 8 finite limits > 0.
  void hold_to_speed_limits(const Eigen::VectorXd& limits);

  /// Record a StateFrame every 1/fps of simulated time from t = 0 (and the last state) in
  /// ExecutionResult::frames; 0 (the default) records none. \throws furrow::Error if fps < 0.
  void record_frames(double fps);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace furrow::sim
