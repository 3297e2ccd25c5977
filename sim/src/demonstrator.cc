#include "furrow/sim/demonstrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <map>

#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/planner/quaternion.h"
#include "furrow/planner/random.h"
#include "furrow/sim/arm_ik.h"
#include "furrow/sim/executor.h"
#include "furrow/sim/judge.h"

namespace furrow::sim {
namespace {

/// Tiago's arm_1 shoulder in base_footprint, horizontal part [m] (tiago.md Sec. 1).
const Eigen::Vector2d kShoulderXY(0.09305, 0.014);
/// Dense samples per spline interval when measuring a path's length.
constexpr int kArcSamples = 64;
/// IK success bounds for a recorded knot: a person's hand is not placed more precisely.
constexpr double kIkPositionTol = 1e-4;     // [m]
constexpr double kIkOrientationTol = 1e-3;  // [rad]
/// A hand path the arm cannot follow within its joint speeds (kPathSpeedShare) at the pace of
/// Fitts' law is made more slowly: up to this many times, each time half as fast.
constexpr int kSlowerAttempts = 3;
/// Samples the hand may take after a path's end to settle onto its knot (0.3 s at 100 Hz).
constexpr int kSettleSamples = 30;

/// The demonstrator's generator: uniform draws in (0, 1), so Box-Muller never takes log(0).
class Rng : public SplitMix64 {
 public:
  using SplitMix64::SplitMix64;
  double uniform() { return uniform_open(); }
};

/// Seed of one demonstration: the demonstrator seed, the task and the target, mixed; a take
/// after the first draws the mix's next number.
std::uint64_t demo_seed(std::uint64_t seed, const std::string& task, int target_id, int take) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the task name
  for (const char c : task) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  Rng mix(seed ^ (h * 0x9e3779b97f4a7c15ULL) ^ (static_cast<std::uint64_t>(target_id) << 32));
  std::uint64_t out = mix.next();
  for (int k = 0; k < take; ++k) out = mix.next();
  return out;
}

double min_jerk(double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); }

/// Natural cubic spline through knots P_0..P_m (rows of `points`) at parameters u_0 < ... < u_m.
class CubicSpline {
 public:
  CubicSpline(Eigen::MatrixXd points, std::vector<double> u)
      : p_(std::move(points)), u_(std::move(u)), m_(Eigen::MatrixXd::Zero(p_.rows(), p_.cols())) {
    const int n = static_cast<int>(u_.size()) - 1;
    if (n < 2) return;  // a straight line: M = 0
    // tridiagonal system for the second derivatives (Thomas algorithm), M_0 = M_n = 0
    std::vector<double> diag(n + 1), upper(n + 1);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(p_.rows(), p_.cols());
    for (int i = 1; i < n; ++i) {
      const double h0 = u_[i] - u_[i - 1], h1 = u_[i + 1] - u_[i];
      diag[i] = 2.0 * (h0 + h1);
      upper[i] = h1;
      rhs.row(i) = 6.0 * ((p_.row(i + 1) - p_.row(i)) / h1 - (p_.row(i) - p_.row(i - 1)) / h0);
      if (i > 1) {
        const double w = h0 / diag[i - 1];
        diag[i] -= w * upper[i - 1];
        rhs.row(i) -= w * rhs.row(i - 1);
      }
    }
    for (int i = n - 1; i >= 1; --i) {
      m_.row(i) = (rhs.row(i) - upper[i] * m_.row(i + 1)) / diag[i];  // M_n = 0
    }
  }

  Eigen::VectorXd eval(double u) const {
    const int n = static_cast<int>(u_.size()) - 1;
    int i = static_cast<int>(std::upper_bound(u_.begin(), u_.end(), u) - u_.begin()) - 1;
    i = std::clamp(i, 0, n - 1);
    const double h = u_[i + 1] - u_[i], t = u - u_[i];
    const Eigen::RowVectorXd b =
        (p_.row(i + 1) - p_.row(i)) / h - h * (2.0 * m_.row(i) + m_.row(i + 1)) / 6.0;
    return (p_.row(i) + b * t + 0.5 * m_.row(i) * t * t +
            (m_.row(i + 1) - m_.row(i)) / (6.0 * h) * t * t * t).transpose();
  }
  double u_end() const { return u_.back(); }

 private:
  Eigen::MatrixXd p_;
  std::vector<double> u_;
  Eigen::MatrixXd m_;
};

struct Knot {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  std::string event;
  int index = -1;            ///< its place in the segment's poses (via..., end); -1: none
  bool joint_space = false;  ///< reached by a joint-space move (see Demonstrator::Impl::record)
  bool stop = false;         ///< the hand comes to rest here (ends a sub-movement)
  bool key = false;          ///< the task's key pose
};

/// One segment's hand path: a C2 spline over [p; r] (r the rotation vector from the start
/// orientation) in its chord-length parameter u (translation plus kRotationLength per radian
/// between knots), which approximates path length. The hand moves along u with a minimum-jerk
/// profile; composing two smooth maps keeps the path's jerk bounded.
class SegmentPath {
 public:
  explicit SegmentPath(const std::vector<Knot>& knots) : q_start_(knots.front().q) {
    // drop knots that coincide with their predecessor
    std::vector<Knot> k{knots.front()};
    for (size_t i = 1; i < knots.size(); ++i) {
      if (metric(k.back(), knots[i]) > 1e-9) {
        k.push_back(knots[i]);
      } else {
        if (!knots[i].event.empty()) k.back().event = knots[i].event;
        k.back().key = k.back().key || knots[i].key;
      }
    }
    Eigen::MatrixXd points(k.size(), 6);
    std::vector<double> u(k.size(), 0.0);
    for (size_t i = 0; i < k.size(); ++i) {
      points.row(i).head<3>() = k[i].p.transpose();
      points.row(i).tail<3>() = quat::rotation_between(q_start_, k[i].q).transpose();
      if (i > 0) u[i] = u[i - 1] + metric(k[i - 1], k[i]);
    }
    if (k.size() == 1) {  // no motion at all: a zero-length path
      points.conservativeResize(2, 6);
      points.row(1) = points.row(0);
      u.push_back(1.0);
    }
    spline_ = std::make_unique<CubicSpline>(points, u);
    // path length along the spline (for Fitts' D)
    const int n = kArcSamples * static_cast<int>(u.size() - 1);
    Eigen::VectorXd prev = spline_->eval(0.0);
    for (int j = 1; j <= n && k.size() > 1; ++j) {
      const Eigen::VectorXd x = spline_->eval(spline_->u_end() * j / n);
      length_ += (x.head<3>() - prev.head<3>()).norm() + kRotationLength * (x.tail<3>() - prev.tail<3>()).norm();
      prev = x;
    }
    for (size_t i = 0; i < k.size(); ++i) {
      if (!k[i].event.empty()) events_.push_back({u[i] / spline_->u_end(), k[i].event});
      if (k[i].key) key_fraction_ = u[i] / spline_->u_end();
    }
  }

  /// Path length (translation plus kRotationLength per radian) [m].
  double length() const { return length_; }
  /// Pose at parameter fraction s in [0, 1].
  Eigen::Isometry3d at(double s) const {
    const Eigen::VectorXd x = spline_->eval(s * spline_->u_end());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = x.head<3>();
    pose.linear() = (quat::exp(0.5 * x.tail<3>()) * q_start_).normalized().toRotationMatrix();
    return pose;
  }
  /// (parameter fraction, name) of each event knot.
  const std::vector<std::pair<double, std::string>>& events() const { return events_; }
  /// Parameter fraction of the key knot, or -1 if the path has none.
  double key_fraction() const { return key_fraction_; }

 private:
  static double metric(const Knot& a, const Knot& b) {
    return (b.p - a.p).norm() + kRotationLength * quat::angle_between(a.q, b.q);
  }

  Eigen::Quaterniond q_start_;
  std::unique_ptr<CubicSpline> spline_;
  double length_ = 0.0;
  double key_fraction_ = -1.0;
  std::vector<std::pair<double, std::string>> events_;
};

/// Inverse of the minimum-jerk profile on [0, 1] (bisection).
double min_jerk_inverse(double s) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (min_jerk(mid) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Trajectory pose_trajectory(const Eigen::VectorXd& t, const std::vector<Eigen::Isometry3d>& poses) {
  Trajectory out;
  out.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  out.t = t;
  out.values.resize(static_cast<Eigen::Index>(poses.size()), 7);
  Eigen::Quaterniond prev = Eigen::Quaterniond::Identity();
  for (size_t k = 0; k < poses.size(); ++k) {
    Eigen::Quaterniond q(poses[k].linear());
    if (k > 0 && q.dot(prev) < 0.0) q.coeffs() *= -1.0;  // continuous sign
    prev = q;
    out.values.row(static_cast<Eigen::Index>(k)) << poses[k].translation().transpose(), q.w(), q.x(),
        q.y(), q.z();
  }
  return out;
}

}  // namespace

Eigen::VectorXd chain_home() {
  Eigen::VectorXd q(8);
  q << 0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0;
  return q;
}

Eigen::Quaterniond tool_orientation(Approach approach, const Eigen::Vector3d& position,
                                    double yaw_offset, double tilt) {
  const double yaw = std::atan2(position.y() - kShoulderXY.y(), position.x() - kShoulderXY.x()) + yaw_offset;
  Eigen::Matrix3d base;
  if (approach == Approach::kDown) {
    // approach axis (tool x) down, tool z radial
    base << 0, 0, 1,  //
        0, 1, 0,      //
        -1, 0, 0;
  } else {
    base.setIdentity();  // approach axis radial and horizontal, tool z up
  }
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base *
                            Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Eigen::Quaterniond(r).normalized();
}

struct Demonstrator::Impl {
  Impl(const TaskSpec& t, const kinematics::Chain& c)
      : task(t), chain(c), postures(t, c), arm(c, 1.0 / t.demonstrator.rate_hz) {
    fk_data = chain.make_data();
    grasp_frame = chain.frame_index("gripper_grasping_frame");
    chain.forward(chain_home(), fk_data);
    home_pose = chain.frame_pose(grasp_frame, fk_data);
  }

  /// Position and orientation of a pose spec (before jitter).
  Knot resolve(const PoseSpec& p, const Eigen::Vector3d& target) const {
    Knot k;
    k.event = p.event;
    k.joint_space = p.joint_space;
    k.stop = p.stop;
    k.key = p.key;
    const Eigen::Isometry3d pose = nominal_pose(task, p, target, home_pose);
    k.p = pose.translation();
    k.q = Eigen::Quaterniond(pose.linear());
    return k;
  }

  Demonstration record(const Eigen::Vector3d& target, int target_id, const Eigen::VectorXd& posture,
                       std::uint64_t seed, int take) {
    const DemonstratorParams& dp = task.demonstrator;
    Rng rng(demo_seed(seed, task.name, target_id, take));
    const auto jitter = [&](Knot k) {
      for (int a = 0; a < 3; ++a) k.p(a) += rng.clipped_normal(dp.via_jitter);
      return k;
    };

    Demonstration d;
    d.task = task.name;
    d.target_id = target_id;
    d.take = take;
    d.target = target;
    poses.assign(1, home_pose);
    qs.assign(1, chain_home());
    unfolded.resize(0);
    arm.set_posture(posture);
    working = posture;
    std::map<std::string, double> grasp_height;  // z of the hand where it took each fixed object
    for (size_t s = 0; s < task.segments.size(); ++s) {
      const SegmentSpec& seg = task.segments[s];
      const auto duration_samples = [&](double length) {
        // Fitts-law duration with person-to-person variation, on the recording grid
        const double base = dp.fitts_a + dp.fitts_b * std::log2(1.0 + length / dp.fitts_width);
        const double duration = base * (1.0 + rng.clipped_normal(dp.duration_jitter));
        return std::max(2, static_cast<int>(std::lround(duration * dp.rate_hz)));
      };
      // the segment's knots (jittered). The arm unfolds from and folds back to its rest posture
      // in joint space, as a person moves a tucked arm: a segment that starts at home reaches its
      // first knot in joint space, one that ends at home leaves its last via point in joint space,
      // and a knot marked joint_space is reached in joint space (a change of grip).
      // An object put back where it was taken is set down at the height it was taken from: a
      // person feels the support, so only the horizontal placement varies.
      std::vector<Knot> knots;
      const auto add = [&](const PoseSpec& p) {
        knots.push_back(jitter(resolve(p, target)));
        knots.back().index = static_cast<int>(knots.size()) - 1;
        if (p.frame != PoseSpec::Frame::kFixed) return;
        if (p.event == "grasp") grasp_height[p.name] = knots.back().p.z();
        const auto taken = grasp_height.find(p.name);
        if (p.event == "release" && taken != grasp_height.end()) knots.back().p.z() = taken->second;
      };
      for (const PoseSpec& v : seg.via) add(v);
      const bool homing = seg.end.frame == PoseSpec::Frame::kHome;
      if (!homing) add(seg.end);
      if (s == 0 && !knots.empty()) knots.front().joint_space = true;

      std::vector<Knot> run;  // Cartesian knots not yet recorded
      bool lift = seg.lift;
      const auto flush = [&]() {
        if (run.empty()) return;
        try {  // (a path that fails records nothing)
          record_hand_path(run, lift, static_cast<int>(s), seg.name, target_id, d, duration_samples);
        } catch (const Error&) {
          // a plain transfer the arm cannot follow by hand path within its limits: the person
          // moves it to the knot in joint space instead (counted in joint_space_fallbacks)
          if (run.size() != 1) throw;
          move_in_joint_space(nearest_configuration(run.front(), qs.back(), seg.name, target_id), duration_samples);
          append_move(d, false, run.front().index);  // the task's hand path, however it was made
          if (run.front().key) d.key_sample = static_cast<int>(poses.size()) - 1;
          if (!run.front().event.empty()) {
            d.events.push_back({static_cast<int>(poses.size()) - 1, static_cast<int>(s), run.front().event});
          }
          ++d.joint_space_fallbacks;
        }
        lift = false;
        run.clear();
      };
      for (const Knot& k : knots) {
        if (!k.joint_space) {
          run.push_back(k);
          if (k.stop) flush();  // the hand comes to rest here: the next knots are a new movement
          continue;
        }
        flush();
        const bool unfolding = s == 0 && &k == &knots.front();
        const Eigen::VectorXd q = nearest_configuration(k, unfolding ? qs.back() : working, seg.name, target_id);
        if (unfolding) unfolded = q;
        move_in_joint_space(q, duration_samples);
        append_move(d, true, k.index);
        if (!k.event.empty()) d.events.push_back({static_cast<int>(poses.size()) - 1, static_cast<int>(s), k.event});
        if (k.key) d.key_sample = static_cast<int>(poses.size()) - 1;
      }
      flush();
      if (homing) {
        // fold back the way the arm unfolded: through the configuration it unfolded into
        if (unfolded.size() > 0) move_in_joint_space(unfolded, duration_samples);
        move_in_joint_space(chain_home(), duration_samples);
        append_move(d, true, -1);
      }
      d.segment_names.push_back(seg.name);
      d.segment_end.push_back(static_cast<int>(poses.size()) - 1);
    }

    // encoder noise, then FK: the Cartesian demo, as the paper's pipeline computes it
    const int n_samples = static_cast<int>(poses.size());
    Eigen::VectorXd t(n_samples);
    for (int k = 0; k < n_samples; ++k) t(k) = k / dp.rate_hz;
    d.joints.names = chain.joint_names();
    d.joints.t = t;
    d.joints.values.resize(n_samples, chain.n_joints());
    for (int k = 0; k < n_samples; ++k) {
      for (int j = 0; j < chain.n_joints(); ++j) {
        const double sd = chain.joints()[j].type == kinematics::JointType::kPrismatic ? dp.encoder_noise_torso
                                                                                   : dp.encoder_noise_arm;
        // an encoder at a mechanical stop cannot read past it: its noise folds back into the range
        const double lo = chain.lower_limits()(j), hi = chain.upper_limits()(j);
        double v = qs[k](j) + rng.normal() * sd;
        if (v > hi) v = hi - (v - hi);
        if (v < lo) v = lo + (lo - v);
        d.joints.values(k, j) = std::clamp(v, lo, hi);
      }
    }
    d.hand = pose_trajectory(t, poses);
    d.tool = tool_from_joints(chain, d.joints, task.name);
    for (int k = 0; k < n_samples; ++k) {
      const Eigen::Vector3d p = d.tool.values.row(k).head<3>().transpose();
      const double out = task.workspace.violation(p);
      if (out > 0.0) {
        throw Error(task.source + ": the demonstration at target " + std::to_string(target_id) +
                    " leaves the workspace box by " + format_sig(out, 4) + " m at t = " + format_sig(t(k), 4) +
                    " s (segment '" + segment_of(d, k) + "', tool at " + format_sig(p.x(), 4) + ", " + format_sig(p.y(), 4) +
                    ", " + format_sig(p.z(), 4) + ")");
      }
    }
    return d;
  }

  /// Appends the hand path from the last sample through `run` (with a lift arc before its
  /// first knot when `lift`), recorded by the arm's IK rule (arm_ik.h). Between the knots the
  /// orientation is only the person's intention: where the arm cannot hold it exactly, the hand
  /// keeps the position and the wrist gives; against a joint limit the hand leaves the path
  /// (kDemoTransitTol). Knots themselves are reached exactly.
  template <typename DurationSamples>
  void record_hand_path(const std::vector<Knot>& run, bool lift, int segment, const std::string& name,
                        int target_id, Demonstration& d, const DurationSamples& duration_samples) {
    const DemonstratorParams& dp = task.demonstrator;
    const Knot current{poses.back().translation(), Eigen::Quaterniond(poses.back().linear()), "", -1, false, false, false};
    std::vector<Knot> knots{current};
    if (lift) {
      const Knot& next = run.front();
      const double horizontal = (next.p - current.p).head<2>().norm();
      const double apex = std::max(std::max(current.p.z(), next.p.z()),
                                   std::min(current.p.z(), next.p.z()) + dp.clearance +
                                       dp.clearance_per_metre * horizontal);
      for (double f : {0.25, 0.75}) {
        Knot arc{current.p + f * (next.p - current.p), current.q.slerp(f, next.q), "", -1, false, false, false};
        arc.p.z() = apex;
        knots.push_back(arc);
      }
    }
    knots.insert(knots.end(), run.begin(), run.end());
    const SegmentPath path(knots);
    const int base = static_cast<int>(poses.size()) - 1;
    std::vector<Eigen::VectorXd> q_path;
    std::vector<Eigen::Isometry3d> pose_path;
    // the path over n samples; a failure names the sample. At the path's end the hand may need
    // a few more samples to settle onto the knot exactly (each joint within its speed bound).
    const auto follow = [&](int n) -> std::string {
      q_path.assign(1, qs.back());
      pose_path.clear();
      for (int k = 1; k <= n + kSettleSamples; ++k) {
        const Eigen::Isometry3d pose = path.at(min_jerk(std::min(1.0, static_cast<double>(k) / n)));
        Eigen::VectorXd q(chain.n_joints());
        const kinematics::IkStatus st = arm.follow(pose, q_path.back(), q);
        q_path.push_back(q);
        pose_path.push_back(pose);
        const bool at_knot = st.position_residual <= kIkPositionTol && st.orientation_residual <= kIkOrientationTol;
        if (k >= n && at_knot) return "";
        if (k < n && st.position_residual <= kDemoTransitTol && st.orientation_residual <= kWristGive) continue;
        if (k < n || k == n + kSettleSamples) {
          return task.source + ": the demonstrator cannot reach target " + std::to_string(target_id) + " at t = " +
                 format_sig((base + k) / dp.rate_hz, 4) + " s (segment '" + name + "'): IK residual " + format_sig(st.position_residual, 4) +
                 " m, " + format_sig(st.orientation_residual, 4) + " rad" + joints_at_limits(q);
        }
      }
      return "";
    };
    int n = duration_samples(path.length());
    std::string failure = follow(n);
    for (int attempt = 0; attempt < kSlowerAttempts && !failure.empty(); ++attempt) failure = follow(n *= 2);
    if (!failure.empty()) throw Error(failure);
    for (const auto& [fraction, event] : path.events()) {
      d.events.push_back({base + static_cast<int>(std::lround(min_jerk_inverse(fraction) * n)), segment, event});
    }
    if (path.key_fraction() >= 0.0) {
      d.key_sample = base + static_cast<int>(std::lround(min_jerk_inverse(path.key_fraction()) * n));
    }
    qs.insert(qs.end(), q_path.begin() + 1, q_path.end());
    poses.insert(poses.end(), pose_path.begin(), pose_path.end());
    append_move(d, false, run.back().index);
  }

  /// Ends the sub-movement under way at the last sample: a hand path or a joint-space move that
  /// ends at knot `knot` of the segment (-1: home). Follows on from a move of the same kind in the
  /// same segment: they are one move.
  void append_move(Demonstration& d, bool joint_space, int knot) const {
    const int last = static_cast<int>(poses.size()) - 1;
    const int segment_start = d.segment_end.empty() ? 0 : d.segment_end.back();
    if (!d.moves.empty() && d.moves.back().joint_space == joint_space && d.moves.back().last > segment_start) {
      d.moves.back().last = last;
      d.moves.back().knot = knot;
    } else {
      d.moves.push_back({last, joint_space, knot});
    }
  }

  /// Of the configurations that hold `k`, the one nearest to `near` (ArmIk::nearest). Unfolding
  /// the tucked arm, a person takes the nearest way out of home; changing grip, they bring the
  /// arm into the posture they work in, which is continuous over the grid, so neighbouring
  /// targets' grip changes end alike.
  Eigen::VectorXd nearest_configuration(const Knot& k, const Eigen::VectorXd& near, const std::string& segment,
                                        int target_id) {
    Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
    goal.translation() = k.p;
    goal.linear() = k.q.toRotationMatrix();
    const std::optional<Eigen::VectorXd> q = arm.nearest(goal, near);
    if (!q) {
      throw Error(task.source + ": the demonstrator cannot reach a knot of segment '" + segment +
                  "' at (" + format_sig(k.p.x(), 4) + ", " + format_sig(k.p.y(), 4) + ", " + format_sig(k.p.z(), 4) + ") for target " +
                  std::to_string(target_id));
    }
    return *q;
  }

  /// Appends a minimum-jerk joint-space motion from the last sample to q1.
  template <typename DurationSamples>
  void move_in_joint_space(const Eigen::VectorXd& q1, const DurationSamples& duration_samples) {
    const Eigen::VectorXd q0 = qs.back();
    chain.forward(q1, fk_data);
    const Eigen::Isometry3d to = chain.frame_pose(grasp_frame, fk_data);
    const Eigen::Isometry3d& from = poses.back();
    // Fitts' D: the hand's displacement, or the arm's reconfiguration (kReconfigurationLength
    // metres per radian of joint travel) when that is longer
    const double length = std::max((to.translation() - from.translation()).norm() +
                                       kRotationLength * quat::angle_between(Eigen::Quaterniond(from.linear()),
                                                                             Eigen::Quaterniond(to.linear())),
                                   kReconfigurationLength * (q1 - q0).norm());
    // at least as slow as every joint's speed bound allows (minimum jerk peaks at 15/8 of the
    // mean speed)
    const double fastest = ((q1 - q0).cwiseAbs().cwiseQuotient(chain.velocity_limits())).maxCoeff() * 1.875 *
                           task.demonstrator.rate_hz / kPathSpeedShare;
    const int n = std::max(duration_samples(length), static_cast<int>(std::ceil(fastest)));
    for (int k = 1; k <= n; ++k) {
      qs.push_back(q0 + (q1 - q0) * min_jerk(static_cast<double>(k) / n));
      chain.forward(qs.back(), fk_data);
      poses.push_back(chain.frame_pose(grasp_frame, fk_data));
    }
  }

  /// ", joints at their limits: a, b" or "".
  std::string joints_at_limits(const Eigen::VectorXd& q) const {
    std::string names;
    for (int j = 0; j < chain.n_joints(); ++j) {
      if (q(j) <= chain.lower_limits()(j) + 1e-6 || q(j) >= chain.upper_limits()(j) - 1e-6) {
        names += (names.empty() ? "" : ", ") + chain.joints()[j].name;
      }
    }
    return names.empty() ? "" : "; at their limits: " + names;
  }

  /// The first take at `target` whose replay in the scene is clean (without a scene: the first).
  Demonstration clean_take(const Eigen::Vector3d& target, int target_id, const Eigen::VectorXd& posture,
                           std::uint64_t seed, bool checked) {
    std::string first_failure;
    for (int take = 0; take < kMaxTakes; ++take) {
      Demonstration d = record(target, target_id, posture, seed, take);
      if (!checker || !checked) return d;
      const ExecutionResult e = checker->run(plan_from_demonstration(d), d.target);
      const Verdict v = judge(e);
      if (v.success()) return d;
      if (first_failure.empty()) first_failure = not_clean(task, d, seed, v, e);
    }
    throw Error(first_failure + "; and so were its " + std::to_string(kMaxTakes - 1) + " retakes");
  }

  static std::string segment_of(const Demonstration& d, int sample) {
    for (size_t s = 0; s < d.segment_end.size(); ++s) {
      if (sample <= d.segment_end[s]) return d.segment_names[s];
    }
    return d.segment_names.empty() ? "?" : d.segment_names.back();
  }

  const TaskSpec task;
  const kinematics::Chain chain;
  const WorkingPostures postures;
  ArmIk arm;
  std::unique_ptr<Executor> checker;  ///< replays every recording; null: none
  kinematics::ChainData fk_data;
  int grasp_frame = 0;
  Eigen::Isometry3d home_pose;
  // the recording under way
  std::vector<Eigen::Isometry3d> poses;  ///< intended hand pose per sample
  std::vector<Eigen::VectorXd> qs;       ///< joint configuration per sample
  Eigen::VectorXd unfolded;              ///< where the arm unfolded to from home (empty: nowhere)
  Eigen::VectorXd working;               ///< the working posture at the target
};

Demonstrator::Demonstrator(const TaskSpec& task, const kinematics::Chain& chain)
    : impl_(std::make_unique<Impl>(task, chain)) {}

Demonstrator::Demonstrator(const TaskSpec& task, const kinematics::Chain& chain, const ModelPtr& scene)
    : impl_(std::make_unique<Impl>(task, chain)) {
  impl_->checker = std::make_unique<Executor>(task, scene);
  impl_->checker->stop_at_failure(kTrackingTol);
  impl_->checker->hold_to_speed_limits(chain.velocity_limits());  // the execution's rule (recordings keep within kPathSpeedShare)
}

Demonstrator::~Demonstrator() = default;

Demonstration Demonstrator::record(int target_id, std::uint64_t seed, bool checked) {
  const TaskSpec& task = impl_->task;
  if (target_id < 0 || target_id >= task.n_targets()) {
    throw Error(task.source + ": target id " + std::to_string(target_id) + " outside 0.." +
                std::to_string(task.n_targets() - 1));
  }
  if (!impl_->postures.error().empty()) throw Error(impl_->postures.error());
  return impl_->clean_take(task.target(target_id), target_id, impl_->postures.at(target_id), seed, checked);
}

Demonstration Demonstrator::record_at(const Eigen::Vector3d& target, int target_id, std::uint64_t seed,
                                       bool checked) {
  if (!target.allFinite()) throw Error(impl_->task.source + ": target is not finite");
  if (!impl_->postures.error().empty()) throw Error(impl_->postures.error());
  return impl_->clean_take(target, target_id, impl_->postures.at(target), seed, checked);
}

Eigen::Isometry3d nominal_pose(const TaskSpec& task, const PoseSpec& p, const Eigen::Vector3d& target,
                               const Eigen::Isometry3d& home) {
  if (p.frame == PoseSpec::Frame::kHome) return home;
  const Eigen::Vector3d point = p.frame == PoseSpec::Frame::kTarget ? Eigen::Vector3d(target + p.position) : p.position;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = tool_orientation(p.has_approach ? p.approach : task.approach,
                                   p.frame == PoseSpec::Frame::kTarget ? target : point,
                                   task.demonstrator.yaw_offset, p.tilt)
                      .toRotationMatrix();
  pose.translation() = point - pose.linear() * p.tool_point;
  return pose;
}

Trajectory tool_from_joints(const kinematics::Chain& chain, const Trajectory& joints,
                            const std::string& source) {
  std::vector<int> column(chain.n_joints());
  for (int j = 0; j < chain.n_joints(); ++j) {
    const std::string& name = chain.joints()[j].name;
    const auto it = std::find(joints.names.begin(), joints.names.end(), name);
    if (it == joints.names.end()) throw Error(source + ": missing joint column '" + name + "'");
    column[j] = static_cast<int>(it - joints.names.begin());
  }
  const int grasp = chain.frame_index("gripper_grasping_frame");
  kinematics::ChainData data = chain.make_data();
  Eigen::VectorXd q(chain.n_joints());
  std::vector<Eigen::Isometry3d> poses(joints.n_samples());
  for (int k = 0; k < joints.n_samples(); ++k) {
    for (int j = 0; j < chain.n_joints(); ++j) {
      q(j) = joints.values(k, column[j]);
      if (!(q(j) >= chain.lower_limits()(j) && q(j) <= chain.upper_limits()(j))) {
        throw Error(source + ": sample " + std::to_string(k) + " (t = " + format_sig(joints.t(k), 4) + " s): joint '" +
                    chain.joints()[j].name + "' = " + format_sig(q(j), 4) + " outside its limits [" +
                    format_sig(chain.lower_limits()(j), 4) + ", " + format_sig(chain.upper_limits()(j), 4) + "]");
      }
    }
    chain.forward(q, data);
    poses[k] = chain.frame_pose(grasp, data);
  }
  return pose_trajectory(joints.t, poses);
}

}  // namespace furrow::sim
