#include "furrow/experiments/episode.h"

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

#include "furrow/kinematics/ik.h"
#include "furrow/planner/error.h"
#include "furrow/planner/generalize.h"
#include "furrow/planner/metrics.h"
#include "furrow/planner/quaternion.h"
#include "shared_memo.h"

namespace furrow::episode {
namespace {

/// A planned sample the IK reaches within these counts as reached [m], [rad]. The executor's
/// servos track to about 1 cm, so 2 mm of IK error is well inside what execution adds; the
/// orientation may give where the arm cannot hold it, as the demonstrator's wrist does.
constexpr double kIkPositionTol = 2e-3;
constexpr double kIkOrientationTol = 0.5;
/// HLI's accelerations are second differences over this many samples (50 ms at 100 Hz): over a
/// single 10 ms step the demos' encoder noise (5e-5 rad) alone would give ~2 m/s^2.
constexpr int kHliStride = 5;
/// The grasp site may leave the plan by this much before the episode fails `tracking` [m]:
/// twice the 1 cm the servos hold on a feasible plan.
constexpr double kTrackingTol = 0.02;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

/// Rows [a, b] of `traj`, with time starting at 0.
Trajectory slice(const Trajectory& traj, int a, int b) {
  Trajectory out;
  out.names = traj.names;
  out.t = traj.t.segment(a, b - a + 1).array() - traj.t(a);
  out.values = traj.values.middleRows(a, b - a + 1);
  return out;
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


std::string MethodSpec::label() const {
  std::string l = method;
  if (method == "conventional-db" || method == "interp-n") l += "/" + std::to_string(db_size);
  if (workspace_guard) l += "+guard";
  return l;
}

void validate(const MethodSpec& spec, const sim::TaskSpec& task) {
  generalize::make_method(spec.method);  // throws for an unknown id
  if (spec.method == "conventional-db" && (spec.db_size < 1 || spec.db_size > task.n_targets())) {
    throw Error("conventional-db: db_size " + std::to_string(spec.db_size) + " must be in 1.." +
                std::to_string(task.n_targets()));
  }
  if (spec.method == "interp-n" && spec.db_size != 4 && spec.db_size != 9) {
    throw Error("interp-n: db_size " + std::to_string(spec.db_size) + " must be 4 or 9");
  }
  if (spec.n_kernels < 2) throw Error("kernels " + std::to_string(spec.n_kernels) + " must be >= 2");
}

std::vector<int> farthest_point_targets(const sim::TaskSpec& task, int k) {
  std::vector<int> chosen{task.middle_target};
  std::vector<double> nearest(task.n_targets(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(chosen.size()) < k) {
    const Eigen::Vector3d last = task.target(chosen.back());
    int best = -1;
    for (int id = 0; id < task.n_targets(); ++id) {
      nearest[id] = std::min(nearest[id], (task.target(id) - last).norm());
      if (nearest[id] > 0.0 && (best < 0 || nearest[id] > nearest[best] + 1e-12)) best = id;
    }
    if (best < 0) break;
    chosen.push_back(best);
  }
  return chosen;
}

std::vector<int> database_targets(const sim::TaskSpec& task, const MethodSpec& spec) {
  if (spec.method == "proposed-2") return {task.boundary_targets[0], task.boundary_targets[1]};
  if (spec.method == "conventional-db") return farthest_point_targets(task, spec.db_size);
  if (spec.method == "interp-n") {
    const std::vector<int> lines = spec.db_size == 4 ? std::vector<int>{0, task.rows - 1}
                                                     : std::vector<int>{0, task.rows / 2, task.rows - 1};
    const std::vector<int> cols = spec.db_size == 4 ? std::vector<int>{0, task.columns - 1}
                                                    : std::vector<int>{0, task.columns / 2, task.columns - 1};
    std::vector<int> ids;
    for (int r : lines) {
      for (int c : cols) ids.push_back(r * task.columns + c);
    }
    return ids;
  }
  return {task.middle_target};
}

namespace {

/// Everything after planning: IK, execution, and the checks.
struct Outcome {
  std::string reason, detail;
  double ik_ms = 0.0, sim_ms = 0.0, max_tracking_error = 0.0;
  double exec_key_position_error = NAN, exec_key_orientation_error = NAN;
  int n_collisions = 0;
  sim::ExecutionResult execution;
};

}  // namespace

/// Rollouts kept in memory [bytes of samples]: the paper suite's largest task has 34 MB of
/// distinct rollouts, so a task's rollouts stay while its episodes run.
constexpr std::size_t kRolloutCacheBytes = std::size_t{48} << 20;

using RolloutMemo = SharedMemo<Trajectory>;

/// What the runners of one task, scene and demonstration set share: the outcome of each
/// distinct plan, and (maybe with other tasks) the rollouts of recent distinct DMPs.
class EpisodeCache {
 public:
  explicit EpisodeCache(std::shared_ptr<RolloutMemo> r) : rollouts(std::move(r)) {}
  SharedMemo<Outcome> outcomes;
  const std::shared_ptr<RolloutMemo> rollouts;
};

std::shared_ptr<EpisodeCache> make_episode_cache(const std::shared_ptr<EpisodeCache>& share_rollouts_with) {
  return std::make_shared<EpisodeCache>(
      share_rollouts_with ? share_rollouts_with->rollouts
                          : std::make_shared<RolloutMemo>(kRolloutCacheBytes, [](const Trajectory& t) {
                              return sizeof(double) * static_cast<std::size_t>(t.t.size() + t.values.size());
                            }));
}

struct EpisodeRunner::Impl {
  static const std::vector<sim::Demonstration>& non_null(const Demonstrations& d) {
    if (!d) throw Error("EpisodeRunner: no demonstrations (a null pointer)");
    return *d;
  }

  Impl(const sim::TaskSpec& t, const kinematics::Chain& c, Demonstrations d, const sim::ModelPtr& model)
      : task(t), chain(c), shared_demos(std::move(d)), demos(non_null(shared_demos)), executor(t, model),
        ik(c, "gripper_grasping_frame") {
    executor.stop_at_failure(kTrackingTol);  // a collision or a tracking failure ends the run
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
    kinematics::IkOptions o;
    o.position_tolerance = 1e-6;
    o.orientation_tolerance = 1e-5;
    o.max_restarts = 0;  // a plan is followed continuously
    o.max_posture_step = 0.05;  // [rad] per 10 ms sample: follows the demo's reconfigurations
    strict = o;
    loose = o;
    loose.orientation_weight = 0.005;
    loose.orientation_tolerance = kIkOrientationTol;
    ik.set_options(strict);
  }

  /// The segment DMPs of demo `id` fitted with `f` (cached). Throws DegenerateDofError.
  const std::vector<dmp::DmpParams>& fitted(int id, dmp::Formulation f, int n_kernels) {
    const auto key = std::make_tuple(id, f, n_kernels);
    const auto it = fits.find(key);
    if (it != fits.end()) return it->second;
    dmp::DmpConfig config;
    config.formulation = f;
    config.n_basis = n_kernels;
    std::vector<dmp::DmpParams> segments;
    const sim::Demonstration& d = demos[id];
    for (size_t s = 0; s < task.segments.size(); ++s) {
      try {
        segments.push_back(dmp::fit(slice(d.tool, segment_start(d.segment_end, s), d.segment_end[s]), config));
      } catch (const dmp::DegenerateDofError& e) {
        throw dmp::DegenerateDofError("segment '" + task.segments[s].name + "' of the demonstration at target " +
                                          std::to_string(id) + ": " + e.what(),
                                      e.dof());
      }
    }
    return fits.emplace(key, std::move(segments)).first->second;
  }

  Eigen::Vector3d nominal_end(const sim::SegmentSpec& seg, const Eigen::Vector3d& target) const {
    return sim::nominal_pose(task, seg.end, target, home).translation();
  }

  /// The rollout of `dmp` over its duration at step `dt`, from the shared cache when there is one.
  Trajectory rollout(const dmp::DmpParams& dmp, double dt) const {
    if (!cache) return dmp::rollout(dmp, dt, dmp.tau);
    const std::string key = dmp::to_bytes(dmp) + std::string(reinterpret_cast<const char*>(&dt), sizeof dt);
    return *cache->rollouts->get(key, [&] { return dmp::rollout(dmp, dt, dmp.tau); }, [](const Trajectory& t) { return t; });
  }

  TaskPlan plan(const MethodSpec& spec, const Eigen::Vector3d& target,
                const std::vector<Eigen::Vector3d>& segment_goals,
                const std::vector<Eigen::Vector3d>& segment_starts) {
    validate(spec, task);
    for (const auto* v : {&segment_goals, &segment_starts}) {
      if (!v->empty() && v->size() != task.segments.size()) {
        throw Error("plan: expected one segment goal and start per segment (" +
                    std::to_string(task.segments.size()) + "), got " + std::to_string(v->size()));
      }
    }
    const auto method = generalize::make_method(spec.method);
    TaskPlan out;
    out.demos_used = database_targets(task, spec);
    const double dt = demos.front().tool.dt();
    std::vector<Eigen::RowVectorXd> rows, reference;
    Eigen::Vector3d position = home.translation();
    Eigen::Quaterniond orientation(home.linear());
    std::set<std::string> seen_warnings;
    for (size_t s = 0; s < task.segments.size(); ++s) {
      const sim::SegmentSpec& seg = task.segments[s];
      std::vector<generalize::Example> examples;
      try {
        for (int id : out.demos_used) {
          examples.push_back({task.target(id), fitted(id, method->formulation(), spec.n_kernels)[s]});
        }
      } catch (const dmp::DegenerateDofError& e) {
        out.degenerate = e.what();
        return out;
      }
      const Eigen::Vector3d goal = segment_goals.empty() ? nominal_end(seg, target) : segment_goals[s];
      if (!segment_starts.empty()) position = segment_starts[s];
      generalize::Query query{target, position, goal, orientation, std::nullopt};
      const generalize::Generalization g = method->generalize(examples, query);
      for (const std::string& w : g.warnings) {
        const std::string text = "segment '" + seg.name + "': " + w;
        if (seen_warnings.insert(text).second) out.warnings.push_back(text);
      }
      out.extrapolated = out.extrapolated || g.extrapolated;
      const Trajectory traj = rollout(g.dmp, dt);
      const int base = rows.empty() ? 0 : static_cast<int>(rows.size()) - 1;
      for (int k = rows.empty() ? 0 : 1; k < traj.n_samples(); ++k) rows.push_back(traj.values.row(k));
      const int n = traj.n_samples() - 1;
      // events and the key pose at the same fraction of the segment as in the first demo used
      const sim::Demonstration& d = demos[out.demos_used[g.examples_used.front()]];
      const int a = segment_start(d.segment_end, s), b = d.segment_end[s];
      const auto at_fraction = [&](int sample) {
        return base + static_cast<int>(std::lround(static_cast<double>(sample - a) / (b - a) * n));
      };
      for (const sim::DemoEvent& e : d.events) {
        if (e.sample > a && e.sample <= b) out.events.push_back({at_fraction(e.sample), static_cast<int>(s), e.name});
      }
      for (int k = s == 0 ? 0 : 1; k <= n; ++k) {
        const int j = a + static_cast<int>(std::lround(static_cast<double>(k) / n * (b - a)));
        reference.push_back(d.joints.values.row(j));
      }
      if (d.key_sample > a && d.key_sample <= b) out.key_sample = at_fraction(d.key_sample);
      out.segment_end.push_back(static_cast<int>(rows.size()) - 1);
      const Eigen::RowVectorXd& last = rows.back();
      position = last.head<3>().transpose();
      orientation = Eigen::Quaterniond(last(3), last(4), last(5), last(6)).normalized();
    }
    out.reference_joints.resize(static_cast<Eigen::Index>(reference.size()), chain.n_joints());
    for (size_t k = 0; k < reference.size(); ++k) out.reference_joints.row(static_cast<Eigen::Index>(k)) = reference[k];
    out.tool.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    out.tool.t.resize(static_cast<Eigen::Index>(rows.size()));
    out.tool.values.resize(static_cast<Eigen::Index>(rows.size()), 7);
    for (size_t k = 0; k < rows.size(); ++k) {
      out.tool.t(static_cast<Eigen::Index>(k)) = static_cast<double>(k) * dt;
      out.tool.values.row(static_cast<Eigen::Index>(k)) = rows[k];
    }
    // the paper's success rule, then the optional guard
    for (int k = 0; k < out.tool.n_samples(); ++k) {
      const Eigen::Vector3d p = out.tool.values.row(k).head<3>().transpose();
      out.max_workspace_violation = std::max(out.max_workspace_violation, task.workspace.violation(p));
      if (spec.workspace_guard) {
        out.tool.values.row(k).head<3>() = p.cwiseMax(task.workspace.min).cwiseMin(task.workspace.max).transpose();
      }
    }
    out.paper_success = out.max_workspace_violation == 0.0;
    return out;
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
    r.method = spec.method;
    r.db_size = spec.db_size;
    r.workspace_guard = spec.workspace_guard;
    r.target_id = target_id;
    r.target = target;
    if (!target.allFinite()) {
      r.reason = "workspace";
      r.detail = "the target (" + num(target.x()) + ", " + num(target.y()) + ", " + num(target.z()) +
                 ") is not a finite position: nothing to plan";
      r.total_ms = ms_since(t0);
      return r;
    }
    r.plan = plan(spec, r.target, {}, {});
    r.plan_ms = ms_since(t0);
    const TaskPlan& p = r.plan;
    r.n_warnings = static_cast<int>(p.warnings.size());
    r.extrapolated = p.extrapolated;
    const auto finish = [&](const std::string& reason, const std::string& detail) {
      r.reason = reason;
      r.detail = detail;
      r.success = reason.empty();
      r.total_ms = ms_since(t0);
      return r;
    };
    if (!p.degenerate.empty()) return finish("degenerate", p.degenerate);
    measure(task, p, truth, r);
    r.paper_success = p.paper_success;
    r.max_workspace_violation = p.max_workspace_violation;
    if (!p.paper_success && !spec.workspace_guard) {
      return finish("workspace", "the plan leaves the workspace box by " + num(p.max_workspace_violation) + " m");
    }

    // what follows depends on the plan alone: an identical plan (bytes) gives the same outcome
    // (an episode that records frames is always executed)
    const auto without_trace = [](Outcome o) {
      o.execution = sim::ExecutionResult{};  // keep the cache small
      o.ik_ms = o.sim_ms = 0.0;              // a cache hit spends no IK or simulation time
      return o;
    };
    const std::optional<Outcome> cached =
        cache && frame_fps == 0.0
            ? cache->outcomes.get(plan_key(p, r.target), [&] { return execute(p, r.target); }, without_trace, wait)
            : execute(p, r.target);
    if (!cached) return std::nullopt;
    const Outcome& o = *cached;
    r.ik_ms = o.ik_ms;
    r.sim_ms = o.sim_ms;
    r.max_tracking_error = o.max_tracking_error;
    r.exec_key_position_error = o.exec_key_position_error;
    r.exec_key_orientation_error = o.exec_key_orientation_error;
    r.n_collisions = o.n_collisions;
    r.execution = o.execution;
    return finish(o.reason, o.detail);
  }


  /// The plan's bytes (samples, events, segments) and the target that places the objects.
  static std::string plan_key(const TaskPlan& p, const Eigen::Vector3d& target) {
    std::string key(reinterpret_cast<const char*>(p.tool.values.data()), sizeof(double) * p.tool.values.size());
    for (const sim::DemoEvent& e : p.events) key += e.name + "@" + std::to_string(e.sample) + ";";
    for (int e : p.segment_end) key += std::to_string(e) + ",";
    return key + "#" + std::string(reinterpret_cast<const char*>(target.data()), sizeof(double) * 3);
  }

  Outcome execute(const TaskPlan& p, const Eigen::Vector3d& target) {
    Outcome o;
    const auto finish = [&](const std::string& reason, const std::string& detail) {
      o.reason = reason;
      o.detail = detail;
      return o;
    };
    // IK of the plan, warm-started from home, within the joint limits
    const Clock::time_point t_ik = Clock::now();
    sim::JointPlan joints;
    joints.t = p.tool.t;
    joints.q.resize(p.tool.n_samples(), chain.n_joints());
    joints.tool = p.tool.values.leftCols(3);
    joints.events = p.events;
    joints.segment_end = p.segment_end;
    joints.key_sample = p.key_sample;
    Eigen::VectorXd q = sim::chain_home();
    for (int k = 0; k < p.tool.n_samples(); ++k) {
      const auto row = p.tool.values.row(k);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(row(0), row(1), row(2));
      pose.linear() = Eigen::Quaterniond(row(3), row(4), row(5), row(6)).normalized().toRotationMatrix();
      const Eigen::VectorXd previous = q;
      ik.set_posture(p.reference_joints.row(k).transpose());
      kinematics::IkStatus st = ik.solve(pose, previous, q);
      if (!st.success) {
        ik.set_options(loose);
        st = ik.solve(pose, previous, q);
        if (!st.success) {
          // stuck on another branch than the demonstration's: start from the demonstrated
          // joints at this phase (the executor then judges any jump this makes)
          Eigen::VectorXd from_demo(chain.n_joints());
          const kinematics::IkStatus alt = ik.solve(pose, p.reference_joints.row(k).transpose(), from_demo);
          if (alt.position_residual + 0.1 * alt.orientation_residual <
              st.position_residual + 0.1 * st.orientation_residual) {
            st = alt;
            q = from_demo;
          }
        }
        ik.set_options(strict);
      }
      if (st.position_residual > kIkPositionTol || st.orientation_residual > kIkOrientationTol) {
        o.ik_ms = ms_since(t_ik);
        std::string pinned;
        for (int j = 0; j < chain.n_joints(); ++j) {
          if (q(j) <= chain.lower_limits()(j) + 1e-6 || q(j) >= chain.upper_limits()(j) - 1e-6) {
            pinned += (pinned.empty() ? "" : ", ") + chain.joints()[j].name;
          }
        }
        const std::string where = "sample " + std::to_string(k) + " (t = " + num(p.tool.t(k)) + " s): residual " +
                                  num(st.position_residual) + " m, " + num(st.orientation_residual) + " rad";
        return pinned.empty() ? finish("ik", "IK cannot reach " + where)
                              : finish("joint-limit", "IK reaches its joint limits (" + pinned + ") at " + where);
      }
      joints.q.row(k) = q.transpose();
    }
    o.ik_ms = ms_since(t_ik);

    // execution and the remaining checks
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
    o.n_collisions = static_cast<int>(e.collisions.size());
    if (e.unstable) return finish("unstable", e.unstable_message);
    if (!e.collisions.empty()) {
      const sim::ContactEvent& c = e.collisions.front();
      return finish("collision", c.geom1 + " against " + c.geom2 + " at t = " + num(c.t) + " s (" +
                                     num(c.depth * 1000.0) + " mm deep)");
    }
    if (e.max_tracking_error > kTrackingTol) {
      return finish("tracking", "the grasp site left the plan by " + num(e.max_tracking_error) + " m");
    }
    if (!e.goal_met) return finish("goal", e.goal_detail);
    return finish("", e.goal_detail);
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
  kinematics::IkSolver ik;
  kinematics::IkOptions strict, loose;
  Eigen::Isometry3d home;
  std::map<std::tuple<int, dmp::Formulation, int>, std::vector<dmp::DmpParams>> fits;  ///< by (demo, formulation, kernels)
  std::shared_ptr<EpisodeCache> cache;  ///< null: every plan is rolled out and executed
  double frame_fps = 0.0;
};

EpisodeRunner::EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain,
                             std::vector<sim::Demonstration> demos, const sim::ModelPtr& model)
    : EpisodeRunner(task, chain, std::make_shared<const std::vector<sim::Demonstration>>(std::move(demos)), model) {}

EpisodeRunner::EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain, Demonstrations demos,
                             const sim::ModelPtr& model)
    : impl_(std::make_unique<Impl>(task, chain, std::move(demos), model)) {}

EpisodeRunner::~EpisodeRunner() = default;

TaskPlan EpisodeRunner::plan(const MethodSpec& spec, const Eigen::Vector3d& target,
                             const std::vector<Eigen::Vector3d>& segment_goals,
                             const std::vector<Eigen::Vector3d>& segment_starts) {
  return impl_->plan(spec, target, segment_goals, segment_starts);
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

std::string format_result_table(const EpisodeResult& r) {
  std::string s;
  const auto line = [&](const std::string& k, const std::string& v) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "  %-24s %s\n", k.c_str(), v.c_str());
    s += buf;
  };
  MethodSpec spec{r.method, r.db_size, r.workspace_guard, 50};
  s += r.task + " / " + spec.label() + " / target " + std::to_string(r.target_id) + " (" + num(r.target.x()) +
       ", " + num(r.target.y()) + ", " + num(r.target.z()) + "): " +
       (r.success ? "SUCCESS" : "FAILURE (" + r.reason + ")") + "\n";
  if (!r.detail.empty()) line("detail", r.detail);
  line("paper_success", r.paper_success ? "yes (every planned sample inside the workspace box)" : "no");
  line("demos used (target ids)", [&] {
    std::string ids;
    for (int id : r.plan.demos_used) ids += (ids.empty() ? "" : " ") + std::to_string(id);
    return ids;
  }());
  line("NPE (Eq. 9)", num(r.npe));
  line("HLI (Eq. 10) [m/s^2]", num(r.hli));
  line("key position error [m]", num(r.key_position_error));
  line("key orientation error", num(r.key_orientation_error) + " rad");
  line("workspace violation [m]", num(r.max_workspace_violation));
  line("tracking error [m]", num(r.max_tracking_error));
  line("executed key pose error", num(r.exec_key_position_error) + " m, " + num(r.exec_key_orientation_error) + " rad");
  line("collisions", std::to_string(r.n_collisions));
  line("extrapolated", r.extrapolated ? "yes" : "no");
  line("time [ms]", "plan " + num(r.plan_ms) + ", IK " + num(r.ik_ms) + ", sim " + num(r.sim_ms) +
                        ", total " + num(r.total_ms));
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
  j["extrapolated"] = r.extrapolated;
  j["demos_used"] = r.plan.demos_used;
  j["warnings"] = r.plan.warnings;
  j["time_ms"] = {{"plan", r.plan_ms}, {"ik", r.ik_ms}, {"sim", r.sim_ms}, {"total", r.total_ms}};
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::ContactEvent& c : r.execution.collisions) {
    contacts.push_back({{"t", c.t}, {"geom1", c.geom1}, {"geom2", c.geom2}, {"depth", c.depth}});
  }
  j["collisions"] = contacts;
  return j.dump(2);
}

}  // namespace furrow::episode
