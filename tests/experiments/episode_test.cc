// Task-level planning and episodes: identities at the demonstrations, two code paths that must
// agree, the classic amplification, the failure reasons, determinism and the CLI.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/task_yaml.h"
#include "furrow/sim/judge.h"
#include "furrow/sim/model.h"
#include "test_util.h"

namespace furrow::episode {
namespace {

using testing::run_furrow;

constexpr double kOwnDemoNpe = 0.01;     // issue: a method at its own demo's target
constexpr double kSamePlanTol = 1e-9;    // two code paths giving the same weights [m]

struct Fixture {
  sim::TaskSpec task;
  kinematics::Chain chain;
  std::vector<sim::Demonstration> demos;
  sim::ModelPtr model;
  std::unique_ptr<EpisodeRunner> runner;
};

Fixture& fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Fixture>> fixtures;
  auto& f = fixtures[name];
  if (!f) {
    sim::TaskSpec task = io::load_task_by_name(name);
    kinematics::Chain chain = io::load_tiago_chain();
    std::vector<sim::Demonstration> demos = io::record_task_demos(task, chain, io::kDefaultDemoSeed);
    f.reset(new Fixture{task, chain, demos, sim::load_model(task.scene), nullptr});
    // the runner keeps a reference to the model: build it where the model stays
    f->runner = std::make_unique<EpisodeRunner>(f->task, f->chain, f->demos, f->model);
  }
  return *f;
}

/// The result as JSON without its timings (which vary from run to run).
std::string without_times(const EpisodeResult& r) {
  nlohmann::json j = nlohmann::json::parse(format_result_json(r));
  j.erase("time_ms");
  return j.dump();
}

MethodSpec spec(const std::string& method, int db_size = 0) {
  MethodSpec s;
  s.method = method;
  s.db_size = db_size;
  return s;
}

// Move by move from where the demo really started and ended each move: what remains is the
// method's own reproduction error. (Chained from the nominal goals, the conventional scaling
// also amplifies the few millimetres by which a move's DMP ends short of its goal, wherever the
// demo moved a DoF by little: harvesting's detach pull moves x by 2 cm.)
TEST(Episode, EachMethodAtItsOwnDemosTargetReproducesThatDemo) {
  struct Case {
    MethodSpec spec;
    int target;
  };
  for (const std::string task : {"digging", "seeding", "irrigation", "harvesting"}) {
    Fixture& f = fixture(task);
    const std::vector<Case> cases = {{spec("conventional-1"), f.task.middle_target},
                                     {spec("pastor2009-1"), f.task.middle_target},
                                     {spec("proposed-2"), f.task.boundary_targets[0]},
                                     {spec("proposed-2"), f.task.boundary_targets[1]},
                                     {spec("conventional-db", 9), 0},
                                     {spec("interp-n", 9), 14}};
    for (const Case& c : cases) {
      const sim::Demonstration& d = f.demos[c.target];
      const TaskPlan p = f.runner->plan(c.spec, d.target, &d);
      ASSERT_TRUE(p.degenerate.empty()) << p.degenerate;
      EpisodeResult r;
      measure(f.task, p, d, r);
      EXPECT_LT(r.npe, kOwnDemoNpe) << task << " " << c.spec.label() << " at " << c.target;
    }
  }
}

TEST(Episode, Proposed2AtABoundaryTargetIsInterpN4AtThatCorner) {
  Fixture& f = fixture("seeding");
  for (int id : {f.task.boundary_targets[0], f.task.boundary_targets[1]}) {
    const TaskPlan a = f.runner->plan(spec("proposed-2"), f.task.target(id), &f.demos[id]);
    const TaskPlan b = f.runner->plan(spec("interp-n", 4), f.task.target(id), &f.demos[id]);
    ASSERT_EQ(a.tool.n_samples(), b.tool.n_samples());
    EXPECT_LT((a.tool.values - b.tool.values).cwiseAbs().maxCoeff(), kSamePlanTol) << id;
  }
}

TEST(Episode, ConventionalAmplifiesTheSeedingOvershootFarFromTheMiddleTarget) {
  // seeding's x goes out to the hole and back (a 6 cm withdrawal); beyond the bed's far edge
  // (x 0.84, inside the workspace box, far beyond the grid) the (g - y0) scaling stretches that
  // overshoot past the box, as in the paper's Figs. 2 and 11, while the methods without it stay
  // inside
  Fixture& f = fixture("seeding");
  const Eigen::Vector3d far(0.84, -0.30, 0.50);
  const auto overshoot = [](const TaskPlan& p) {
    const int a = p.segment_end[0], b = p.segment_end[1];
    return p.tool.values.col(0).segment(a, b - a + 1).maxCoeff() - p.tool.values(b, 0);
  };
  const sim::Demonstration& middle = f.demos[f.task.middle_target];
  const int a = middle.segment_end[0], b = middle.segment_end[1];
  const double demo_overshoot = middle.tool.values.col(0).segment(a, b - a + 1).maxCoeff() - middle.tool.values(b, 0);
  const TaskPlan conventional = f.runner->plan(spec("conventional-1"), far);
  EXPECT_GT(overshoot(conventional), 1.5 * demo_overshoot);
  EXPECT_FALSE(conventional.paper_success);
  EXPECT_GT(conventional.max_workspace_violation, 0.0);
  for (const std::string m : {"proposed-2", "pastor2009-1"}) {
    const TaskPlan p = f.runner->plan(spec(m), far);
    EXPECT_TRUE(p.paper_success) << m;
    EXPECT_LT(overshoot(p), overshoot(conventional)) << m;
  }
  // the guard clamps the plan into the box
  MethodSpec guarded = spec("conventional-1");
  guarded.workspace_guard = true;
  const TaskPlan g = f.runner->plan(guarded, far);
  for (int k = 0; k < g.tool.n_samples(); ++k) {
    ASSERT_EQ(f.task.workspace.violation(g.tool.values.row(k).head<3>().transpose()), 0.0);
  }
}

TEST(Episode, ADemoDofWithGoalEqualToStartIsDegenerateForConventional) {
  Fixture& f = fixture("seeding");
  std::vector<sim::Demonstration> demos = f.demos;
  sim::Demonstration& d = demos[f.task.middle_target];
  d.tool.values(d.segment_end[1], 1) = d.tool.values(d.segment_end[0], 1);  // y ends where it began
  EpisodeRunner runner(f.task, f.chain, demos, f.model);
  const EpisodeResult r = runner.run(spec("conventional-1"), 3);
  EXPECT_EQ(r.reason, "degenerate");
  EXPECT_NE(r.detail.find("DoF 'y'"), std::string::npos) << r.detail;
  EXPECT_NE(runner.run(spec("pastor2009-1"), 3).reason, "degenerate");
}

TEST(Episode, WorkspaceAndIkFailuresAreReported) {
  Fixture& f = fixture("seeding");
  std::vector<sim::Demonstration> demos = f.demos;
  // the same grid, shifted 0.6 m away: planned inside nothing the arm can reach
  sim::TaskSpec far = f.task;
  far.grid_origin.x() += 0.6;
  far.workspace.max.x() += 0.6;
  for (sim::Demonstration& d : demos) d.target.x() += 0.6;
  EpisodeRunner runner(far, f.chain, demos, f.model);
  const EpisodeResult r = runner.run(spec("proposed-2"), 12);
  EXPECT_TRUE(r.reason == "ik" || r.reason == "joint-limit") << r.reason << ": " << r.detail;
  EXPECT_NE(r.detail.find("sample"), std::string::npos) << r.detail;
  // a workspace box that ends 10 cm short of the far row: the plan leaves it
  sim::TaskSpec small_box = f.task;
  small_box.workspace.max.x() = f.task.target(24).x() - 0.10;
  EpisodeRunner boxed(small_box, f.chain, f.demos, f.model);
  const EpisodeResult w = boxed.run(spec("proposed-2"), 24);
  EXPECT_EQ(w.reason, "workspace");
  EXPECT_FALSE(w.paper_success);
  EXPECT_GT(w.max_workspace_violation, 0.05);
  // with the guard the same episode is planned inside the box and goes on to execution
  MethodSpec guarded = spec("proposed-2");
  guarded.workspace_guard = true;
  EXPECT_NE(boxed.run(guarded, 24).reason, "workspace");
}

TEST(Episode, APlanTheServosCannotFollowIsATrackingFailure) {
  Fixture& f = fixture("seeding");
  sim::JointPlan plan = sim::plan_from_demonstration(f.demos[12]);
  const int half = static_cast<int>(plan.q.rows()) / 2;
  plan.q.block(half, 2, plan.q.rows() - half, 1).array() += 0.5;  // arm_2 jumps half a radian
  sim::Executor executor(f.task, f.model);
  const sim::ExecutionResult r = executor.run(plan, f.demos[12].target);
  EXPECT_GT(r.max_tracking_error, 0.02);  // the episode's tracking threshold
}

// The arm's IK may miss a planned hand pose by what the executed hand may leave the plan
// (sim::kTrackingTol): such a plan is executed; one it misses by more fails ik unexecuted. The
// misses are measured apart from the IK's own verdict, by the chain's forward kinematics.
TEST(Episode, APlanTheArmReachesWithinTheTrackingToleranceIsExecuted) {
  Fixture& f = fixture("seeding");
  const sim::Demonstration& d = f.demos[12];
  io::ExternalPlan hand;
  hand.ok = true;
  hand.plan = d.tool;
  hand.segment_end = d.segment_end;
  const auto miss = [&](const TaskPlan& p) {
    double worst = 0.0;
    for (Eigen::Index k = 0; k < p.joints.rows(); ++k) {
      const Eigen::Vector3d at = f.chain.pose(p.joints.row(k).transpose(), "gripper_grasping_frame").translation();
      worst = std::max(worst, (at - p.tool.values.row(k).head<3>().transpose()).norm());
    }
    return worst;
  };
  const TaskPlan as_recorded = f.runner->plan_from_samples(hand, d.target);
  ASSERT_EQ(as_recorded.ik_reason, "") << as_recorded.ik_detail;
  ASSERT_LT(miss(as_recorded), 1e-3);
  // the hand jumps up at one sample, farther than the arm moves in one (80 % of its joint speeds)
  constexpr double kOldTolerance = 0.002;  // [m]: the IK's before the rule
  const Eigen::Index k = d.segment_end.front() + (d.segment_end[1] - d.segment_end.front()) / 2;
  int executed = 0, refused = 0;
  for (double jump : {0.01, 0.02, 0.03, 0.04, 0.06, 0.08, 0.12}) {
    io::ExternalPlan spiked = hand;
    spiked.plan.values(k, 2) += jump;
    const TaskPlan p = f.runner->plan_from_samples(spiked, d.target);
    const double m = miss(p);
    if (m > kOldTolerance && m < sim::kTrackingTol) {
      EXPECT_EQ(p.ik_reason, "") << jump << " m: " << p.ik_detail;
      ++executed;
    } else if (m > sim::kTrackingTol) {
      EXPECT_TRUE(p.ik_reason == "ik" || p.ik_reason == "joint-limit") << jump << " m: missed by " << m;
      EXPECT_EQ(p.ik_fail_sample, int(k)) << p.ik_detail;
      ++refused;
    }
  }
  EXPECT_GT(executed, 0);
  EXPECT_GT(refused, 0);
}

TEST(Episode, TheSameEpisodeTwiceGivesTheSameResult) {
  Fixture& f = fixture("irrigation");
  const EpisodeResult a = f.runner->run(spec("proposed-2"), 7);
  const EpisodeResult b = f.runner->run(spec("proposed-2"), 7);
  EXPECT_EQ(without_times(a), without_times(b));
  ASSERT_EQ(a.execution.executed_tool.values.size(), b.execution.executed_tool.values.size());
  EXPECT_EQ(a.execution.executed_tool.values, b.execution.executed_tool.values);
}

// Two code paths: runners sharing one cache (rollouts and outcomes computed once, across
// runners, database sizes and the guard) against a runner that computes everything.
TEST(Episode, ASharedCacheChangesNoResult) {
  Fixture& f = fixture("irrigation");
  const std::shared_ptr<EpisodeCache> cache = make_episode_cache();
  EpisodeRunner a(f.task, f.chain, f.demos, f.model), b(f.task, f.chain, f.demos, f.model);
  a.share_cache(cache);
  b.share_cache(make_episode_cache(cache));  // b's outcomes are its own, its rollouts a's
  int n = 0;
  for (int target : {3, 12}) {
    for (bool guard : {false, true}) {
      for (int k : {1, 2, 3}) {
        MethodSpec s = spec("conventional-db", k);
        s.workspace_guard = guard;
        const std::string fresh = without_times(f.runner->run(s, target));
        EpisodeRunner& cached = n++ % 2 ? a : b;
        const std::optional<EpisodeResult> tried = cached.try_run_at(s, f.task.target(target), target, f.demos[size_t(target)]);
        ASSERT_TRUE(tried.has_value()) << "nothing is in flight on another thread";
        EXPECT_EQ(without_times(*tried), fresh) << "target " << target << " k " << k << " guard " << guard;
        EXPECT_EQ(without_times(a.run(s, target)), fresh) << "from the cache";
        EXPECT_EQ(a.run(s, target).sim_ms, 0.0) << "a plan a has run is not simulated again";
      }
    }
  }
}

TEST(EpisodeCli, RunsAnEpisodeAsTableAndJsonAndRejectsBadInput) {
  const auto table = run_furrow("episode --task seeding --method conventional-1 --target-id 0");
  EXPECT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("NPE (Eq. 9)"), std::string::npos) << table.output;
  const auto json = run_furrow("episode --task seeding --method proposed-2 --target-id 0 --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j.at("method"), "proposed-2");
  EXPECT_TRUE(j.contains("reason") && j.contains("npe") && j.contains("paper_success"));
  EXPECT_EQ(run_furrow("episode --task seeding --method nearest --target-id 0").exit_code, 2);
  EXPECT_EQ(run_furrow("episode --task seeding --method proposed-2 --target-id 25").exit_code, 2);
  EXPECT_EQ(run_furrow("episode --task seeding --method conventional-db --db-size 30 --target-id 0").exit_code, 2);
  EXPECT_EQ(run_furrow("episode --task weeding --method proposed-2 --target-id 0").exit_code, 2);
}

/// The fields of an episode's JSON that its plan decides: all but the method's label, the demos
/// it names and the time spent.
nlohmann::json judged_fields(nlohmann::json j) {
  for (const char* key : {"method", "demos_used", "time_ms"}) j.erase(key);
  return j;
}

// One pipeline: a plan written to a file and run with --plan (furrow render --plan runs the same
// function) is judged as the episode that planned it. Replay's joints executed as a file give
// every number of the replay episode; a Cartesian plan file gives the same outcome in both
// commands that read it.
TEST(PlanFile, IsJudgedAsTheEpisodeThatPlannedIt) {
  testing::ScratchDir dir;
  const std::string joints = dir.file("replay_joints.csv");
  ASSERT_EQ(run_furrow("plan --task seeding --method replay --target-id 0 --joints --out " + joints).exit_code, 0);
  const auto planned = run_furrow("episode --task seeding --method replay --target-id 0 --json");
  const auto from_file = run_furrow("episode --task seeding --plan " + joints + " --target-id 0 --json");
  ASSERT_EQ(planned.exit_code, 0) << planned.output;
  ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
  EXPECT_EQ(judged_fields(nlohmann::json::parse(from_file.output)), judged_fields(nlohmann::json::parse(planned.output)));

  const std::string tool = dir.file("proposed_tool.csv");
  ASSERT_EQ(run_furrow("plan --task digging --method proposed-2 --target-id 0 --out " + tool).exit_code, 0);
  const auto episode = run_furrow("episode --task digging --plan " + tool + " --target-id 0 --json");
  ASSERT_EQ(episode.exit_code, 0) << episode.output;
  const nlohmann::json j = nlohmann::json::parse(episode.output);
  const auto render = run_furrow("render --plan " + tool + " --task digging --target-id 0 --fps 0.5 --out " + dir.file("r"));
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const std::string verdict = j.at("success").get<bool>() ? "success" : "FAILED (" + j.at("reason").get<std::string>() + "): " + j.at("detail").get<std::string>();
  EXPECT_NE(render.output.find(verdict), std::string::npos) << "episode --plan: " << verdict << "\nrender --plan: " << render.output;

  EXPECT_EQ(run_furrow("episode --task digging --plan " + joints + " --target-id 0").exit_code, 2)
      << "seeding's plan has other segments than digging";
  EXPECT_EQ(run_furrow("episode --task digging --plan " + dir.file("missing.csv") + " --target-id 0").exit_code, 2);
}

}  // namespace
}  // namespace furrow::episode
