// Suite runner: determinism across jobs, shards and an interrupted-then-resumed run; session 1's
// derived rows; bad suite files.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace furrow {
namespace {

using testing::read_file;
using testing::run_furrow;
using testing::ScratchDir;

const char* kTinySuite = R"(suite: tiny
sessions: [2]
tasks: [seeding]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-1}
  - {method: proposed-2}
)";

TEST(Suite, EpisodesCsvIsTheSameForOneAndTwoJobsAndForThreeShardsMerged) {
  const ScratchDir dir;
  const std::string suite = dir.write("tiny.yaml", kTinySuite);
  ASSERT_EQ(run_furrow("run " + suite + " --jobs 1 --out " + dir.file("j1")).exit_code, 0);
  ASSERT_EQ(run_furrow("run " + suite + " --jobs 2 --out " + dir.file("j2")).exit_code, 0);
  const std::string one = read_file(dir.file("j1/episodes.csv"));
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 1 + 6);
  EXPECT_EQ(read_file(dir.file("j2/episodes.csv")), one);
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = dir.file("s" + std::to_string(i));
    ASSERT_EQ(run_furrow("run " + suite + " --shard " + std::to_string(i) + "/3 --out " + out).exit_code, 0);
    EXPECT_FALSE(std::filesystem::exists(out + "/episodes.csv")) << "a shard alone is not the suite";
    shards += " " + out;
  }
  ASSERT_EQ(run_furrow("merge" + shards + " --out " + dir.file("merged")).exit_code, 0);
  EXPECT_EQ(read_file(dir.file("merged/episodes.csv")), one);
}

TEST(Suite, AnInterruptedRunResumesToTheSameResult) {
  const ScratchDir dir;
  const std::string suite = dir.write("tiny.yaml", kTinySuite);
  ASSERT_EQ(run_furrow("run " + suite + " --out " + dir.file("full")).exit_code, 0);
  // keep two finished episodes and half of a third line, as a kill mid-write leaves it
  std::filesystem::create_directories(dir.file("cut"));
  const std::string journal = read_file(dir.file("full/journal.csv"));
  size_t second = journal.find('\n', journal.find('\n') + 1);
  dir.write("cut/journal.csv", journal.substr(0, second + 1) + journal.substr(second + 1, 12));
  EXPECT_EQ(run_furrow("run " + suite + " --out " + dir.file("cut")).exit_code, 2) << "refuses without --resume";
  const auto resumed = run_furrow("run " + suite + " --resume --out " + dir.file("cut"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran 4 episode(s)"), std::string::npos) << resumed.output;
  EXPECT_EQ(read_file(dir.file("cut/episodes.csv")), read_file(dir.file("full/episodes.csv")));
}

TEST(Suite, SessionTwoConventionalDbRowsAreSessionOneRowsAtMi) {
  const ScratchDir dir;
  const std::string suite = dir.write("s1.yaml", R"(suite: s1
sessions: [1, 2]
tasks: [irrigation]
targets: [0, 12]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-db}
)");
  const auto r = run_furrow("run " + suite + " --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
  const int m = summary.at("M_i").at("irrigation").at("no_guard");
  EXPECT_GE(m, 1);
  EXPECT_LE(m, 25);
  const std::string report = read_file(dir.file("out/report.md"));
  EXPECT_NE(report.find("| irrigation | 6 | " + std::to_string(m) + " |"), std::string::npos) << report;
  // every session-2 row is the session-1 row at k = M_i, but for its session
  const std::string csv = read_file(dir.file("out/episodes.csv"));
  for (int target : {0, 12}) {
    const std::string tail = "," + std::to_string(m) + ",0,1," + std::to_string(target) + ",";
    const size_t s1 = csv.find("\n1,irrigation,conventional-db" + tail);
    const size_t s2 = csv.find("\n2,irrigation,conventional-db" + tail);
    ASSERT_NE(s1, std::string::npos) << tail;
    ASSERT_NE(s2, std::string::npos) << tail;
    EXPECT_EQ(csv.substr(s1 + 2, csv.find('\n', s1 + 1) - s1 - 2), csv.substr(s2 + 2, csv.find('\n', s2 + 1) - s2 - 2));
  }
}

void expect_bad_suite(const std::string& yaml, const std::string& fragment) {
  const ScratchDir dir;
  const std::string suite = dir.write("bad.yaml", yaml);
  const auto r = run_furrow("run " + suite + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << fragment << " in " << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/episodes.csv")));
}

TEST(SuiteBadInput, UnknownKeyMissingTaskEmptyTargetsAndTooManyDemos) {
  const std::string base = kTinySuite;
  expect_bad_suite(base + "colour: blue\n", "key 'colour': unknown key");
  expect_bad_suite("suite: x\nsessions: [2]\ndemo_seeds: [1]\nworkspace_guard: [false]\nmethods: [{method: proposed-2}]\n",
                   "key 'tasks': missing");
  std::string empty = base;
  empty.replace(empty.find("targets: [0, 12, 24]"), 20, "targets: []");
  expect_bad_suite(empty, "key 'targets': expected a non-empty list");
  expect_bad_suite(base + "  - {method: conventional-db, db_size: 30}\n", "expected 1..25 demonstrations, got 30");
  std::string task = base;
  task.replace(task.find("[seeding]"), 9, "[weeding]");
  expect_bad_suite(task, "unknown task 'weeding'");
}

}  // namespace
}  // namespace furrow
