#include "furrow/episode/episode_runner.h"

#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "furrow/episode/episode_judge.h"
#include "furrow/io/external_method.h"
#include "furrow/io/files.h"
#include "furrow/kinematics/ik.h"
#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/planner/generalize.h"
#include "furrow/planner/metrics.h"
#include "furrow/planner/quaternion.h"
#include "furrow/sim/arm_ik.h"
#include "furrow/sim/judge.h"
#include "shared_memo.h"

namespace furrow::episode {
namespace {

/// A planned sample the IK reaches within these counts as reached [m], [rad]; the plan is then
/// executed in the IK's configurations and judged by what they do. Farther than the executed hand
/// may leave the plan (kTrackingTol), it fails `ik` (or `joint-limit`) unexecuted: its execution
/// could only fail tracking. The orientation may give where the arm cannot hold it, as the
/// demonstrator's wrist does.
constexpr double kIkPositionTol = sim::kTrackingTol;
constexpr double kIkOrientationTol = 0.5;
/// HLI's accelerations are second differences over this many samples (50 ms at 100 Hz): over a
/// single 10 ms step the demos' encoder noise (5e-5 rad) alone would give ~2 m/s^2.
constexpr int kHliStride = 5;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int segment_start(const std::vector<int>& ends, size_t s) { return s == 0 ? 0 : ends[s - 1]; }

}  // namespace

void measure(const sim::TaskSpec& task, const TaskPlan& plan, const sim::Demonstration& d, EpisodeResult& r) {
  std::vector<Eigen::MatrixXd> plan_parts, demo_parts;
  double npe_sum = 0.0;
  for (size_t s = 0; s < task.segments.size(); ++s) {
    const int a = segment_start(d.segment_end, s), b = d.segment_end[s];
    const int pa = segment_start(plan.segment_end, s), pb = plan.segment_end[s];
    const Eigen::MatrixXd demo_seg = d.tool.values.block(a, 0, b - a + 1, 3);
    const Eigen::MatrixXd plan_seg = metrics::resample(plan.tool.values.block(pa, 0, pb - pa + 1, 3), b - a + 1);
    npe_sum += metrics::npe(plan_seg, demo_seg);
    plan_parts.push_back(plan_seg);
    demo_parts.push_back(demo_seg);
  }
  r.npe = npe_sum / static_cast<double>(task.segments.size());
  // HLI over the whole task, phase-aligned segment by segment, every kHliStride-th sample
  std::vector<Eigen::RowVector3d> pc, pr;
  for (size_t s = 0; s < plan_parts.size(); ++s) {
    for (Eigen::Index k = (s == 0 ? 0 : 1); k < plan_parts[s].rows(); ++k) {
      pc.push_back(plan_parts[s].row(k));
      pr.push_back(demo_parts[s].row(k));
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(pc.size()) / kHliStride;
  Eigen::MatrixXd c(n, 3), m(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    c.row(k) = pc[static_cast<size_t>(k * kHliStride)];
    m.row(k) = pr[static_cast<size_t>(k * kHliStride)];
  }
  r.hli = metrics::hli(c, m, kHliStride * d.tool.dt());
  const auto pose = [](const Trajectory& t, int k) {
    const auto row = t.values.row(k);
    return std::make_pair(Eigen::Vector3d(row(0), row(1), row(2)), Eigen::Quaterniond(row(3), row(4), row(5), row(6)).normalized());
  };
  const auto [pp, pq] = pose(plan.tool, plan.key_sample);
  const auto [dp, dq] = pose(d.tool, d.key_sample);
  r.key_position_error = (pp - dp).norm();
  r.key_orientation_error = quat::angle_between(pq, dq);
}


namespace {
std::atomic<bool> external_allowed{false};
}  // namespace

void allow_external_methods(bool allowed) { external_allowed = allowed; }
bool external_methods_allowed() { return external_allowed; }

std::string MethodSpec::label() const {
  std::string l = method;
  if (method == kExternal) {
    l = name;
  } else if (generalize::is_method(method)) {
    l = generalize::method(method).label(db_size);
  }
  if (workspace_guard) l += "+guard";
  return l;
}

void validate(const MethodSpec& spec, const sim::TaskSpec& task) {
  if (spec.n_kernels < 2) throw Error("kernels " + std::to_string(spec.n_kernels) + " must be >= 2");
  if (spec.method == kReplay) return;
  if (spec.method != kExternal) {
    if (!generalize::is_method(spec.method)) {
      std::string ids = std::string(kReplay) + ", " + kExternal;
      for (const std::string& id : generalize::method_ids()) ids += ", " + id;
      throw Error("method: expected one of " + ids + ", got '" + spec.method + "'");
    }
    return generalize::method(spec.method).check_db_size(spec.db_size, task.n_targets());
  }
  if (!io::is_valid_name(spec.name)) throw Error("external method: name: " + io::name_problem(spec.name));
  if (spec.name == kReplay || spec.name == kExternal || generalize::is_method(spec.name)) {
    throw Error("external method: name '" + spec.name + "' is the id of a built-in method");
  }
  io::check_external_command(spec.command);
  if (spec.demos.empty()) throw Error("external method '" + spec.name + "': demos: expected at least one target id");
  for (int id : spec.demos) {
    if (id < 0 || id >= task.n_targets()) {
      throw Error("external method '" + spec.name + "': demos: target id " + std::to_string(id) + " outside the grid 0.." +
                  std::to_string(task.n_targets() - 1));
    }
  }
  if (!(spec.timeout_s > 0.0)) throw Error("external method '" + spec.name + "': timeout_s must be > 0, got " + format_sig(spec.timeout_s, 4));
}

generalize::Grid grid_of(const sim::TaskSpec& task) {
  generalize::Grid grid;
  grid.rows = task.rows;
  grid.columns = task.columns;
  for (int id = 0; id < task.n_targets(); ++id) grid.targets.push_back(task.target(id));
  grid.middle = task.middle_target;
  grid.boundary = {task.boundary_targets[0], task.boundary_targets[1]};
  return grid;
}

std::vector<int> database_targets(const sim::TaskSpec& task, const MethodSpec& spec) {
  if (spec.method == kReplay) return {};
  if (spec.method == kExternal) return spec.demos;
  return generalize::method(spec.method).demos(grid_of(task), spec.db_size);
}

std::set<int> recordings_used(const sim::TaskSpec& task, const MethodSpec& spec, int target_id) {
  const std::vector<int> demos = database_targets(task, spec);
  std::set<int> used(demos.begin(), demos.end());
  if (target_id >= 0) used.insert(target_id);
  return used;
}

int demos_recorded(const sim::TaskSpec& task, const MethodSpec& spec) {
  if (spec.method == kReplay) return task.n_targets();
  if (spec.method == kExternal) return static_cast<int>(spec.demos.size());
  return generalize::method(spec.method).demos_recorded(grid_of(task), spec.db_size);
}

namespace {

/// Everything after planning: execution and the verdict.
struct Outcome {
  sim::Verdict verdict;
  double sim_ms = 0.0, max_tracking_error = 0.0, max_joint_speed_ratio = NAN;
  double exec_key_position_error = NAN, exec_key_orientation_error = NAN;
  int n_collisions = 0;
  std::string contact;  ///< EpisodeResult::contact
  sim::ExecutionResult execution;
};

/// EpisodeResult::contact of a collision.
std::string contact_pair(const sim::ContactEvent& c) {
  std::string s = std::string(sim::to_string(c.kind)) + ":" + c.geom1 + "/" + c.geom2;
  for (char& ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && std::string("._-:/").find(ch) == std::string::npos) ch = '_';
  }
  return s;
}

/// The moves of a recording: as recorded, or one hand path per segment when it does not say.
std::vector<sim::DemoMove> moves_of(const sim::TaskSpec& task, const sim::Demonstration& d) {
  if (!d.moves.empty()) return d.moves;
  std::vector<sim::DemoMove> moves;
  for (size_t s = 0; s < d.segment_end.size(); ++s) {
    const sim::SegmentSpec& seg = task.segments[s];
    moves.push_back({d.segment_end[s], false, seg.end.frame == sim::PoseSpec::Frame::kHome ? -1 : int(seg.via.size())});
  }
  return moves;
}

/// Segment s's pose number `knot` (its via points, then its end); null for home.
const sim::PoseSpec* knot_pose(const sim::SegmentSpec& seg, int knot) {
  if (knot < 0) return nullptr;
  return knot < static_cast<int>(seg.via.size()) ? &seg.via[static_cast<size_t>(knot)] : &seg.end;
}

/// The bytes of a number's, a vector's or a matrix's doubles (memo keys).
std::string bytes_of(double v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); }
template <class M>
std::string bytes_of(const Eigen::PlainObjectBase<M>& m) {
  return std::string(reinterpret_cast<const char*>(m.data()), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
}

bool depends_on_target(const sim::PoseSpec* p) { return p && p->frame == sim::PoseSpec::Frame::kTarget; }

size_t segment_of_sample(const sim::Demonstration& d, int sample) {
  size_t s = 0;
  while (s + 1 < d.segment_end.size() && sample > d.segment_end[s]) ++s;
  return s;
}

}  // namespace

bool move_is_fixed(const sim::TaskSpec& task, const sim::Demonstration& d, size_t m) {
  const std::vector<sim::DemoMove> moves = moves_of(task, d);
  const sim::DemoMove& move = moves.at(m);
  const size_t s = segment_of_sample(d, move.last);
  const sim::SegmentSpec& seg = task.segments[s];
  // where it starts: the previous segment's end, or the previous move's pose in this segment
  const bool starts_segment = m == 0 || segment_of_sample(d, moves[m - 1].last) != s;
  const int from_knot = starts_segment ? -1 : moves[m - 1].knot;
  bool fixed = !(starts_segment && s > 0 ? depends_on_target(&task.segments[s - 1].end)
                                         : depends_on_target(knot_pose(seg, from_knot)));
  // and every pose it passes, up to its end
  const int last = move.knot < 0 ? static_cast<int>(seg.via.size()) - 1 : move.knot;
  for (int k = from_knot + 1; k <= last; ++k) fixed = fixed && !depends_on_target(knot_pose(seg, k));
  return fixed;
}

/// Rollouts kept in memory [bytes of samples]: the paper suite's largest task has 34 MB of
/// distinct rollouts, so a task's rollouts stay while its episodes run.
constexpr std::size_t kRolloutCacheBytes = std::size_t{48} << 20;
/// Followed hand paths kept in memory [bytes of configurations]: the plans of one target (every
/// session, method, database and guard, which a suite runs one after another) hold a few MB.
constexpr std::size_t kPathCacheBytes = std::size_t{32} << 20;

/// The arm's IK rule along a hand path (ArmIk::follow, sample by sample): the configurations,
/// and the first sample it could not follow within kIkPositionTol / kIkOrientationTol (-1: none)
/// with its residuals.
struct FollowedPath {
  Eigen::MatrixXd q;  ///< n_joints x samples
  int first_miss = -1;
  double position_residual = 0.0, orientation_residual = 0.0;
};

using RolloutMemo = SharedMemo<Trajectory>;
using PathMemo = SharedMemo<FollowedPath>;
using HoldMemo = SharedMemo<std::optional<Eigen::VectorXd>>;

/// The IK of the arm's rule (ArmIk), as functions of their inputs: the followed hand paths and
/// the configurations that hold a joint-space move's end (ArmIk::nearest), of recent distinct
/// inputs. They depend on the chain and the time step alone, not on the task.
struct ArmMemos {
  PathMemo paths{kPathCacheBytes, [](const FollowedPath& f) { return sizeof(double) * static_cast<std::size_t>(f.q.size()); }};
  HoldMemo holds{kPathCacheBytes / 8, [](const std::optional<Eigen::VectorXd>& q) { return sizeof(double) * static_cast<std::size_t>(q ? q->size() + 1 : 1); }};
};

/// What the runners of one task, scene and demonstration set share: the outcome of each
/// distinct plan, and (maybe with other tasks) the rollouts of recent distinct DMPs and the IK.
class EpisodeCache {
 public:
  EpisodeCache(std::shared_ptr<RolloutMemo> r, std::shared_ptr<ArmMemos> a) : rollouts(std::move(r)), arm(std::move(a)) {}
  SharedMemo<Outcome> outcomes;
  const std::shared_ptr<RolloutMemo> rollouts;
  const std::shared_ptr<ArmMemos> arm;
};

std::shared_ptr<EpisodeCache> make_episode_cache(const std::shared_ptr<EpisodeCache>& share_rollouts_with) {
  if (share_rollouts_with) return std::make_shared<EpisodeCache>(share_rollouts_with->rollouts, share_rollouts_with->arm);
  return std::make_shared<EpisodeCache>(std::make_shared<RolloutMemo>(kRolloutCacheBytes,
                                                                      [](const Trajectory& t) {
                                                                        return sizeof(double) * static_cast<std::size_t>(t.t.size() + t.values.size());
                                                                      }),
                                        std::make_shared<ArmMemos>());
}

struct EpisodeRunner::Impl {
  static const std::vector<sim::Demonstration>& non_null(const Demonstrations& d) {
    if (!d) throw Error("EpisodeRunner: no demonstrations (a null pointer)");
    return *d;
  }

  Impl(const sim::TaskSpec& t, const kinematics::Chain& c, Demonstrations d, const sim::ModelPtr& model)
      : task(t), chain(c), shared_demos(std::move(d)), demos(non_null(shared_demos)), executor(t, model),
        postures(t, c), arm(c, non_null(shared_demos).empty() ? 0.01 : non_null(shared_demos).front().tool.dt()) {
    executor.stop_at_failure(sim::kTrackingTol);  // a collision or a tracking failure ends the run
    executor.hold_to_speed_limits(chain.velocity_limits());  // as Tiago's controller does
    for (size_t i = 0; i < demos.size(); ++i) {
      if (demos[i].target_id != static_cast<int>(i)) {
        throw Error(task.source + ": demonstration " + std::to_string(i) + " is for target " +
                    std::to_string(demos[i].target_id) + "; expected one per grid target, in order");
      }
      if (demos[i].segment_end.size() != task.segments.size()) {
        throw Error(task.source + ": demonstration " + std::to_string(i) + " has " +
                    std::to_string(demos[i].segment_end.size()) + " segments, the task " +
                    std::to_string(task.segments.size()));
      }
    }
    if (static_cast<int>(demos.size()) != task.n_targets()) {
      throw Error(task.source + ": expected " + std::to_string(task.n_targets()) +
                  " demonstrations, got " + std::to_string(demos.size()));
    }
    home = chain.pose(sim::chain_home(), "gripper_grasping_frame");
  }

  /// The move DMPs of demo `id` fitted with `f` (cached). Throws DegenerateDofError.
  const std::vector<dmp::DmpParams>& fitted(int id, dmp::Formulation f, int n_kernels) {
    const auto key = std::make_tuple(id, f, n_kernels);
    const auto it = fits.find(key);
    if (it != fits.end()) return it->second;
    dmp::DmpConfig config;
    config.formulation = f;
    config.n_basis = n_kernels;
    config.fit = task.fit;
    std::vector<dmp::DmpParams> moves;
    const sim::Demonstration& d = demos[static_cast<size_t>(id)];
    int a = 0;
    for (const sim::DemoMove& m : moves_of(task, d)) {
      try {
        moves.push_back(dmp::fit((m.joint_space ? d.joints : d.tool).rows(a, m.last), config));
      } catch (const dmp::DegenerateDofError& e) {
        throw dmp::DegenerateDofError("segment '" + task.segments[segment_of_sample(d, m.last)].name +
                                          "' of the demonstration at target " + std::to_string(id) + ": " + e.what(),
                                      e.dof());
      }
      a = m.last;
    }
    return fits.emplace(key, std::move(moves)).first->second;
  }



  /// The rollout of `dmp` over its duration at step `dt`, from the shared cache when there is one.
  Trajectory rollout(const dmp::DmpParams& dmp, double dt) const {
    if (!cache) return dmp::rollout(dmp, dt, dmp.tau);
    const std::string key = dmp::to_bytes(dmp) + bytes_of(dt);
    return *cache->rollouts->get(key, [&] { return dmp::rollout(dmp, dt, dmp.tau); }, [](const Trajectory& t) { return t; });
  }

  Eigen::Isometry3d pose_of(const Eigen::RowVectorXd& row) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = row.head<3>().transpose();
    pose.linear() = Eigen::Quaterniond(row(3), row(4), row(5), row(6)).normalized().toRotationMatrix();
    return pose;
  }

  /// The grasp frame at q as a tool row x,y,z,qw,qx,qy,qz (the sign of the quaternion continuous
  /// with `previous`).
  Eigen::RowVectorXd tool_row(const Eigen::VectorXd& q, const Eigen::RowVectorXd& previous) const {
    const Eigen::Isometry3d pose = chain.pose(q, "gripper_grasping_frame");
    Eigen::Quaterniond r(pose.linear());
    if (previous.size() == 7 && Eigen::Vector4d(previous(3), previous(4), previous(5), previous(6)).dot(
                                    Eigen::Vector4d(r.w(), r.x(), r.y(), r.z())) < 0.0) {
      r.coeffs() *= -1.0;
    }
    Eigen::RowVectorXd row(7);
    row << pose.translation().transpose(), r.w(), r.x(), r.y(), r.z();
    return row;
  }

  /// Follows the hand path `rows` from q by the arm's IK rule, appending to `joints`; the first
  /// sample the arm cannot follow goes into the plan's ik verdict. With a cache, a path already
  /// followed from the same q in the same posture is not followed again (ArmIk::follow is a
  /// function of its inputs; a path another runner is following is waited for: a few ms).
  void follow(const std::vector<Eigen::RowVectorXd>& rows, size_t from, Eigen::VectorXd& q, std::vector<Eigen::VectorXd>& joints,
              TaskPlan& p) {
    const Clock::time_point t0 = Clock::now();
    const auto trace = [&] {
      FollowedPath f;
      f.q.resize(chain.n_joints(), static_cast<Eigen::Index>(rows.size() - from));
      Eigen::VectorXd at = q;
      for (size_t k = from; k < rows.size(); ++k) {
        const kinematics::IkStatus st = arm.follow(pose_of(rows[k]), at, at);
        f.q.col(static_cast<Eigen::Index>(k - from)) = at;
        if (f.first_miss < 0 && (st.position_residual > kIkPositionTol || st.orientation_residual > kIkOrientationTol)) {
          f.first_miss = static_cast<int>(k - from);
          f.position_residual = st.position_residual;
          f.orientation_residual = st.orientation_residual;
        }
      }
      return f;
    };
    std::optional<FollowedPath> followed;
    if (!cache) {
      followed = trace();
    } else {
      std::string key = bytes_of(dt()) + bytes_of(arm.posture()) + bytes_of(q);
      key.reserve(key.size() + (rows.size() - from) * 7 * sizeof(double));
      for (size_t k = from; k < rows.size(); ++k) key += bytes_of(rows[k]);
      followed = cache->arm->paths.get(key, trace, [](const FollowedPath& f) { return f; });
    }
    const FollowedPath& f = *followed;
    for (Eigen::Index k = 0; k < f.q.cols(); ++k) {
      if (k == f.first_miss && p.ik_reason.empty()) {
        std::string pinned;
        for (int j = 0; j < chain.n_joints(); ++j) {
          if (f.q(j, k) <= chain.lower_limits()(j) + 1e-6 || f.q(j, k) >= chain.upper_limits()(j) - 1e-6) {
            pinned += (pinned.empty() ? "" : ", ") + chain.joints()[j].name;
          }
        }
        const std::string where = "sample " + std::to_string(joints.size()) + " (t = " +
                                  format_sig(static_cast<double>(joints.size()) * dt(), 4) + " s): residual " +
                                  format_sig(f.position_residual, 4) + " m, " + format_sig(f.orientation_residual, 4) + " rad";
        p.ik_reason = pinned.empty() ? "ik" : "joint-limit";
        p.ik_fail_sample = static_cast<int>(joints.size());
        p.ik_detail = pinned.empty() ? "the arm cannot follow the plan at " + where
                                     : "the arm reaches its joint limits (" + pinned + ") at " + where;
      }
      joints.push_back(f.q.col(k));
    }
    if (f.q.cols() > 0) q = f.q.col(f.q.cols() - 1);
    p.ik_ms += ms_since(t0);
  }

  /// Of the configurations that hold `pose`, the one nearest to `seed`, in the posture of `seed`
  /// (ArmIk::nearest; from the cache as follow() is). Leaves the arm's posture as it was.
  std::optional<Eigen::VectorXd> nearest(const Eigen::Isometry3d& pose, const Eigen::VectorXd& seed) {
    const Eigen::VectorXd posture = arm.posture();
    const auto solve = [&] {
      arm.set_posture(seed);
      std::optional<Eigen::VectorXd> held = arm.nearest(pose, seed);
      arm.set_posture(posture);
      return held;
    };
    if (!cache) return solve();
    const std::string key = bytes_of(dt()) + bytes_of(seed) + bytes_of(pose.matrix());
    return *cache->arm->holds.get(key, solve, [](const std::optional<Eigen::VectorXd>& q) { return q; });
  }

  double dt() const { return demos.front().tool.dt(); }

  TaskPlan plan(const MethodSpec& spec, const Eigen::Vector3d& target, const sim::Demonstration* realised) {
    validate(spec, task);
    TaskPlan out;
    if (spec.method == kReplay) return replay_plan(target);
    if (spec.method == kExternal) return external_plan(spec, target);
    const generalize::Method* method = &generalize::method(spec.method);
    out.demos_used = database_targets(task, spec);
    std::vector<const sim::Demonstration*> used;
    std::vector<std::vector<sim::DemoMove>> used_moves;
    std::vector<generalize::Example> examples;  // targets only, for the method's blend
    for (int id : out.demos_used) {
      used.push_back(&demos[static_cast<size_t>(id)]);
      used_moves.push_back(moves_of(task, *used.back()));
      examples.push_back({task.target(id), dmp::DmpParams{}});
    }
    for (size_t i = 1; i < used.size(); ++i) {
      if (used_moves[i].size() != used_moves[0].size() ||
          !std::equal(used_moves[i].begin(), used_moves[i].end(), used_moves[0].begin(),
                      [](const sim::DemoMove& a, const sim::DemoMove& b) { return a.joint_space == b.joint_space && a.knot == b.knot; })) {
        throw Error(task.source + ": the demonstrations at targets " + std::to_string(out.demos_used[0]) + " and " +
                    std::to_string(out.demos_used[i]) + " are made of different moves: a method cannot combine them");
      }
    }
    const std::vector<sim::DemoMove> realised_moves = realised ? moves_of(task, *realised) : std::vector<sim::DemoMove>{};
    if (realised && realised_moves.size() != used_moves[0].size()) {
      throw Error("plan: the realised recording is made of other moves than the method's demonstrations");
    }
    std::vector<const std::vector<dmp::DmpParams>*> used_fits;
    try {
      for (int id : out.demos_used) used_fits.push_back(&fitted(id, method->formulation(), spec.n_kernels));
    } catch (const dmp::DegenerateDofError& e) {
      out.degenerate = e.what();
      return out;
    }
    const std::vector<std::pair<int, double>> blend = method->blend(examples, target);
    const Eigen::VectorXd posture = postures.at(target);
    arm.set_posture(posture);

    std::vector<Eigen::RowVectorXd> rows;  // the Cartesian plan
    std::vector<Eigen::VectorXd> joints;   // the plan on the robot
    Eigen::VectorXd q = sim::chain_home();
    rows.push_back(tool_row(q, Eigen::RowVectorXd()));
    joints.push_back(q);
    std::set<std::string> seen_warnings;
    const sim::Demonstration& first = *used.front();
    int first_a = 0;  // the move's first sample in the first demo
    for (size_t m = 0; m < used_moves[0].size(); ++m) {
      const sim::DemoMove& move = used_moves[0][m];
      const size_t s = segment_of_sample(first, move.last);
      const sim::SegmentSpec& seg = task.segments[s];
      const bool fixed = move_is_fixed(task, first, m);
      std::vector<generalize::Example> move_examples;
      for (size_t i = 0; i < used.size(); ++i) move_examples.push_back({examples[i].target, (*used_fits[i])[m]});
      const sim::PoseSpec* end = knot_pose(seg, move.knot);
      const int base = static_cast<int>(rows.size()) - 1;
      generalize::Query query;
      query.target = target;
      query.fixed = fixed;
      bool move_end_unheld = false;  // the ik verdict is about this move's last sample
      if (move.joint_space) {
        // the configuration holding the move's end pose nearest to the method's blend of its
        // demonstrations' configurations there (home itself for the fold)
        Eigen::VectorXd seed = Eigen::VectorXd::Zero(chain.n_joints());
        for (const auto& [e, w] : blend) seed += w * used[static_cast<size_t>(e)]->joints.values.row(used_moves[static_cast<size_t>(e)][m].last).transpose();
        Eigen::VectorXd goal = end ? seed : sim::chain_home();
        if (realised) {
          goal = realised->joints.values.row(realised_moves[m].last).transpose();
        } else if (end) {
          const Clock::time_point t_ik = Clock::now();
          const std::optional<Eigen::VectorXd> held = nearest(sim::nominal_pose(task, *end, target, home), seed);
          out.ik_ms += ms_since(t_ik);
          if (held) {
            goal = *held;
          } else if (out.ik_reason.empty()) {
            out.ik_reason = "ik";
            out.ik_detail = "no configuration holds the end of a joint-space move of segment '" + seg.name + "'";
            move_end_unheld = true;
          }
        }
        query.y0 = realised ? Eigen::VectorXd(realised->joints.values.row(m == 0 ? 0 : realised_moves[m - 1].last).transpose()) : q;
        query.g = goal;
      } else {
        const Eigen::RowVectorXd& now = rows.back();
        query.y0 = realised ? Eigen::VectorXd(realised->tool.values.row(m == 0 ? 0 : realised_moves[m - 1].last).head<3>().transpose())
                            : Eigen::VectorXd(now.head<3>().transpose());
        query.q0 = Eigen::Quaterniond(now(3), now(4), now(5), now(6)).normalized();
        query.g = realised ? Eigen::VectorXd(realised->tool.values.row(realised_moves[m].last).head<3>().transpose())
                           : Eigen::VectorXd((end ? sim::nominal_pose(task, *end, target, home) : home).translation());
      }
      const generalize::Generalization g = method->generalize(move_examples, query);
      for (const std::string& w : g.warnings) {
        const std::string text = "segment '" + seg.name + "': " + w;
        if (seen_warnings.insert(text).second) out.warnings.push_back(text);
      }
      for (const std::string& w : g.notes) {
        const std::string text = "segment '" + seg.name + "': " + w;
        if (seen_warnings.insert(text).second) out.notes.push_back(text);
      }
      out.extrapolated = out.extrapolated || g.extrapolated;
      const Trajectory traj = rollout(g.dmp, dt());
      const int n = traj.n_samples() - 1;
      if (move_end_unheld) out.ik_fail_sample = base + n;
      if (move.joint_space) {
        for (int k = 1; k <= n; ++k) {
          q = traj.values.row(k).transpose().cwiseMax(chain.lower_limits()).cwiseMin(chain.upper_limits());
          joints.push_back(q);
          rows.push_back(tool_row(q, rows.back()));
        }
      } else {
        const size_t from = rows.size();
        for (int k = 1; k <= n; ++k) rows.push_back(traj.values.row(k));
        if (spec.workspace_guard) {
          for (size_t k = from; k < rows.size(); ++k) {
            out.max_workspace_violation = std::max(out.max_workspace_violation, task.workspace.violation(rows[k].head<3>().transpose()));
            rows[k].head<3>() = rows[k].head<3>().cwiseMax(task.workspace.min.transpose()).cwiseMin(task.workspace.max.transpose());
          }
        }
        follow(rows, from, q, joints, out);
      }
      // events and the key pose at the same fraction of the move as in the first demo used
      const int b = move.last;
      const auto at_fraction = [&](int sample) {
        return base + static_cast<int>(std::lround(static_cast<double>(sample - first_a) / (b - first_a) * n));
      };
      for (const sim::DemoEvent& e : first.events) {
        if (e.sample > first_a && e.sample <= b) out.events.push_back({at_fraction(e.sample), static_cast<int>(s), e.name});
      }
      if (first.key_sample > first_a && first.key_sample <= b) out.key_sample = at_fraction(first.key_sample);
      if (b == first.segment_end[s]) out.segment_end.push_back(static_cast<int>(rows.size()) - 1);
      first_a = b;
    }
    finish_plan(out, rows, joints);
    return out;
  }

  /// An external method's plan (io/external_method.h): its program is given the task, the target
  /// and the recordings of spec.demos, and its plan is completed as a plan file's.
  TaskPlan external_plan(const MethodSpec& spec, const Eigen::Vector3d& target) {
    if (!external_methods_allowed()) {
      throw Error("external method '" + spec.name + "' runs '" + io::printable(spec.command.front()) +
                  "': furrow runs a suite's own programs only with --allow-external");
    }
    io::ExternalRequest request = plan_request(target);
    for (int id : spec.demos) request.demos.push_back(external_demo(id));
    const io::ExternalPlan answer = io::run_external_method(spec.command, spec.timeout_s, request);
    TaskPlan out;
    if (answer.ok) out = plan_from_samples(answer, target, demos[static_cast<size_t>(nearest_of(spec.demos, target))]);
    out.method_error = answer.error;
    out.demos_used = spec.demos;
    return out;
  }

  /// What every plan of the task at `target` must be: its segments, time step and joints (an
  /// external method's request, without demonstrations).
  io::ExternalRequest plan_request(const Eigen::Vector3d& target) const {
    io::ExternalRequest request;
    request.task = task.name;
    request.target = target;
    for (const sim::SegmentSpec& seg : task.segments) {
      bool depends = depends_on_target(&seg.end);
      for (const sim::PoseSpec& v : seg.via) depends = depends || depends_on_target(&v);
      request.segments.push_back({seg.name, depends});
    }
    request.dt = dt();
    request.joint_names = demos.front().joints.names;
    return request;
  }

  /// The files of demonstration `id` for an external method, written once per runner.
  const io::ExternalDemo& external_demo(int id) {
    const auto it = external_demos.find(id);
    if (it != external_demos.end()) return it->second;
    if (!external_dir) external_dir = std::make_unique<io::PrivateTempFolder>("furrow-demos");
    const sim::Demonstration* d = &demos[static_cast<size_t>(id)];
    io::ExternalDemo written = io::write_demo_files(external_dir->path() + "/" + std::to_string(id), {d}, d->joints.names).front();
    written.target_id = id;
    written.target = task.target(id);
    return external_demos.emplace(id, std::move(written)).first->second;
  }

  /// The id among `ids` whose target is nearest to `target` (the first of equals).
  int nearest_of(const std::vector<int>& ids, const Eigen::Vector3d& target) const {
    int best = ids.front();
    for (int id : ids) {
      if ((task.target(id) - target).norm() < (task.target(best) - target).norm()) best = id;
    }
    return best;
  }

  /// A plan given as samples at the demonstrations' rate (an external method's, a plan file's):
  /// a hand path (x, y, z, qw, qx, qy, qz) mapped onto the robot by the arm's IK rule from home,
  /// or joints executed as given (a sample outside the joint limits fails `joint-limit`). Its
  /// events and key pose fall at the same phase of their segment as in `reference`.
  TaskPlan plan_from_samples(const io::ExternalPlan& file, const Eigen::Vector3d& target,
                             const sim::Demonstration& reference) {
    const Trajectory& samples = file.plan;
    const std::vector<int>& segment_end = file.segment_end;
    TaskPlan p;
    p.segment_end = segment_end;
    const auto phase = [&](int sample, size_t s) {
      const int da = segment_start(reference.segment_end, s), db = reference.segment_end[s];
      const int pa = segment_start(segment_end, s), pb = segment_end[s];
      return db == da ? pb : pa + static_cast<int>(std::lround(static_cast<double>(sample - da) / (db - da) * (pb - pa)));
    };
    for (const sim::DemoEvent& e : reference.events) p.events.push_back({phase(e.sample, static_cast<size_t>(e.segment)), e.segment, e.name});
    p.key_sample = phase(reference.key_sample, segment_of_sample(reference, reference.key_sample));
    p.tool.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    p.tool.t = samples.t;
    if (!file.joint_space) {
      p.tool.values = samples.values;
      map_onto_robot(p, target);
      return p;
    }
    p.joints = samples.values;
    p.tool.values.resize(samples.values.rows(), 7);
    Eigen::RowVectorXd previous;
    for (Eigen::Index k = 0; k < samples.values.rows(); ++k) {
      const Eigen::VectorXd q = samples.values.row(k).transpose();
      previous = tool_row(q, previous);
      p.tool.values.row(k) = previous;
      for (int j = 0; j < chain.n_joints() && p.ik_reason.empty(); ++j) {
        if (q(j) < chain.lower_limits()(j) || q(j) > chain.upper_limits()(j)) {
          p.ik_reason = "joint-limit";
          p.ik_fail_sample = static_cast<int>(k);
          p.ik_detail = "joint '" + chain.joints()[j].name + "' is planned at " + format_sig(q(j), 4) + " at sample " +
                        std::to_string(k) + ", outside its limits [" + format_sig(chain.lower_limits()(j), 4) + ", " +
                        format_sig(chain.upper_limits()(j), 4) + "]";
        }
      }
    }
    measure_plan(p);
    return p;
  }

  /// The target's own recording, as it is.
  TaskPlan replay_plan(const Eigen::Vector3d& target) {
    int id = 0;
    for (int i = 1; i < task.n_targets(); ++i) {
      if ((task.target(i) - target).squaredNorm() < (task.target(id) - target).squaredNorm()) id = i;
    }
    if ((task.target(id) - target).norm() > 1e-9) {
      throw Error("replay: " + task.name + " has no recording at (" + format_sig(target.x(), 4) + ", " + format_sig(target.y(), 4) + ", " +
                  format_sig(target.z(), 4) + "), only at its grid targets");
    }
    return replay_plan(demos[static_cast<size_t>(id)]);
  }

  TaskPlan replay_plan(const sim::Demonstration& d) const {
    TaskPlan out;
    out.demos_used = {d.target_id};
    out.tool = d.tool;
    out.joints = sim::plan_from_demonstration(d).q;
    out.segment_end = d.segment_end;
    out.events = d.events;
    out.key_sample = d.key_sample;
    measure_plan(out);
    return out;
  }

  /// The plan's samples into `out`, and what they say: the workspace box, the joint speeds.
  void finish_plan(TaskPlan& out, const std::vector<Eigen::RowVectorXd>& rows, const std::vector<Eigen::VectorXd>& joints) const {
    const double guarded_violation = out.max_workspace_violation;
    out.tool.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    out.tool.t.resize(static_cast<Eigen::Index>(rows.size()));
    out.tool.values.resize(static_cast<Eigen::Index>(rows.size()), 7);
    out.joints.resize(static_cast<Eigen::Index>(joints.size()), chain.n_joints());
    for (size_t k = 0; k < rows.size(); ++k) {
      out.tool.t(static_cast<Eigen::Index>(k)) = static_cast<double>(k) * dt();
      out.tool.values.row(static_cast<Eigen::Index>(k)) = rows[k];
      out.joints.row(static_cast<Eigen::Index>(k)) = joints[k].transpose();
    }
    measure_plan(out);
    // the guard clamped the hand paths: their violation before it counts for the paper's rule
    out.max_workspace_violation = std::max(out.max_workspace_violation, guarded_violation);
    out.paper_success = out.max_workspace_violation == 0.0;
  }

  /// The paper's workspace rule of a finished plan. (A joint step faster than its URDF limit is no
  /// failure of the plan: the controller holds it to the limit, sim::Executor::hold_to_speed_limits.)
  void measure_plan(TaskPlan& out) const {
    for (int k = 0; k < out.tool.n_samples(); ++k) {
      out.max_workspace_violation =
          std::max(out.max_workspace_violation, task.workspace.violation(out.tool.values.row(k).head<3>().transpose()));
    }
    out.paper_success = out.max_workspace_violation == 0.0;
  }

  void map_onto_robot(TaskPlan& p, const Eigen::Vector3d& target) {
    arm.set_posture(postures.at(target));
    std::vector<Eigen::RowVectorXd> rows;
    for (int k = 0; k < p.tool.n_samples(); ++k) rows.push_back(p.tool.values.row(k));
    Eigen::VectorXd q = sim::chain_home();
    std::vector<Eigen::VectorXd> joints;
    p.ik_reason.clear();
    p.ik_fail_sample = -1;
    follow(rows, 0, q, joints, p);
    p.joints.resize(static_cast<Eigen::Index>(joints.size()), chain.n_joints());
    for (size_t k = 0; k < joints.size(); ++k) p.joints.row(static_cast<Eigen::Index>(k)) = joints[k].transpose();
    p.max_workspace_violation = 0.0;
    measure_plan(p);
  }

  EpisodeResult run(const MethodSpec& spec, int target_id) {
    if (target_id < 0 || target_id >= task.n_targets()) {
      throw Error(task.source + ": target id " + std::to_string(target_id) + " outside 0.." +
                  std::to_string(task.n_targets() - 1));
    }
    return *run_at(spec, task.target(target_id), target_id, demos[std::size_t(target_id)], true);
  }

  /// Nothing when `wait` is false and another runner is executing the same plan right now.
  std::optional<EpisodeResult> run_at(const MethodSpec& spec, const Eigen::Vector3d& target, int target_id,
                                      const sim::Demonstration& truth, bool wait) {
    const Clock::time_point t0 = Clock::now();
    EpisodeResult r;
    r.task = task.name;
    r.method = spec.column();
    r.db_size = spec.db_size;
    r.workspace_guard = spec.workspace_guard;
    r.target_id = target_id;
    r.target = target;
    if (!target.allFinite()) {
      r.reason = "workspace";
      r.detail = "the target (" + format_sig(target.x(), 4) + ", " + format_sig(target.y(), 4) + ", " + format_sig(target.z(), 4) +
                 ") is not a finite position: nothing to plan";
      r.total_ms = ms_since(t0);
      return r;
    }
    r.plan = spec.method == kReplay ? replay_plan(truth) : plan(spec, target, nullptr);
    r.plan_ms = ms_since(t0) - r.plan.ik_ms;
    r.ik_ms = r.plan.ik_ms;
    if (!judge(spec, truth, r, wait)) return std::nullopt;
    r.total_ms = ms_since(t0);
    return r;
  }

  /// The verdicts of a plan in `r.plan`, then its execution: false when `wait` is false and
  /// another runner is executing the same plan right now.
  bool judge(const MethodSpec& spec, const sim::Demonstration& truth, EpisodeResult& r, bool wait) {
    const TaskPlan& p = r.plan;
    r.n_warnings = static_cast<int>(p.warnings.size());
    r.extrapolated = p.extrapolated;
    const auto finish = [&](const sim::Verdict& v) {
      r.reason = v.reason;
      r.detail = v.detail;
      r.success = v.success();
      return true;
    };
    if (has_samples(p)) measure(task, p, truth, r);
    r.paper_success = p.paper_success;
    r.max_workspace_violation = p.max_workspace_violation;
    // the guard clamps a built-in method's hand paths; an external method's plan is as it gave it
    const bool guarded = spec.workspace_guard && spec.method != kExternal;
    if (const sim::Verdict v = judge_plan(p, guarded); !v.success()) return finish(v);

    // what follows depends on the joint plan alone: an identical plan (bytes) gives the same
    // outcome (an episode that records frames is always executed)
    const auto without_trace = [](Outcome o) {
      o.execution = sim::ExecutionResult{};  // keep the cache small
      o.sim_ms = 0.0;                        // a cache hit spends no simulation time
      return o;
    };
    const std::optional<Outcome> cached =
        cache && frame_fps == 0.0
            ? cache->outcomes.get(plan_key(p, r.target), [&] { return execute(p, r.target); }, without_trace, wait)
            : execute(p, r.target);
    if (!cached) return false;
    const Outcome& o = *cached;
    r.sim_ms = o.sim_ms;
    r.max_tracking_error = o.max_tracking_error;
    r.max_joint_speed_ratio = o.max_joint_speed_ratio;
    r.exec_key_position_error = o.exec_key_position_error;
    r.exec_key_orientation_error = o.exec_key_orientation_error;
    r.n_collisions = o.n_collisions;
    r.contact = o.contact;
    r.execution = o.execution;
    return finish(o.verdict);
  }

  /// The joint plan's bytes (samples, events, segments) and the target that places the objects.
  static std::string plan_key(const TaskPlan& p, const Eigen::Vector3d& target) {
    std::string key = bytes_of(p.joints);
    for (const sim::DemoEvent& e : p.events) key += e.name + "@" + std::to_string(e.sample) + ";";
    for (int e : p.segment_end) key += std::to_string(e) + ",";
    key += "k" + std::to_string(p.key_sample);
    return key + "#" + bytes_of(target);
  }

  Outcome execute(const TaskPlan& p, const Eigen::Vector3d& target) {
    Outcome o;
    sim::JointPlan joints;
    joints.t = p.tool.t;
    joints.q = p.joints;
    joints.tool = p.tool.values.leftCols(3);
    joints.events = p.events;
    joints.segment_end = p.segment_end;
    joints.key_sample = p.key_sample;
    o.execution = executor.run(joints, target);
    const sim::ExecutionResult& e = o.execution;
    // where the executed grasp frame was at the key sample, against the task's nominal key pose
    if (p.key_sample < e.executed_tool.n_samples()) {
      const auto row = e.executed_tool.values.row(p.key_sample);
      const Eigen::Isometry3d want = sim::nominal_pose(task, key_pose(), target, home);
      const Eigen::Quaterniond q_exec = Eigen::Quaterniond(row(3), row(4), row(5), row(6)).normalized();
      o.exec_key_position_error = (Eigen::Vector3d(row(0), row(1), row(2)) - want.translation()).norm();
      o.exec_key_orientation_error = quat::angle_between(q_exec, Eigen::Quaterniond(want.linear()));
    }
    o.sim_ms = e.total_ms;
    o.max_tracking_error = e.max_tracking_error;
    if (e.peak_joint_speed.size() == chain.n_joints()) {
      o.max_joint_speed_ratio = e.peak_joint_speed.cwiseQuotient(chain.velocity_limits()).maxCoeff();
    }
    o.n_collisions = static_cast<int>(e.collisions.size());
    if (!e.collisions.empty()) o.contact = contact_pair(e.collisions.front());
    o.verdict = sim::judge(e);
    return o;
  }

  /// The task's key pose (the one marked key: true; the first segment's end if none is).
  const sim::PoseSpec& key_pose() const {
    for (const sim::SegmentSpec& seg : task.segments) {
      for (const sim::PoseSpec& v : seg.via) {
        if (v.key) return v;
      }
      if (seg.end.key) return seg.end;
    }
    return task.segments.front().end;
  }

  const sim::TaskSpec task;
  const kinematics::Chain chain;
  const Demonstrations shared_demos;
  const std::vector<sim::Demonstration>& demos;  ///< *shared_demos
  sim::Executor executor;
  const sim::WorkingPostures postures;
  sim::ArmIk arm;
  Eigen::Isometry3d home;
  std::map<std::tuple<int, dmp::Formulation, int>, std::vector<dmp::DmpParams>> fits;  ///< by (demo, formulation, kernels)
  std::shared_ptr<EpisodeCache> cache;  ///< null: every plan is rolled out and executed
  double frame_fps = 0.0;
  std::unique_ptr<io::PrivateTempFolder> external_dir;  ///< the demonstrations' files for external methods
  std::map<int, io::ExternalDemo> external_demos;  ///< by target id
};

EpisodeRunner::EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain,
                             std::vector<sim::Demonstration> demos, const sim::ModelPtr& model)
    : EpisodeRunner(task, chain, std::make_shared<const std::vector<sim::Demonstration>>(std::move(demos)), model) {}

EpisodeRunner::EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain, Demonstrations demos,
                             const sim::ModelPtr& model)
    : impl_(std::make_unique<Impl>(task, chain, std::move(demos), model)) {}

EpisodeRunner::~EpisodeRunner() = default;

TaskPlan EpisodeRunner::plan(const MethodSpec& spec, const Eigen::Vector3d& target, const sim::Demonstration* realised) {
  return impl_->plan(spec, target, realised);
}

TaskPlan EpisodeRunner::plan_from_samples(const io::ExternalPlan& samples, const Eigen::Vector3d& target) {
  std::vector<int> all(static_cast<size_t>(impl_->task.n_targets()));
  for (size_t id = 0; id < all.size(); ++id) all[id] = static_cast<int>(id);
  return impl_->plan_from_samples(samples, target, impl_->demos[static_cast<size_t>(impl_->nearest_of(all, target))]);
}

io::ExternalRequest EpisodeRunner::plan_request(const Eigen::Vector3d& target) const { return impl_->plan_request(target); }

EpisodeResult EpisodeRunner::run_plan(const std::string& label, const TaskPlan& plan, const Eigen::Vector3d& target,
                                      int target_id, const sim::Demonstration& truth) {
  EpisodeResult r;
  r.task = impl_->task.name;
  r.method = label;
  r.target_id = target_id;
  r.target = target;
  r.plan = plan;
  r.ik_ms = plan.ik_ms;
  impl_->judge(MethodSpec(label), truth, r, true);
  return r;
}

EpisodeResult EpisodeRunner::run(const MethodSpec& spec, int target_id) { return impl_->run(spec, target_id); }

EpisodeResult EpisodeRunner::run_at(const MethodSpec& spec, const Eigen::Vector3d& target, int target_id,
                                    const sim::Demonstration& truth) {
  return *impl_->run_at(spec, target, target_id, truth, true);
}

std::optional<EpisodeResult> EpisodeRunner::try_run_at(const MethodSpec& spec, const Eigen::Vector3d& target,
                                                       int target_id, const sim::Demonstration& truth) {
  return impl_->run_at(spec, target, target_id, truth, false);
}

void EpisodeRunner::share_cache(std::shared_ptr<EpisodeCache> cache) { impl_->cache = std::move(cache); }

void EpisodeRunner::record_frames(double fps) {
  impl_->executor.record_frames(fps);
  impl_->frame_fps = fps;
}

sim::TaskSpec plant_task(const sim::TaskSpec& harvesting) {
  sim::TaskSpec task = harvesting;
  task.scene = std::string(FURROW_MODEL_DIR) + "/scenes/harvesting_plant.xml";
  return task;
}

std::vector<Eigen::Vector3d> plant_fruits(const sim::ModelPtr& model, const std::string& scene) {
  const mjModel* m = model.get();
  std::vector<Eigen::Vector3d> fruits;
  for (int i = 0; i < kPlantFruits; ++i) {
    const std::string name = "fruit_" + std::to_string(i);
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (body < 0 || m->body_parentid[body] != 0) throw Error(scene + ": no free body '" + name + "' on the world");
    fruits.emplace_back(m->body_pos[3 * body], m->body_pos[3 * body + 1], m->body_pos[3 * body + 2]);
  }
  return fruits;
}

std::vector<sim::Demonstration> plant_truth(const sim::TaskSpec& task, const kinematics::Chain& chain,
                                            const std::vector<Eigen::Vector3d>& fruits, std::uint64_t seed) {
  sim::Demonstrator person(task, chain);
  std::vector<sim::Demonstration> truth;
  for (size_t f = 0; f < fruits.size(); ++f) truth.push_back(person.record_at(fruits[f], static_cast<int>(f), seed));
  return truth;
}

EpisodeResult run_plan_file(EpisodeRunner& runner, const std::string& path, const Eigen::Vector3d& target,
                            int target_id, const sim::Demonstration& truth) {
  const Clock::time_point t0 = Clock::now();
  const TaskPlan plan = runner.plan_from_samples(io::read_plan_csv(path, runner.plan_request(target)), target);
  EpisodeResult r = runner.run_plan(kPlanFile, plan, target, target_id, truth);
  r.total_ms = ms_since(t0);
  return r;
}

std::string format_result_table(const EpisodeResult& r) {
  std::string s;
  const auto line = [&](const std::string& k, const std::string& v) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "  %-24s %s\n", k.c_str(), v.c_str());
    s += buf;
  };
  MethodSpec spec(r.method, r.db_size, r.workspace_guard);
  s += r.task + " / " + spec.label() + " / target " + std::to_string(r.target_id) + " (" + format_sig(r.target.x(), 4) +
       ", " + format_sig(r.target.y(), 4) + ", " + format_sig(r.target.z(), 4) + "): " +
       (r.success ? "SUCCESS" : "FAILURE (" + r.reason + ")") + "\n";
  if (!r.detail.empty()) line("detail", r.detail);
  line("paper_success", r.paper_success ? "yes (every planned sample inside the workspace box)" : "no");
  line("demos used (target ids)", [&] {
    std::string ids;
    for (int id : r.plan.demos_used) ids += (ids.empty() ? "" : " ") + std::to_string(id);
    return ids;
  }());
  line("NPE (Eq. 9)", format_sig(r.npe, 4));
  line("HLI (Eq. 10) [m/s^2]", format_sig(r.hli, 4));
  line("key position error [m]", format_sig(r.key_position_error, 4));
  line("key orientation error", format_sig(r.key_orientation_error, 4) + " rad");
  line("workspace violation [m]", format_sig(r.max_workspace_violation, 4));
  line("tracking error [m]", format_sig(r.max_tracking_error, 4));
  line("executed key pose error", format_sig(r.exec_key_position_error, 4) + " m, " + format_sig(r.exec_key_orientation_error, 4) + " rad");
  line("collisions", std::to_string(r.n_collisions) + (r.contact.empty() ? "" : " (first " + r.contact + ")"));
  line("peak joint speed", format_sig(r.max_joint_speed_ratio, 4) + " of its limit");
  line("extrapolated", r.extrapolated ? "yes" : "no");
  line("time [ms]", "plan " + format_sig(r.plan_ms, 4) + ", IK " + format_sig(r.ik_ms, 4) + ", sim " + format_sig(r.sim_ms, 4) +
                        ", total " + format_sig(r.total_ms, 4));
  if (!r.plan.notes.empty()) {
    line("notes", std::to_string(r.plan.notes.size()) + " of the method's documented fallbacks (such as a DoF whose "
                  "two demonstrations end alike); --json lists them");
  }
  for (const std::string& w : r.plan.warnings) line("warning", w);
  return s;
}

std::string format_result_json(const EpisodeResult& r) {
  nlohmann::json j;
  j["task"] = r.task;
  j["method"] = r.method;
  j["db_size"] = r.db_size;
  j["workspace_guard"] = r.workspace_guard;
  j["target_id"] = r.target_id;
  j["target"] = {r.target.x(), r.target.y(), r.target.z()};
  j["success"] = r.success;
  j["paper_success"] = r.paper_success;
  j["reason"] = r.reason;
  j["detail"] = r.detail;
  j["npe"] = r.npe;
  j["hli"] = r.hli;
  j["key_position_error"] = r.key_position_error;
  j["key_orientation_error"] = r.key_orientation_error;
  j["max_workspace_violation"] = r.max_workspace_violation;
  j["max_tracking_error"] = r.max_tracking_error;
  j["exec_key_position_error"] = r.exec_key_position_error;
  j["exec_key_orientation_error"] = r.exec_key_orientation_error;
  j["n_collisions"] = r.n_collisions;
  j["contact"] = r.contact;
  j["max_joint_speed_ratio"] = r.max_joint_speed_ratio;
  j["extrapolated"] = r.extrapolated;
  j["demos_used"] = r.plan.demos_used;
  j["warnings"] = r.plan.warnings;
  j["notes"] = r.plan.notes;
  j["time_ms"] = {{"plan", r.plan_ms}, {"ik", r.ik_ms}, {"sim", r.sim_ms}, {"total", r.total_ms}};
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::ContactEvent& c : r.execution.collisions) {
    contacts.push_back({{"t", c.t_collision}, {"geom1", c.geom1}, {"geom2", c.geom2}, {"kind", sim::to_string(c.kind)},
                        {"depth", c.depth}, {"force", c.force}});
  }
  j["collisions"] = contacts;
  return j.dump(2);
}

}  // namespace furrow::episode
