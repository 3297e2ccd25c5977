// The benchmark's reference: every recording the simulated demonstrator makes is clean (its
// replay succeeds), neighbouring targets' recordings use the same arm configuration, and no
// executed episode moves a joint faster than its URDF limit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/task_yaml.h"
#include "furrow/sim/arm_ik.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/sim/model.h"
#include "test_util.h"

namespace furrow {
namespace {

/// Neighbouring targets' recordings end each move within this much of each other on every joint
/// [rad]/[m]: the working posture's own step between neighbours (sim::kNeighbourJointStep) plus
/// what 6-7.5 cm of target and a few millimetres of jitter move the arm. An elbow or wrist
/// that flips branch moves a joint by 1.5-3 rad.
constexpr double kNeighbourDemoStep = 0.75;

struct Case {
  std::string task;
  std::uint64_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.task << " seed " << c.seed; }

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return info.param.task + "_seed" + std::to_string(info.param.seed);
}

class ReplayTest : public ::testing::TestWithParam<Case> {};

// Every target of every task, for demonstrators 1-3: the demonstrator replays each recording in
// the task's scene under the execution's own rules and throws, naming target, segment and
// contact, when one is not clean.
TEST_P(ReplayTest, EveryRecordingOfTheGridIsClean) {
  const sim::TaskSpec task = io::load_task_by_name(GetParam().task);
  const kinematics::Chain chain = io::load_tiago_chain();
  const sim::ModelPtr scene = sim::load_model(task.scene);
  sim::Demonstrator person(task, chain, scene);
  int clean = 0;
  for (int id = 0; id < task.n_targets(); ++id) {
    try {
      person.record(id, GetParam().seed);
      ++clean;
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_EQ(clean, task.n_targets());
}

INSTANTIATE_TEST_SUITE_P(TasksAndDemonstrators, ReplayTest,
                         ::testing::Values(Case{"digging", 1}, Case{"digging", 2}, Case{"digging", 3},
                                           Case{"seeding", 1}, Case{"seeding", 2}, Case{"seeding", 3},
                                           Case{"irrigation", 1}, Case{"irrigation", 2}, Case{"irrigation", 3},
                                           Case{"harvesting", 1}, Case{"harvesting", 2}, Case{"harvesting", 3}),
                         case_name);

class NeighbourTest : public ::testing::TestWithParam<std::string> {};

// Where the demonstrator chooses the arm's configuration, neighbouring targets get nearby ones:
// at the task's key pose (the working posture, carried over the grid) and at the end of every
// joint-space move (the unfold, the changes of grip). Between those the IK follows the hand path
// by warm start, continuously within each recording.
TEST_P(NeighbourTest, NeighbouringTargetsHoldTheArmAlikeWhereThePersonChoosesItsConfiguration) {
  const sim::TaskSpec task = io::load_task_by_name(GetParam());
  const std::vector<sim::Demonstration> demos = io::record_task_demos(task, io::load_tiago_chain(), 1);
  double worst = 0.0;
  const auto step = [](const sim::Demonstration& a, int ka, const sim::Demonstration& b, int kb) {
    return (a.joints.values.row(ka) - b.joints.values.row(kb)).cwiseAbs().maxCoeff();
  };
  for (int id = 0; id < task.n_targets(); ++id) {
    for (const int n : {id + 1, id + task.columns}) {
      if (n >= task.n_targets() || (n == id + 1 && n % task.columns == 0)) continue;
      const sim::Demonstration &a = demos[size_t(id)], &b = demos[size_t(n)];
      ASSERT_EQ(a.moves.size(), b.moves.size()) << "targets " << id << " and " << n << " are made of other moves";
      const double key = step(a, a.key_sample, b, b.key_sample);
      EXPECT_LE(key, kNeighbourDemoStep) << "targets " << id << " and " << n << ", at the key pose";
      worst = std::max(worst, key);
      for (size_t m = 0; m < a.moves.size(); ++m) {
        if (!a.moves[m].joint_space) continue;
        const double end = step(a, a.moves[m].last, b, b.moves[m].last);
        EXPECT_LE(end, kNeighbourDemoStep) << "targets " << id << " and " << n << ", end of joint-space move " << m;
        worst = std::max(worst, end);
      }
    }
  }
  std::printf("%s: neighbours hold the arm within %.3f of each other on every joint\n", GetParam().c_str(), worst);
}

INSTANTIATE_TEST_SUITE_P(Tasks, NeighbourTest, ::testing::Values("digging", "seeding", "irrigation", "harvesting"));

// Joints that are not the demonstrator's (a user's import) and collide: replaying them is an
// episode that fails with its reason, never an error or a crash.
TEST(Replay, CollidingImportedJointsAreAnEpisodeFailureWithItsReason) {
  const sim::TaskSpec task = io::load_task_by_name("seeding");
  const kinematics::Chain chain = io::load_tiago_chain();
  std::vector<sim::Demonstration> demos = io::record_task_demos(task, chain, 1);
  // swing the shoulder (arm_2) by 0.6 rad over seed_placing (raised cosine, well within its
  // speed limit): the hand goes down through the bed
  sim::Demonstration& d = demos[size_t(task.middle_target)];
  const int begin = d.segment_end[0] + 1, end = d.segment_end[1];
  for (int k = begin; k <= end; ++k) {
    const double s = double(k - begin) / double(end - begin);
    d.joints.values(k, 2) = std::max(chain.lower_limits()(2), d.joints.values(k, 2) - 0.6 * 0.5 * (1.0 - std::cos(2.0 * M_PI * s)));
  }
  d.tool = sim::tool_from_joints(chain, d.joints, "test");
  const sim::ModelPtr model = sim::load_model(task.scene);
  episode::EpisodeRunner runner(task, chain, demos, model);
  episode::EpisodeResult r;
  ASSERT_NO_THROW(r = runner.run(episode::MethodSpec(episode::kReplay), task.middle_target));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "collision") << r.detail;
  EXPECT_FALSE(r.contact.empty());
}

// The quick suite's episodes, every method: the peak executed joint speed stays within the URDF
// limits, up to what a servo overshoots its command by. The command never passes them: the IK
// keeps hand paths under sim::kPathSpeedShare of them, and the controller holds a faster plan to
// them (sim::Executor::hold_to_speed_limits). Where the IK catches up with a hand path it missed,
// joint after joint runs at that share, and the servos overshoot it (digging, interp-n/4,
// target 12: 1.049 of a limit, from a command at 0.8).
constexpr double kServoOvershoot = 1.15;  // as in tests/sim/executor_test.cc (measured there 1.09)

TEST(JointSpeed, NoExecutedEpisodeOfTheQuickSuiteExceedsAJointSpeedLimitBeyondTheServosOvershoot) {
  const testing::ScratchDir dir;
  const auto r = testing::run_furrow("run quick --jobs 2 --out " + dir.file("quick"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir.file("quick/episodes.csv"));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = io::split(line, ',');
  const size_t column = size_t(std::find(header.begin(), header.end(), "max_joint_speed_ratio") - header.begin());
  ASSERT_LT(column, header.size());
  int executed = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = io::split(line, ',');
    ASSERT_EQ(cells.size(), header.size()) << line;
    const double ratio = std::stod(cells[column]);
    if (std::isnan(ratio)) continue;  // not executed
    ++executed;
    EXPECT_LE(ratio, kServoOvershoot) << line;
  }
  EXPECT_GT(executed, 0);
}

}  // namespace
}  // namespace furrow
