// The MuJoCo executor: runs a joint plan on the Tiago in a task scene (see executor.h for the
// contract, held_objects.h for the attachment and stem models, goals/ for the tasks' goals).
#include <furrow/sim/executor.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <furrow/sim/step.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

#include "goals/goal.h"
#include "held_objects.h"
#include "furrow/planner/format.h"

namespace furrow::sim {
namespace {

using Clock = std::chrono::steady_clock;
using detail::FreeObject;

/// Torso and arm joints in a plan (the chain's joints, furrow's qpos order).
constexpr int kPlanJoints = 8;
/// Finger joints (right, left) in RobotIndex order.
constexpr int kFingerRight = 8;
constexpr int kFingerLeft = 9;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

/// Cubic Hermite interpolation of the plan with Catmull-Rom knot velocities, and linearly
/// interpolated knot accelerations for the feedforward (see executor.h).
class PlanInterpolator {
 public:
  explicit PlanInterpolator(const JointPlan& plan) : q_(plan.q), n_(int(plan.q.rows())) {
    dt_ = n_ > 1 ? (plan.t(n_ - 1) - plan.t(0)) / double(n_ - 1) : 1.0;
    v_.resize(n_, kPlanJoints);
    a_.resize(n_, kPlanJoints);
    // knot velocities: central differences, one-sided at the ends
    for (int i = 0; i < n_; ++i) {
      const int lo = std::max(0, i - 1), hi = std::min(n_ - 1, i + 1);
      v_.row(i) = hi > lo ? ((q_.row(hi) - q_.row(lo)) / ((hi - lo) * dt_)).eval()
                          : Eigen::RowVectorXd::Zero(kPlanJoints).eval();
    }
    // knot accelerations: central differences of the knot velocities
    for (int i = 0; i < n_; ++i) {
      const int lo = std::max(0, i - 1), hi = std::min(n_ - 1, i + 1);
      a_.row(i) = hi > lo ? ((v_.row(hi) - v_.row(lo)) / ((hi - lo) * dt_)).eval()
                          : Eigen::RowVectorXd::Zero(kPlanJoints).eval();
    }
  }

  double duration() const { return (n_ - 1) * dt_; }

  /// q, qd, qdd at time t [s]; after the end: the last sample at rest.
  void eval(double t, double* q, double* qd, double* qdd) const {
    if (n_ < 2 || t >= duration()) {
      for (int j = 0; j < kPlanJoints; ++j) {
        q[j] = q_(n_ - 1, j);
        qd[j] = 0.0;
        qdd[j] = 0.0;
      }
      return;
    }
    const double u = std::max(0.0, t) / dt_;
    const int i = std::min(n_ - 2, int(std::floor(u)));
    const double s = u - i;
    // Hermite basis and its derivative (per unit s)
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
    const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
    for (int j = 0; j < kPlanJoints; ++j) {
      const double p0 = q_(i, j), p1 = q_(i + 1, j);
      const double m0 = v_(i, j) * dt_, m1 = v_(i + 1, j) * dt_;
      q[j] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
      qd[j] = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / dt_;
      qdd[j] = (1.0 - s) * a_(i, j) + s * a_(i + 1, j);
    }
  }

 private:
  Eigen::MatrixXd q_, v_, a_;
  int n_;
  double dt_ = 1.0;
};

/// Distance from `p` to the segment a-b [m].
double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

JointPlan plan_from_demonstration(const Demonstration& demo) {
  JointPlan plan;
  const Trajectory& jt = demo.joints;
  const int n = jt.n_samples();
  if (demo.tool.n_samples() != n) {
    throw furrow::Error("demonstration of " + demo.task + " target " +
                        std::to_string(demo.target_id) + ": joints have " + std::to_string(n) +
                        " samples, tool has " + std::to_string(demo.tool.n_samples()));
  }
  plan.t = jt.t;
  plan.q.resize(n, kPlanJoints);
  for (int k = 0; k < kPlanJoints; ++k) {
    const std::string name = kRobotJointNames[std::size_t(k)];
    const auto it = std::find(jt.names.begin(), jt.names.end(), name);
    if (it == jt.names.end()) {
      throw furrow::Error("demonstration of " + demo.task + ": no joint column '" + name + "'");
    }
    plan.q.col(k) = jt.values.col(int(it - jt.names.begin()));
  }
  plan.tool.resize(n, 3);
  for (int k = 0; k < 3; ++k) {
    const std::string name(1, "xyz"[k]);
    const auto it = std::find(demo.tool.names.begin(), demo.tool.names.end(), name);
    if (it == demo.tool.names.end()) {
      throw furrow::Error("demonstration of " + demo.task + ": no tool column '" + name + "'");
    }
    plan.tool.col(k) = demo.tool.values.col(int(it - demo.tool.names.begin()));
  }
  plan.events = demo.events;
  plan.segment_end = demo.segment_end;
  plan.key_sample = demo.key_sample;
  return plan;
}

struct Executor::Impl {
  TaskSpec task;
  const ModelPtr* model = nullptr;
  const mjModel* m = nullptr;
  ContactPass contact_pass;  ///< mj_step's contacts for less (collision.h)
  DataPtr data;
  RobotIndex robot;
  std::array<double, kRobotJoints> servo_lead{};     ///< kv / kp of each servo [s]
  std::array<double, kRobotJoints> joint_damping{};  ///< joint damping [N m s/rad, N s/m]
  std::vector<FreeObject> objects;
  ContactRule contact_rule;
  std::unique_ptr<Goal> goal;  ///< the task's goal (sim/src/goals/)
  std::vector<mjtNum> acc_full, force_full;  ///< nv scratch for mj_mulM
  Eigen::VectorXd speed_limits;  ///< (8) per plan joint [m/s, rad/s]; empty: the servos take the plan as it is
  double frame_fps = 0.0;  ///< 0: no frames
  double stop_tracking_tol = 0.0;  ///< > 0: stop at the first collision or this tracking error

  Impl(const TaskSpec& t, const ModelPtr& mp)
      : task(t),
        model(&mp),
        m(mp.get()),
        contact_pass(m),
        objects(detail::find_free_objects(m)),
        contact_rule(make_contact_rule(mp)),
        goal(make_goal(task, m, objects)) {
    install_mujoco_handlers();
    data = make_data(mp);
    robot = make_robot_index(mp);
    for (int k = 0; k < kRobotJoints; ++k) {
      const auto ku = std::size_t(k);
      const int a = robot.actuator_id[ku];
      // force = kp (ctrl - q) - kv qd (biasprm = 0, -kp, -kv)
      servo_lead[ku] = m->actuator_biasprm[mjNBIAS * a + 2] / m->actuator_biasprm[mjNBIAS * a + 1];
      joint_damping[ku] = m->dof_damping[robot.joint_dof_adr[ku]];
    }
    acc_full.assign(std::size_t(m->nv), 0.0);
    force_full.assign(std::size_t(m->nv), 0.0);
  }

  /// The contact rule of this scene, with the task's intended contacts.
  ContactRule make_contact_rule(const ModelPtr& mp) const {
    std::vector<int> object_of_body(std::size_t(m->nbody), -1);
    for (std::size_t o = 0; o < objects.size(); ++o) object_of_body[std::size_t(objects[o].body)] = int(o);
    ContactRule rule(m, body_id(mp, "base_link"),
                     {body_id(mp, "gripper_link"), body_id(mp, "gripper_right_finger_link"),
                      body_id(mp, "gripper_left_finger_link")},
                     object_of_body);
    for (const IntendedContact& c : task.intended_contacts) {
      const auto o = std::find_if(objects.begin(), objects.end(), [&](const FreeObject& f) { return f.name == c.object; });
      const int g = mj_name2id(m, mjOBJ_GEOM, c.geom.c_str());
      // a scene without the object or the geom has no such contact to allow
      if (o != objects.end() && g >= 0) rule.allow(int(o - objects.begin()), g);
    }
    return rule;
  }

  /// One run's state, from its reset to its result.
  struct Episode {
    Episode(const JointPlan& p, const Eigen::Vector3d& t, ExecutionResult r)
        : plan(p), target(t), interp(p), n(int(p.t.size())), result(std::move(r)) {}
    const JointPlan& plan;
    const Eigen::Vector3d target;
    const PlanInterpolator interp;
    const int n;  ///< plan samples
    ExecutionResult result;
    std::vector<detail::Stem> stems;
    std::vector<bool> on_stem;
    int task_object = -1;  ///< the free object nearest to the target at the start
    double finger_preshape = 0.0;  ///< finger target while empty-handed
    double homing_from = 0.0;      ///< from then on, empty fingers go to their home width [s]
    bool hand_closed = false;      ///< from a grasp event to the next release
    double finger_grip = 0.0;      ///< finger target while closed
    int held = -1;  ///< the object in the hand, -1: none
    detail::Attachment attachment;
    std::vector<bool> detached;        ///< per object: came off its stem
    std::vector<double> detach_time;   ///< per object: when [s], -1: never
    std::vector<std::string> event_log;  ///< grasps, releases and detachments, for goal_detail
    std::vector<DemoEvent> events;  ///< the plan's, by sample
    std::size_t next_event = 0;
    int next_sample = 0;  ///< the next executed-tool sample to record
    double next_frame_t = 0.0;

    /// The next plan event is due at time t [s].
    bool event_due(double t) const {
      return next_event < events.size() && t >= plan.t(events[next_event].sample) - 1e-9;
    }
    /// The next executed-tool sample is due at time t [s].
    bool sample_due(double t) const { return next_sample < n && t >= plan.t(next_sample) - 1e-9; }

    /// The plan segment at time t [s]; -1 after the plan's end.
    int segment_at(double t) const {
      if (!(t <= interp.duration())) return -1;
      const int segments = int(plan.segment_end.size());
      const int sample = std::min(n - 1, int(std::floor(t / interp.duration() * (n - 1) + 1e-9)));
      for (int s = 0; s < segments; ++s)
        if (sample <= plan.segment_end[std::size_t(s)]) return s;
      return segments - 1;
    }
  };

  ExecutionResult run(const JointPlan& plan, const Eigen::Vector3d& target);
  void reset(Episode& e);
  void place_objects(Episode& e);
  void handle_events(Episode& e, double t);
  void grasp(Episode& e, double t);
  void set_fingers(const Episode& e, double t);
  void set_servo_targets(const Episode& e, double t);
  void apply_stems(const Episode& e);
  bool step(Episode& e, double t);
  void update_poses(const Episode& e);
  void carry_held_object(Episode& e);
  void move_tool_with_hold(const JointPlan& plan, JointPlan& held);
  void record_samples(Episode& e, double t_now);
  void record_frame(Episode& e, bool last);
  bool has_failed(const Episode& e) const;
  void judge(Episode& e) const;
  void finish(Episode& e);
};

Executor::Executor(const TaskSpec& task, const ModelPtr& model)
    : impl_(std::make_unique<Impl>(task, model)) {}
Executor::~Executor() = default;

ExecutionResult Executor::run(const JointPlan& plan, const Eigen::Vector3d& target) {
  return impl_->run(plan, target);
}

void Executor::stop_at_failure(double tracking_tolerance) {
  if (!(tracking_tolerance >= 0.0)) {
    throw furrow::Error("stop_at_failure: expected a tolerance >= 0, got " + format_fixed(tracking_tolerance, 3));
  }
  impl_->stop_tracking_tol = tracking_tolerance;
}

void Executor::hold_to_speed_limits(const Eigen::VectorXd& limits) {
  if (limits.size() != kPlanJoints || !(limits.array() > 0.0).all() || !limits.allFinite()) {
    throw furrow::Error("hold_to_speed_limits: expected 8 finite limits > 0 (torso, arm_1..7)");
  }
  impl_->speed_limits = limits;
}

void Executor::record_frames(double fps) {
  if (!(fps >= 0.0)) throw furrow::Error("record_frames: expected fps >= 0, got " + format_fixed(fps, 3));
  impl_->frame_fps = fps;
}

namespace {

/// Validates the plan's shapes (furrow::Error) and finds a non-finite value ("" if none).
std::string check_plan(const JointPlan& plan, const std::string& task) {
  const int n = int(plan.t.size());
  const std::string where = "joint plan of " + task + ": ";
  if (n < 2) throw furrow::Error(where + "expected at least 2 samples, got " + std::to_string(n));
  if (plan.q.rows() != n || plan.q.cols() != kPlanJoints) {
    throw furrow::Error(where + "expected q of " + std::to_string(n) + " x 8, got " +
                        std::to_string(plan.q.rows()) + " x " + std::to_string(plan.q.cols()));
  }
  if (plan.tool.rows() != n || plan.tool.cols() != 3) {
    throw furrow::Error(where + "expected tool of " + std::to_string(n) + " x 3, got " +
                        std::to_string(plan.tool.rows()) + " x " +
                        std::to_string(plan.tool.cols()));
  }
  for (const DemoEvent& e : plan.events) {
    if (e.sample < 0 || e.sample >= n) {
      throw furrow::Error(where + "event '" + e.name + "' at sample " + std::to_string(e.sample) +
                          " outside 0 .. " + std::to_string(n - 1));
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(plan.t(i))) return "non-finite plan time at sample " + std::to_string(i);
    for (int j = 0; j < kPlanJoints; ++j) {
      if (!std::isfinite(plan.q(i, j))) {
        return "non-finite plan value q(" + std::to_string(i) + ", " +
               kRobotJointNames[std::size_t(j)] + ") at t = " + format_fixed(plan.t(i), 3) + " s";
      }
    }
  }
  const double dt = (plan.t(n - 1) - plan.t(0)) / (n - 1);
  if (!(dt > 0.0) || std::abs(plan.t(0)) > 1e-9) {
    throw furrow::Error(where + "expected uniform times from 0, got t(0) = " + format_fixed(plan.t(0), 3) +
                        ", dt = " + format_fixed(dt, 6));
  }
  return "";
}

/// The plan as the robot's controller passes it to the servos (see hold_to_speed_limits): a
/// sample's step beyond a joint's velocity limit is cut to the limit, and the target catches up
/// when the plan slows. Says which joint was held first, when and for how long ("" if none).
std::string hold_to_limits(JointPlan& held, const Eigen::VectorXd& limits) {
  const double dt = held.t(1) - held.t(0);
  int first = -1, joint = -1, samples = 0;
  for (Eigen::Index k = 1; k < held.q.rows(); ++k) {
    for (int j = 0; j < kPlanJoints; ++j) {
      const double step = held.q(k, j) - held.q(k - 1, j), bound = limits(j) * dt;
      if (std::abs(step) <= bound) continue;  // the plan's own sample, untouched
      held.q(k, j) = held.q(k - 1, j) + std::copysign(bound, step);
      if (first < 0) {
        first = int(k);
        joint = j;
      }
      if (j == joint) ++samples;
    }
  }
  if (first < 0) return "";
  return "the controller held " + std::string(kRobotJointNames[std::size_t(joint)]) + " to its velocity limit " +
         format_sig(limits(joint), 4) + " for " + format_sig(samples * dt, 3) + " s in all, first at t = " +
         format_sig(held.t(first), 4) + " s";
}

}  // namespace

namespace {

/// What a run reports before it executes anything.
ExecutionResult empty_result() {
  ExecutionResult result;
  result.peak_joint_speed = Eigen::VectorXd::Zero(kPlanJoints);
  result.executed_tool.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  return result;
}

}  // namespace

ExecutionResult Executor::Impl::run(const JointPlan& plan, const Eigen::Vector3d& target) {
  const auto t_start = Clock::now();
  ExecutionResult result = empty_result();
  // validate, and refuse a non-finite plan before any step
  const std::string bad = check_plan(plan, task.name);
  if (!bad.empty()) {
    result.unstable = true;
    result.unstable_message = bad;
    result.goal_detail = "not run: " + bad;
    result.total_ms = elapsed_ms(t_start);
    return result;
  }
  JointPlan held = plan;
  if (speed_limits.size()) result.speed_limited = hold_to_limits(held, speed_limits);
  if (!result.speed_limited.empty()) move_tool_with_hold(plan, held);
  Episode e(held, target, std::move(result));
  reset(e);
  const double t_end = e.interp.duration() + kSettleTime;
  const int n_total = int(std::ceil(t_end / m->opt.timestep - 1e-9));
  for (int k = 0; k < n_total; ++k) {
    const double t = data->time;
    handle_events(e, t);
    set_fingers(e, t);
    set_servo_targets(e, t);
    apply_stems(e);
    if (!step(e, t)) break;
    update_poses(e);
    carry_held_object(e);
    record_samples(e, data->time);
    record_frame(e, false);
    // the contact rule (the contact list and its forces are of the step's start state)
    contact_rule.observe(m, data.get(), t, e.held);
    goal->observe(data.get(), e.segment_at(data->time));
    if (has_failed(e)) {
      e.result.stopped_at = data->time;
      break;
    }
  }
  finish(e);
  e.result.total_ms = elapsed_ms(t_start);
  return std::move(e.result);
}

/// The scene's home, the per-episode placement, and the episode's state before its first step.
void Executor::Impl::reset(Episode& e) {
  place_objects(e);
  // the task object: the free object nearest to the target at the start
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const double dist = (detail::object_position(data.get(), objects[o]) - e.target).norm();
    if (dist < best) {
      best = dist;
      e.task_object = int(o);
    }
  }
  // fingers: pre-shaped to the task object while empty-handed, home width when homing
  const double finger_limit = m->jnt_range[2 * robot.joint_id[kFingerRight] + 1];
  e.finger_preshape =
      e.task_object >= 0
          ? std::min(finger_limit, objects[std::size_t(e.task_object)].grip_half_width + kFingerClearance)
          : kRobotHome[kFingerRight];
  const std::vector<int>& ends = e.plan.segment_end;
  const bool last_segment_homes = !task.segments.empty() &&
                                  task.segments.back().end.frame == PoseSpec::Frame::kHome &&
                                  int(task.segments.size()) == int(ends.size());
  e.homing_from = last_segment_homes && ends.size() >= 2 ? e.plan.t(ends[ends.size() - 2])
                                                         : std::numeric_limits<double>::infinity();
  e.detached.assign(objects.size(), false);
  e.detach_time.assign(objects.size(), -1.0);
  e.events = e.plan.events;
  std::stable_sort(e.events.begin(), e.events.end(),
                   [](const DemoEvent& a, const DemoEvent& b) { return a.sample < b.sample; });
  contact_rule.reset();
  goal->reset({e.target, e.task_object, int(ends.size())});
  // executed tool at the plan's rate: sample 0 is the start state
  e.result.executed_tool.t = e.plan.t;
  e.result.executed_tool.values.setZero(e.n, 7);
  record_samples(e, 0.0);
  record_frame(e, false);
}

/// The 'home' keyframe, then the fruits on their stems (the single fruit of harvesting.xml hangs
/// at the episode's target).
void Executor::Impl::place_objects(Episode& e) {
  mjData* d = data.get();
  reset_to_keyframe(*model, d, "home");
  e.stems.assign(objects.size(), {});
  e.on_stem.assign(objects.size(), false);
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const FreeObject& obj = objects[o];
    if (!obj.on_stem) continue;
    if (obj.anchor_site >= 0) {
      e.stems[o].anchor = Eigen::Vector3d(d->site_xpos + 3 * obj.anchor_site);
    } else {
      for (int i = 0; i < 3; ++i) d->qpos[obj.qpos_adr + i] = e.target(i);
      e.stems[o].anchor = e.target;
    }
    e.stems[o].rest = detail::object_orientation(d, obj);
    e.on_stem[o] = true;
  }
  mj_forward(m, d);
}

/// The plan's events whose sample time has come.
void Executor::Impl::handle_events(Episode& e, double t) {
  while (e.event_due(t)) {
    const DemoEvent& ev = e.events[e.next_event++];
    if (ev.name == "grasp" && !e.hand_closed) {
      grasp(e, t);
    } else if (ev.name == "release") {
      if (e.held >= 0) e.event_log.push_back("released " + objects[std::size_t(e.held)].name + " at t " + format_fixed(t, 2));
      e.held = -1;
      e.hand_closed = false;
    }
    // "detach" is the demonstrator's marker only: the stem decides by distance
  }
}

/// Closes the hand on the object nearest to the finger pads' axis, if it lies between the pads.
void Executor::Impl::grasp(Episode& e, double t) {
  const mjData* d = data.get();
  const Eigen::Vector3d p_site = detail::site_position(d, robot.grasp_site);
  const Eigen::Quaterniond q_site = detail::site_orientation(d, robot.grasp_site);
  e.hand_closed = true;
  const Eigen::Vector3d axis = q_site * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a = p_site - 0.01 * axis, b = p_site + 0.10 * axis;
  int nearest = -1;
  double nearest_dist = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const double dist = distance_to_segment(detail::grasp_point(d, objects[o]), a, b);
    if (dist < nearest_dist) {
      nearest_dist = dist;
      nearest = int(o);
    }
  }
  e.finger_grip = 0.0;  // closed on nothing
  if (nearest >= 0 && nearest_dist <= kCaptureRadius) {
    e.held = nearest;
    const FreeObject& obj = objects[std::size_t(nearest)];
    e.attachment.attach(d, obj, p_site, q_site);
    e.finger_grip = std::max(0.0, obj.grip_half_width - kFingerSqueeze);
    e.event_log.push_back("grasped " + obj.name + " at t " + format_fixed(t, 2));
  } else {
    e.event_log.push_back("grasp at t " + format_fixed(t, 2) + " closed on nothing (nearest object " +
                          (nearest >= 0 ? format_fixed(nearest_dist, 3) + " m" : std::string("none")) + " from the pads)");
  }
}

/// Finger targets: the grip while closed, else pre-shaped (home width once homing).
void Executor::Impl::set_fingers(const Episode& e, double t) {
  double finger = e.finger_preshape;
  if (e.hand_closed) {
    finger = e.finger_grip;
  } else if (t > e.homing_from) {
    finger = kRobotHome[kFingerRight];
  }
  data->ctrl[robot.actuator_id[kFingerRight]] = finger;
  data->ctrl[robot.actuator_id[kFingerLeft]] = finger;
}

/// Servo targets at time t, and the feedforward (see executor.h).
void Executor::Impl::set_servo_targets(const Episode& e, double t) {
  mjData* d = data.get();
  double q_des[kPlanJoints], qd_des[kPlanJoints], qdd_des[kPlanJoints];
  e.interp.eval(t, q_des, qd_des, qdd_des);
  std::fill(acc_full.begin(), acc_full.end(), 0.0);
  for (int j = 0; j < kPlanJoints; ++j) {
    d->ctrl[robot.actuator_id[std::size_t(j)]] = q_des[j] + servo_lead[std::size_t(j)] * qd_des[j];
    acc_full[std::size_t(robot.joint_dof_adr[std::size_t(j)])] = qdd_des[j];
  }
  mj_mulM(m, d, force_full.data(), acc_full.data());
  apply_gravity_compensation(robot, d);
  for (int j = 0; j < kPlanJoints; ++j) {
    const auto ju = std::size_t(j);
    const int dof = robot.joint_dof_adr[ju];
    d->qfrc_applied[dof] += joint_damping[ju] * qd_des[j] + force_full[std::size_t(dof)];
  }
}

/// Stems hold the fruits that are neither held nor detached.
void Executor::Impl::apply_stems(const Episode& e) {
  mjData* d = data.get();
  for (std::size_t o = 0; o < objects.size(); ++o) {
    if (!e.on_stem[o]) continue;
    mjtNum* xfrc = d->xfrc_applied + 6 * objects[o].body;
    if (int(o) == e.held || e.detached[o]) {
      std::fill(xfrc, xfrc + 6, 0.0);
    } else {
      e.stems[o].apply(m, d, objects[o]);
    }
  }
}

/// One checked physics step from time t; false: the run is unstable and stops.
bool Executor::Impl::step(Episode& e, double t) {
  ExecutionResult& result = e.result;
  const auto t_step = Clock::now();
  StepResult s;
  try {
    s = step_checked(m, data.get(), 1, &contact_pass);
  } catch (const MujocoError& err) {
    // MuJoCo's state is undefined after mju_error: stop, and start over from a fresh mjData
    result.physics_ms += elapsed_ms(t_step);
    result.unstable = true;
    result.unstable_message = std::string(err.what()) + " at t = " + format_fixed(t, 3) + " s";
    data = make_data(*model);
    return false;
  }
  result.physics_ms += elapsed_ms(t_step);
  result.n_steps += s.n_steps;
  for (int j = 0; j < kPlanJoints; ++j) {
    const double v = std::abs(data->qvel[robot.joint_dof_adr[std::size_t(j)]]);
    result.peak_joint_speed(j) = std::max(result.peak_joint_speed(j), v);
  }
  if (!s.ok()) {
    result.unstable = true;
    result.unstable_message = s.message;
    return false;
  }
  return true;
}

/// After a step, the poses (site_xpos, xpos, ...) at the new state where the carry, a plan sample
/// or the next event reads them: on about 2 of the 5 steps per 100 Hz sample while the hand is
/// empty. The other steps only normalise qpos's quaternions in place, as mj_kinematics does first
/// (MuJoCo 2.2): the state then moves by the same ulp as it always did, and outcomes stay exact.
/// The goals and stems read qpos, never the poses.
void Executor::Impl::update_poses(const Episode& e) {
  if (e.held >= 0 || e.sample_due(data->time) || e.event_due(data->time)) {
    mj_kinematics(m, data.get());
  } else {
    mj_normalizeQuat(m, data->qpos);
  }
}

/// The held object follows the grasp site (and a fruit pulled far enough comes off its stem).
void Executor::Impl::carry_held_object(Episode& e) {
  if (e.held < 0) return;
  mjData* d = data.get();
  const auto hu = std::size_t(e.held);
  const Eigen::Vector3d p_site = detail::site_position(d, robot.grasp_site);
  const Eigen::Quaterniond q_site = detail::site_orientation(d, robot.grasp_site);
  e.attachment.carry(d, objects[hu], p_site, q_site, m->opt.timestep);
  if (e.on_stem[hu] && !e.detached[hu] &&
      (detail::object_position(d, objects[hu]) - e.stems[hu].anchor).norm() > detail::kDetachDistance) {
    e.detached[hu] = true;
    e.detach_time[hu] = d->time;
    e.event_log.push_back("detached " + objects[hu].name + " at t " + format_fixed(d->time, 2));
  }
}

/// The servos follow the held plan, so that is what tracking measures: each held sample's planned
/// tool position moves by as much as the hold moved the grasp site (forward kinematics on `data`,
/// which reset() then resets to the keyframe). The other samples keep the plan's own.
void Executor::Impl::move_tool_with_hold(const JointPlan& plan, JointPlan& held) {
  mjData* d = data.get();
  const auto site_at = [&](const JointPlan& p, Eigen::Index k) {
    for (int j = 0; j < kPlanJoints; ++j) d->qpos[robot.joint_qpos_adr[std::size_t(j)]] = p.q(k, j);
    mj_kinematics(m, d);
    return detail::site_position(d, robot.grasp_site);
  };
  for (Eigen::Index k = 0; k < held.q.rows(); ++k) {
    if (held.q.row(k) == plan.q.row(k)) continue;
    held.tool.row(k) += (site_at(held, k) - site_at(plan, k)).transpose();
  }
}

/// The executed tool at every plan sample up to t_now, and the tracking error there.
void Executor::Impl::record_samples(Episode& e, double t_now) {
  const mjData* d = data.get();
  while (e.sample_due(t_now)) {
    const Eigen::Vector3d p = detail::site_position(d, robot.grasp_site);
    const Eigen::Quaterniond q = detail::site_orientation(d, robot.grasp_site);
    e.result.executed_tool.values.row(e.next_sample) << p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z();
    const Eigen::Vector3d planned = e.plan.tool.row(e.next_sample).transpose();
    e.result.max_tracking_error = std::max(e.result.max_tracking_error, (p - planned).norm());
    ++e.next_sample;
  }
}

/// A state frame every 1/frame_fps of simulated time (and the `last` one).
void Executor::Impl::record_frame(Episode& e, bool last) {
  const mjData* d = data.get();
  if (frame_fps <= 0.0 || (!last && d->time < e.next_frame_t - 1e-9)) return;
  e.result.frames.push_back({d->time, std::vector<double>(d->qpos, d->qpos + m->nq)});
  e.next_frame_t += 1.0 / frame_fps;
}

/// The episode has failed past its key sample: nothing after this changes that.
bool Executor::Impl::has_failed(const Episode& e) const {
  return stop_tracking_tol > 0.0 && e.next_sample > e.plan.key_sample &&
         (contact_rule.collided() || e.result.max_tracking_error > stop_tracking_tol);
}

/// goal_met, and goal_detail: why the run stopped early, or the goal's verdict; then the events.
void Executor::Impl::judge(Episode& e) const {
  ExecutionResult& result = e.result;
  std::string detail;
  if (result.unstable) {
    detail = "unstable: " + result.unstable_message;
  } else if (result.stopped_at >= 0.0) {
    detail = "stopped at t = " + format_fixed(result.stopped_at, 3) + " s: " +
             (contact_rule.collided() ? "a collision" : "tracking error " + format_fixed(result.max_tracking_error, 3) + " m");
  } else {
    const GoalVerdict verdict = goal->judge({data.get(), e.held, e.detached, e.detach_time});
    result.goal_met = verdict.met;
    detail = verdict.detail;
  }
  if (!e.event_log.empty()) {
    detail += " [";
    for (std::size_t i = 0; i < e.event_log.size(); ++i) detail += (i ? "; " : "") + e.event_log[i];
    detail += "]";
  }
  result.goal_detail = detail;
}

/// The result: the goal, the last frame, the task object's end, the contacts.
void Executor::Impl::finish(Episode& e) {
  ExecutionResult& result = e.result;
  const mjData* d = data.get();
  judge(e);
  if (frame_fps > 0.0 && (result.frames.empty() || result.frames.back().t < d->time)) record_frame(e, true);
  if (e.task_object >= 0) {
    result.detached = e.detached[std::size_t(e.task_object)];
    result.object_final = detail::object_position(d, objects[std::size_t(e.task_object)]);
  }
  result.contacts = contact_rule.contacts();
  result.collisions = contact_rule.collisions();
  // an unstable run keeps only the samples it reached
  if (e.next_sample < e.n) {
    result.executed_tool.t.conservativeResize(e.next_sample);
    result.executed_tool.values.conservativeResize(e.next_sample, 7);
  }
}

}  // namespace furrow::sim
