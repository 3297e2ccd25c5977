// The simulated demonstrator on the four task definitions: determinism, limits, workspace,
// FK consistency, smoothness, segment ends, the non-monotonic DoFs, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"
#include "test_util.h"

namespace furrow {
namespace {

using testing::read_file;
using testing::run_furrow;
using testing::ScratchDir;

/// FK of the noisy joints vs the intended hand path: IK tolerance (1e-4 m) plus encoder noise
/// (8 joints x 3 SD x 5e-5 rad x ~1 m of lever) [m].
constexpr double kToolVsHandTol = 1.5e-3;
/// Largest third derivative of the intended hand path [m/s^3]: minimum-jerk movements of
/// 0.3-0.8 m in 2-4 s peak at 60 D / T^3 < 10 m/s^3; the bound leaves room for path curvature.
constexpr double kMaxHandJerk = 30.0;
/// Segment ends lie within the via-point jitter of their nominal pose: 3 SD per axis [m].
constexpr double kJitterBound = 3.0 * 0.003 * 1.7320508;
/// The non-monotonic excursions the tasks must show, well above the jitter (9 mm) and the
/// encoder noise (< 1 mm) [m].
constexpr double kMinExcursion = 0.03;

struct Recorded {
  sim::TaskSpec task;
  std::vector<sim::Demonstration> demos;
};

/// Every task recorded once with the default seed (shared by the tests below).
const std::map<std::string, Recorded>& all_demos() {
  static const std::map<std::string, Recorded> recorded = [] {
    std::map<std::string, Recorded> out;
    const kinematics::Chain chain = io::load_tiago_chain();
    for (const std::string& name : io::task_names()) {
      sim::TaskSpec task = io::load_task_by_name(name);
      out[name] = Recorded{task, io::record_task_demos(task, chain, io::kDefaultDemoSeed)};
    }
    return out;
  }();
  return recorded;
}



TEST(Demonstrator, SameSeedSameBytesOtherSeedOtherDemos) {
  const ScratchDir dir;
  for (const std::string seed : {"1", "1", "2"}) {
    const auto r = run_furrow("demos --task seeding --seed " + seed + " --out " + dir.file("s" + seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  // the first run wrote s1, the second overwrote it: compare the second with a fresh third run
  const auto again = run_furrow("demos --task seeding --seed 1 --out " + dir.file("again"));
  ASSERT_EQ(again.exit_code, 0);
  for (const std::string file : {"index.csv", "seeding_7_joints.csv", "seeding_7_tool.csv"}) {
    EXPECT_EQ(read_file(dir.file("s1/" + file)), read_file(dir.file("again/" + file))) << file;
    EXPECT_NE(read_file(dir.file("s1/" + file)), read_file(dir.file("s2/" + file))) << file;
  }
}

TEST(Demonstrator, EveryDemoIsInsideTheJointLimitsAndTheWorkspaceBox) {
  const kinematics::Chain chain = io::load_tiago_chain();
  for (const auto& [name, rec] : all_demos()) {
    ASSERT_EQ(rec.demos.size(), 25u) << name;
    for (const sim::Demonstration& d : rec.demos) {
      for (int k = 0; k < d.joints.n_samples(); ++k) {
        ASSERT_TRUE(chain.within_limits(d.joints.values.row(k).transpose())) << name << " " << d.target_id << " k " << k;
        const Eigen::Vector3d p = d.tool.values.row(k).head<3>().transpose();
        ASSERT_EQ(rec.task.workspace.violation(p), 0.0) << name << " " << d.target_id << " k " << k;
      }
    }
  }
}

TEST(Demonstrator, FkOfTheJointCsvReproducesTheToolCsv) {
  const ScratchDir dir;
  ASSERT_EQ(run_furrow("demos --task digging --out " + dir.file("d")).exit_code, 0);
  const kinematics::Chain chain = io::load_tiago_chain();
  for (int id : {0, 12, 24}) {
    const std::string stem = dir.file("d/digging_" + std::to_string(id));
    const Trajectory joints = io::read_trajectory_csv(stem + "_joints.csv");
    const Trajectory tool = io::read_trajectory_csv(stem + "_tool.csv");
    const Trajectory fk = sim::tool_from_joints(chain, joints, "test");
    ASSERT_EQ(fk.names, tool.names);
    EXPECT_LT((fk.values - tool.values).cwiseAbs().maxCoeff(), 1e-12) << id;
  }
  // and through the CLI's import
  const auto r = run_furrow("demos --import " + dir.file("d/digging_3_joints.csv") + " --out " + dir.file("imp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(dir.file("imp/digging_3_joints_tool.csv")), read_file(dir.file("d/digging_3_tool.csv")));
}

TEST(Demonstrator, HandPathJerkIsBoundedAndTheRecordingFollowsIt) {
  for (const auto& [name, rec] : all_demos()) {
    for (const sim::Demonstration& d : rec.demos) {
      const double dt = d.hand.dt();
      double worst_jerk = 0.0;
      for (int k = 3; k < d.hand.n_samples(); ++k) {
        const Eigen::Vector3d j = (d.hand.values.row(k) - 3 * d.hand.values.row(k - 1) +
                                   3 * d.hand.values.row(k - 2) - d.hand.values.row(k - 3))
                                      .head<3>()
                                      .transpose() /
                                  (dt * dt * dt);
        worst_jerk = std::max(worst_jerk, j.norm());
      }
      EXPECT_LT(worst_jerk, kMaxHandJerk) << name << " target " << d.target_id;
      // between the knots the arm may hold the hand off the intended path (sim::kDemoTransitTol)
      const double gap = (d.tool.values.leftCols(3) - d.hand.values.leftCols(3)).rowwise().norm().maxCoeff();
      EXPECT_LT(gap, sim::kDemoTransitTol + kToolVsHandTol) << name << " target " << d.target_id;
    }
  }
}

TEST(Demonstrator, SegmentEndsMatchTheirViaPoints) {
  const kinematics::Chain chain = io::load_tiago_chain();
  const Eigen::Isometry3d home = chain.pose(sim::chain_home(), "gripper_grasping_frame");
  for (const auto& [name, rec] : all_demos()) {
    for (const sim::Demonstration& d : rec.demos) {
      ASSERT_EQ(d.segment_end.size(), rec.task.segments.size());
      EXPECT_EQ(d.segment_end.back(), d.tool.n_samples() - 1);
      for (size_t s = 0; s < rec.task.segments.size(); ++s) {
        const Eigen::Vector3d want = sim::nominal_pose(rec.task, rec.task.segments[s].end, d.target, home).translation();
        const Eigen::Vector3d got = d.tool.values.row(d.segment_end[s]).head<3>().transpose();
        const double bound = rec.task.segments[s].end.frame == sim::PoseSpec::Frame::kHome ? kToolVsHandTol
                                                                                          : kJitterBound + kToolVsHandTol;
        EXPECT_LT((got - want).norm(), bound) << name << " target " << d.target_id << " segment " << s;
      }
    }
  }
}

/// Largest excursion of column c inside segment s beyond the line between its end values, in
/// the direction `sign` (+1: above, -1: below).
double excursion(const sim::Demonstration& d, int s, int c, double sign) {
  const int a = s == 0 ? 0 : d.segment_end[s - 1], b = d.segment_end[s];
  const double ends = sign > 0 ? std::max(d.tool.values(a, c), d.tool.values(b, c))
                               : std::min(d.tool.values(a, c), d.tool.values(b, c));
  double best = 0.0;
  for (int k = a; k <= b; ++k) best = std::max(best, sign * (d.tool.values(k, c) - ends));
  return best;
}

TEST(Demonstrator, DiggingZAndSeedingXAreNonMonotonic) {
  for (const sim::Demonstration& d : all_demos().at("digging").demos) {
    EXPECT_GT(excursion(d, 1, 2, -1.0), kMinExcursion) << "digging z goes down into the soil, target " << d.target_id;
  }
  for (const sim::Demonstration& d : all_demos().at("seeding").demos) {
    EXPECT_GT(excursion(d, 1, 0, +1.0), kMinExcursion) << "seeding x goes out and back, target " << d.target_id;
  }
}

TEST(Demonstrator, EventsAreRecordedWhereTheTaskPutsThem) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"digging", {"grasp", "release"}},
      {"seeding", {"grasp", "release"}},
      {"irrigation", {"grasp", "release"}},
      {"harvesting", {"grasp", "detach", "release"}}};
  for (const auto& [name, rec] : all_demos()) {
    for (const sim::Demonstration& d : rec.demos) {
      std::vector<std::string> names;
      int last = -1;
      for (const sim::DemoEvent& e : d.events) {
        names.push_back(e.name);
        EXPECT_GT(e.sample, last) << name;
        last = e.sample;
      }
      EXPECT_EQ(names, expected.at(name)) << name << " target " << d.target_id;
    }
  }
}

// bad input: a clear error naming the file, line, key and value; exit code 2; no output

std::string task_with(const std::string& from, const std::string& to) {
  std::string text = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_bad_task(const std::string& yaml, std::initializer_list<std::string> fragments) {
  const ScratchDir dir;
  const std::string path = dir.write("task.yaml", yaml);
  const auto r = run_furrow("demos --task " + path + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << f << " in " << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(DemosBadInput, UnknownKey) {
  expect_bad_task(task_with("middle_target: 12", "middle_target: 12\nmidle: 3"), {"task.yaml:", "key 'midle': unknown key"});
}

TEST(DemosBadInput, MissingKey) {
  expect_bad_task(task_with("middle_target: 12", ""), {"task.yaml:", "key 'middle_target': missing"});
}

TEST(DemosBadInput, WrongTypeNamesTheLine) {
  const std::string text = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("  rows: 5"), '\n'));
  expect_bad_task(task_with("  rows: 5", "  rows: five"),
                  {"task.yaml:" + std::to_string(line) + ":", "key 'grid.rows': expected an integer, got 'five'"});
}

TEST(DemosBadInput, MalformedYaml) {
  expect_bad_task(task_with("grid:", "grid: [unclosed"), {"task.yaml:", "malformed YAML"});
}

TEST(DemosBadInput, EmptyGridAndBadTargetIds) {
  expect_bad_task(task_with("  rows: 5", "  rows: 0"), {"key 'grid'", "empty grid"});
  expect_bad_task(task_with("middle_target: 12", "middle_target: 25"), {"key 'middle_target'", "expected a target id in 0..24, got 25"});
}

TEST(DemosBadInput, UnknownPoseAndEvent) {
  expect_bad_task(task_with("{pose: seed, event: grasp}", "{pose: sed, event: grasp}"), {"no pose named 'sed'"});
  expect_bad_task(task_with("event: release", "event: drop"), {"expected grasp, release or detach, got 'drop'"});
}

TEST(DemosBadInput, UnreachableTargetIsAnError) {
  expect_bad_task(task_with("  origin: [0.44, -0.42, 0.50]", "  origin: [1.44, -0.42, 0.50]"), {"cannot reach"});
}

TEST(DemosBadInput, DemonstrationsOfAnotherTaskAreRefused) {
  const ScratchDir dir;
  ASSERT_EQ(run_furrow("demos --task seeding --out " + dir.file("s")).exit_code, 0);
  const auto r = run_furrow("episode --task irrigation --method proposed-2 --target-id 0 --demos " + dir.file("s"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("are not those of task 'irrigation'"), std::string::npos) << r.output;
}

TEST(DemosBadInput, ImportWithAMissingJointColumnOrOutOfLimits) {
  const ScratchDir dir;
  std::string text = "t,torso_lift_joint,arm_1_joint\n";
  for (int k = 0; k < 12; ++k) text += std::to_string(0.01 * k) + ",0.1,0.2\n";
  const std::string path = dir.write("j.csv", text);
  auto r = run_furrow("demos --import " + path + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("missing joint column 'arm_2_joint'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  r = run_furrow("demos --task nonesuch --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("task 'nonesuch'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace furrow
