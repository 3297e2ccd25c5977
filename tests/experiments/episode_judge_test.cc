// The failure order of an episode before execution (episode_judge.h): each reason wins over the
// ones after it, and the guard turns leaving the workspace from a failure into a measurement.
#include "furrow/episode/episode_judge.h"

#include <gtest/gtest.h>

namespace furrow::episode {
namespace {

/// A plan that fails every check before execution.
TaskPlan failing_everything() {
  TaskPlan p;
  p.method_error = "my-method: exited with status 1: boom";
  p.degenerate = "dof z has g == y0";
  p.paper_success = false;
  p.max_workspace_violation = 0.0123456;
  p.ik_reason = "joint-limit";
  p.ik_detail = "arm_4 pinned";
  return p;
}

TEST(EpisodeJudge, EachFailureWinsOverTheOnesAfterIt) {
  TaskPlan p = failing_everything();
  EXPECT_EQ(judge_plan(p, false).reason, "method-error");
  EXPECT_EQ(judge_plan(p, false).detail, p.method_error);
  EXPECT_FALSE(has_samples(p));
  p.method_error.clear();
  EXPECT_EQ(judge_plan(p, false).reason, "degenerate");
  EXPECT_FALSE(has_samples(p));
  p.degenerate.clear();
  EXPECT_TRUE(has_samples(p));
  EXPECT_EQ(judge_plan(p, false).reason, "workspace");
  EXPECT_EQ(judge_plan(p, false).detail, "the plan leaves the workspace box by 0.01235 m");
  EXPECT_EQ(judge_plan(p, true).reason, "joint-limit") << "the guard clamped the plan: ik comes next";
  p.paper_success = true;
  EXPECT_EQ(judge_plan(p, false).reason, "joint-limit");
  EXPECT_EQ(judge_plan(p, false).detail, "arm_4 pinned");
  p.ik_reason.clear();
  EXPECT_TRUE(judge_plan(p, false).success()) << "nothing left to fail before execution";
}

TEST(EpisodeJudge, TheExecutionsVerdictFollowsItsOwnOrder) {
  sim::ExecutionResult e;
  e.goal_met = true;
  EXPECT_TRUE(sim::judge(e).success());
  e.max_tracking_error = 2 * sim::kTrackingTol;
  EXPECT_EQ(sim::judge(e).reason, "tracking");
  e.unstable = true;
  EXPECT_EQ(sim::judge(e).reason, "unstable");
}

}  // namespace
}  // namespace furrow::episode
