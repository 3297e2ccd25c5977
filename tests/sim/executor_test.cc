// The MuJoCo executor on the four task scenes, with a demonstration's joint recording as the
// (feasible) plan: tracking, unintended contacts, goals, instability, the seed's release, the
// fruit's stem, and determinism.
#include <furrow/sim/executor.h>
#include <furrow/sim/model.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>

#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/format.h"

namespace furrow::sim {
namespace {

/// A feasible plan must be tracked within this at the grasp site, over the whole run [m].
constexpr double kTrackingTol = 0.01;
/// How far below the soil surface the bad plan drives the fingertips [m].
constexpr double kIntoSoil = 0.05;
/// An undisturbed fruit stays this close to its anchor [m] (stem: 400 N/m, weight cancelled).
constexpr double kStemHoldTol = 0.005;
/// The demonstrator seed of every demonstration used here.
constexpr std::uint64_t kDemoSeed = io::kDefaultDemoSeed;

/// One task with its scene and the middle target's demonstration, shared by the tests.
struct TaskCase {
  TaskSpec task;
  ModelPtr model;
  Demonstration demo;
};

const TaskCase& task_case(const std::string& name) {
  static std::map<std::string, TaskCase> cases;
  auto it = cases.find(name);
  if (it == cases.end()) {
    TaskCase c;
    c.task = io::load_task_by_name(name);
    c.model = load_model(c.task.scene);
    const kinematics::Chain chain = io::load_tiago_chain();
    Demonstrator demonstrator(c.task, chain);
    c.demo = demonstrator.record(c.task.middle_target, kDemoSeed);
    it = cases.emplace(name, std::move(c)).first;
  }
  return it->second;
}

std::string collisions_text(const ExecutionResult& r) {
  std::string out;
  for (const ContactEvent& c : r.collisions) {
    out += "  t " + std::to_string(c.t) + " " + c.geom1 + " - " + c.geom2 + " depth " +
           std::to_string(c.depth) + "\n";
  }
  return out;
}

int event_sample(const JointPlan& plan, const std::string& name) {
  for (const DemoEvent& e : plan.events)
    if (e.name == name) return e.sample;
  return -1;
}

/// One run of the middle target's demonstration, per task (cached: several tests read it).
const ExecutionResult& demo_run(const std::string& name) {
  static std::map<std::string, ExecutionResult> runs;
  auto it = runs.find(name);
  if (it == runs.end()) {
    const TaskCase& c = task_case(name);
    Executor executor(c.task, c.model);
    it = runs.emplace(name, executor.run(plan_from_demonstration(c.demo), c.demo.target)).first;
  }
  return it->second;
}

class ExecutorDemoPlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExecutorDemoPlanTest, RunsStablyToTheEnd) {
  const ExecutionResult& r = demo_run(GetParam());
  const TaskCase& c = task_case(GetParam());
  ASSERT_FALSE(r.unstable) << r.unstable_message;
  EXPECT_EQ(r.executed_tool.n_samples(), c.demo.joints.n_samples());
  EXPECT_GT(r.n_steps, 0);
  EXPECT_GT(r.physics_ms, 0.0);
  EXPECT_GE(r.total_ms, r.physics_ms);
}

TEST_P(ExecutorDemoPlanTest, TrackedWithinOneCentimetre) {
  const ExecutionResult& r = demo_run(GetParam());
  EXPECT_LT(r.max_tracking_error, kTrackingTol) << GetParam() << "\n" << collisions_text(r);
}

TEST_P(ExecutorDemoPlanTest, HasNoUnintendedContacts) {
  const ExecutionResult& r = demo_run(GetParam());
  EXPECT_TRUE(r.collisions.empty()) << GetParam() << ":\n" << collisions_text(r);
}

TEST_P(ExecutorDemoPlanTest, MeetsTheGoal) {
  const ExecutionResult& r = demo_run(GetParam());
  EXPECT_TRUE(r.goal_met) << GetParam() << ": " << r.goal_detail;
}

INSTANTIATE_TEST_SUITE_P(Tasks, ExecutorDemoPlanTest,
                         ::testing::Values("digging", "seeding", "irrigation", "harvesting"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(ExecutorTest, PlanIntoTheBedCollidesWithTheSoil) {
  // lower the torso during seed_placing (raised cosine) so that the fingertips, 0.15 m above
  // the soil at the release, go kIntoSoil into it
  const TaskCase& c = task_case("seeding");
  JointPlan plan = plan_from_demonstration(c.demo);
  const int begin = plan.segment_end[0] + 1, end = plan.segment_end[1];
  const double drop = 0.15 + kIntoSoil;
  for (int i = begin; i <= end; ++i) {
    const double s = double(i - begin) / double(end - begin);
    plan.q(i, 0) -= drop * 0.5 * (1.0 - std::cos(2.0 * M_PI * s));
  }
  ASSERT_GE(plan.q.col(0).minCoeff(), 0.0) << "torso below its range: choose another segment";
  Executor executor(c.task, c.model);
  const ExecutionResult r = executor.run(plan, c.demo.target);
  ASSERT_FALSE(r.unstable) << r.unstable_message;
  bool soil = false;
  for (const ContactEvent& e : r.collisions) {
    if (e.geom2 == "bed_soil" && e.kind == ContactKind::kScene) {  // the fingers, not the seed they hold
      soil = true;
      EXPECT_GT(e.force, kCollisionForce);
      EXPECT_GT(e.t_collision, plan.t(begin));
    }
  }
  EXPECT_TRUE(soil) << "collisions:\n" << collisions_text(r);
}

TEST(ExecutorTest, NonFinitePlanValueIsUnstable) {
  const TaskCase& c = task_case("seeding");
  JointPlan plan = plan_from_demonstration(c.demo);
  plan.q(plan.q.rows() / 2, 3) = std::numeric_limits<double>::quiet_NaN();
  Executor executor(c.task, c.model);
  const ExecutionResult r = executor.run(plan, c.demo.target);
  EXPECT_TRUE(r.unstable);
  EXPECT_NE(r.unstable_message.find("non-finite"), std::string::npos) << r.unstable_message;
  EXPECT_NE(r.unstable_message.find("arm_3_joint"), std::string::npos) << r.unstable_message;
  EXPECT_EQ(r.n_steps, 0);
  EXPECT_FALSE(r.goal_met);
}

TEST(ExecutorTest, BadPlanShapeIsAnError) {
  const TaskCase& c = task_case("seeding");
  JointPlan plan = plan_from_demonstration(c.demo);
  plan.tool.conservativeResize(plan.tool.rows() - 1, 3);
  Executor executor(c.task, c.model);
  EXPECT_THROW(executor.run(plan, c.demo.target), furrow::Error);
}

TEST(ExecutorTest, SeedLandsInTheHoleOnlyWhenReleasedAboveIt) {
  const TaskCase& c = task_case("seeding");
  const JointPlan plan = plan_from_demonstration(c.demo);
  const int grasp = event_sample(plan, "grasp"), release = event_sample(plan, "release");
  ASSERT_GE(grasp, 0);
  ASSERT_GT(release, grasp);
  Executor executor(c.task, c.model);

  // released above the hole (the demonstration)
  const ExecutionResult above = executor.run(plan, c.demo.target);
  EXPECT_TRUE(above.goal_met) << above.goal_detail;

  // released just after the grasp, over the tray
  JointPlan over_tray = plan;
  for (DemoEvent& e : over_tray.events)
    if (e.name == "release") e.sample = grasp + 30;
  const ExecutionResult tray = executor.run(over_tray, c.demo.target);
  EXPECT_FALSE(tray.goal_met) << tray.goal_detail;
  EXPECT_GT((tray.object_final - c.demo.target).head<2>().norm(), c.task.position_tolerance);

  // released in mid-air half way to the hole
  JointPlan mid_air = plan;
  for (DemoEvent& e : mid_air.events)
    if (e.name == "release") e.sample = (grasp + release) / 2;
  const ExecutionResult mid = executor.run(mid_air, c.demo.target);
  EXPECT_FALSE(mid.goal_met) << mid.goal_detail;
}

TEST(ExecutorTest, FruitDetachesOnlyAfterAPull) {
  const TaskCase& c = task_case("harvesting");
  const JointPlan plan = plan_from_demonstration(c.demo);
  Executor executor(c.task, c.model);

  // the demonstration pulls the fruit off and drops it into the crate
  const ExecutionResult pulled = executor.run(plan, c.demo.target);
  EXPECT_TRUE(pulled.detached) << pulled.goal_detail;

  // grasp, then hold still: the stem keeps the fruit at its anchor
  const int grasp = event_sample(plan, "grasp");
  ASSERT_GE(grasp, 0);
  JointPlan hold = plan;
  for (int i = grasp + 1; i < hold.q.rows(); ++i) {
    hold.q.row(i) = plan.q.row(grasp);
    hold.tool.row(i) = plan.tool.row(grasp);
  }
  const ExecutionResult held = executor.run(hold, c.demo.target);
  EXPECT_FALSE(held.detached) << held.goal_detail;
  EXPECT_FALSE(held.goal_met);
  EXPECT_LT((held.object_final - c.demo.target).norm(), kStemHoldTol);
}

TEST(ExecutorTest, UngraspedFruitHangsAtTheTarget) {
  // a plan that never reaches the fruit: the fruit is placed at the target and stays there
  const TaskCase& c = task_case("harvesting");
  JointPlan plan = plan_from_demonstration(c.demo);
  plan.events.clear();
  const Eigen::Vector3d target = c.task.target(0);
  Executor executor(c.task, c.model);
  const ExecutionResult r = executor.run(plan, target);
  EXPECT_FALSE(r.detached);
  EXPECT_LT((r.object_final - target).norm(), kStemHoldTol);
}

TEST(ExecutorTest, SamePlanAndTargetGiveTheSameBytes) {
  const TaskCase& c = task_case("harvesting");
  const JointPlan plan = plan_from_demonstration(c.demo);
  Executor first(c.task, c.model), second(c.task, c.model);
  const ExecutionResult a = first.run(plan, c.demo.target);
  // another episode in between must not leak into the next one
  (void)first.run(plan, c.task.target(0));
  const ExecutionResult b = first.run(plan, c.demo.target);
  const ExecutionResult f = second.run(plan, c.demo.target);
  for (const ExecutionResult* r : {&b, &f}) {
    ASSERT_EQ(a.executed_tool.values.size(), r->executed_tool.values.size());
    EXPECT_EQ(std::memcmp(a.executed_tool.values.data(), r->executed_tool.values.data(),
                          sizeof(double) * std::size_t(a.executed_tool.values.size())),
              0);
    EXPECT_EQ(a.max_tracking_error, r->max_tracking_error);
    EXPECT_EQ(a.goal_met, r->goal_met);
    EXPECT_EQ(a.goal_detail, r->goal_detail);
    EXPECT_EQ(a.detached, r->detached);
    EXPECT_EQ(a.n_steps, r->n_steps);
    EXPECT_EQ(a.unstable, r->unstable);
    ASSERT_EQ(a.collisions.size(), r->collisions.size());
    for (std::size_t i = 0; i < a.collisions.size(); ++i) {
      EXPECT_EQ(a.collisions[i].geom1, r->collisions[i].geom1);
      EXPECT_EQ(a.collisions[i].geom2, r->collisions[i].geom2);
      EXPECT_EQ(a.collisions[i].t, r->collisions[i].t);
      EXPECT_EQ(a.collisions[i].depth, r->collisions[i].depth);
    }
    EXPECT_TRUE(a.object_final == r->object_final);
  }
}

TEST(ExecutorTest, ExecutedToolIsAtThePlansRate) {
  const TaskCase& c = task_case("seeding");
  const ExecutionResult& r = demo_run("seeding");
  ASSERT_EQ(r.executed_tool.n_samples(), c.demo.tool.n_samples());
  EXPECT_EQ(r.executed_tool.t, c.demo.tool.t);
  ASSERT_EQ(r.executed_tool.names.size(), 7u);
  EXPECT_EQ(r.executed_tool.names[3], "qw");
  // the first sample is the home state, where the plan starts (encoder noise aside)
  EXPECT_LT((r.executed_tool.values.row(0).head<3>() - c.demo.tool.values.row(0).head<3>()).norm(),
            1e-3);
}

// Tiago's controller passes the plan on with each joint's step held to its velocity limit
// (Executor::hold_to_speed_limits). A plan within the limits (a recording, at 80 % of them) is
// executed bit for bit as without the rule; a torso step of 3 cm in 0.2 s (0.15 m/s, limit
// 0.07) is held to the limit, so the target lags and catches up after 0.03 / 0.07 = 0.43 s:
// 42 samples of 10 ms held, and the executed torso never moves much faster than its limit.
TEST(ExecutorTest, TheControllerHoldsAPlanToTheSpeedLimitsAndExecutesOneWithinThemAsItIs) {
  const TaskCase& c = task_case("seeding");
  const kinematics::Chain chain = io::load_tiago_chain();
  const double limit = chain.velocity_limits()(0);
  ASSERT_EQ(limit, 0.07);
  Executor free_servos(c.task, c.model), held(c.task, c.model);
  held.hold_to_speed_limits(chain.velocity_limits());
  const JointPlan plan = plan_from_demonstration(c.demo);
  const ExecutionResult a = free_servos.run(plan, c.demo.target), b = held.run(plan, c.demo.target);
  EXPECT_EQ(b.speed_limited, "");
  ASSERT_EQ(a.executed_tool.values.size(), b.executed_tool.values.size());
  EXPECT_EQ(std::memcmp(a.executed_tool.values.data(), b.executed_tool.values.data(),
                        sizeof(double) * std::size_t(a.executed_tool.values.size())), 0);

  JointPlan fast = plan;
  const Eigen::Index k0 = plan.q.rows() / 3;
  const double sign = plan.q(k0, 0) > 0.175 ? -1.0 : 1.0;  // inside the torso's 0 .. 0.35 m
  // a 3 cm torso bump in the air, where the plan holds the torso still: 0.2 s one way, 0.25 s
  // there (the held target arrives after 0.43 s), 0.2 s back
  const Eigen::VectorXd still = plan.q.col(0).segment(k0, 90);
  const double dt = plan.t(1) - plan.t(0);
  ASSERT_EQ(dt, 0.01);
  // still, to the recording's noise: under a fifth of a held step
  ASSERT_LT((still.tail(89) - still.head(89)).cwiseAbs().maxCoeff(), 0.2 * limit * dt);
  const auto ramp = [](Eigen::Index k) { return std::clamp(double(k) / 20.0, 0.0, 1.0); };
  for (Eigen::Index k = k0 + 1; k < fast.q.rows(); ++k) {
    fast.q(k, 0) += sign * 0.03 * (ramp(k - k0) - ramp(k - k0 - 45));
    // the plan's tool moves with its q (the URDF chain's forward kinematics, not MuJoCo's)
    const Eigen::VectorXd q = fast.q.row(k).transpose(), q0 = plan.q.row(k).transpose();
    fast.tool.row(k) += (chain.pose(q, "gripper_grasping_frame").translation() -
                         chain.pose(q0, "gripper_grasping_frame").translation()).transpose();
  }
  const ExecutionResult over = free_servos.run(fast, c.demo.target), limited = held.run(fast, c.demo.target);
  EXPECT_EQ(over.speed_limited, "");
  // each way, 42 samples (0.01 s) at the limit and one short of it: 3 cm / (0.07 m/s x 0.01 s) = 42.9
  EXPECT_EQ(limited.speed_limited, "the controller held torso_lift_joint to its velocity limit 0.07 for 0.84 s in all, first at t = " +
                                       format_sig(plan.t(k0 + 1), 4) + " s");
  constexpr double kServoOvershoot = 1.15;  // the servo passes its held target's speed by this share (measured 1.09)
  EXPECT_GT(over.peak_joint_speed(0), 1.5 * limit);
  EXPECT_LT(limited.peak_joint_speed(0), kServoOvershoot * limit) << over.peak_joint_speed(0);

  // the held torso lags the plan by up to 3 cm - 0.2 s x 0.07 m/s = 1.6 cm, but follows its held
  // target as closely as it follows a feasible plan: tracking measures the servos against what
  // the controller gave them
  double lag = 0.0;
  for (Eigen::Index k = 0; k < fast.q.rows(); ++k) {
    lag = std::max(lag, (limited.executed_tool.values.row(k).head<3>() - fast.tool.row(k)).norm());
  }
  constexpr double kHeldLag = 0.03 - 0.2 * 0.07, kServoTracking = 0.005;  // [m]
  EXPECT_GT(lag, kHeldLag - kServoTracking);
  EXPECT_LT(limited.max_tracking_error, kServoTracking) << lag;
  EXPECT_LT(b.max_tracking_error, kServoTracking);
}

}  // namespace
}  // namespace furrow::sim
