// Suite runner: determinism across jobs, shards and an interrupted-then-resumed run (a cut
// journal, Ctrl-C); session 1's derived rows; session 3 on the plant; the schema of every output;
// `furrow report`; bad suite files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "furrow/io/csv.h"
#include "furrow/io/task_yaml.h"
#include "furrow/io/demos.h"
#include "furrow/sim/model.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/suite/suite.h"
#include "suite_results.h"  // report_markdown

#include "test_util.h"

namespace furrow {
namespace {

using testing::journal_episodes;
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

// The order shards split a suite in: a permutation of its episodes in which a task's episodes of
// one demonstrator are one run (session 3's harvesting with the lab's), and in it those at one
// target (the lab's, then the plant's) in the suite's session order; and the episodes that differ
// only in the workspace guard are neighbours.
TEST(Suite, ShardOrderKeepsATasksDemonstratorAndATargetTogetherAndGuardPairsNextToEachOther) {
  const suite::SuiteSpec paper = suite::load_suite("paper");
  const std::vector<suite::Episode> episodes = suite::enumerate(paper);
  const std::vector<long> order = suite::shard_order(paper, episodes);
  ASSERT_EQ(order.size(), episodes.size());
  std::vector<long> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], long(k)) << "not a permutation";

  // each group's first position and its size so far: a group is one run if first + size - 1 == k
  std::map<std::tuple<std::string, std::uint64_t>, std::pair<size_t, size_t>> demonstrator;
  std::map<std::tuple<std::string, std::uint64_t, bool, int>, std::pair<size_t, size_t>> target;
  const auto one_run = [](auto& groups, const auto& key, size_t k) {
    auto [it, fresh] = groups.try_emplace(key, k, 0);
    ++it->second.second;
    return std::make_pair(it->second.first + it->second.second - 1 == k, fresh);
  };
  for (size_t k = 0; k < order.size(); ++k) {
    const suite::Episode& e = episodes[size_t(order[k])];
    EXPECT_TRUE(one_run(demonstrator, std::make_tuple(e.task, e.seed), k).first) << e.task << " seed " << e.seed << " is split";
    const auto [run, fresh] = one_run(target, std::make_tuple(e.task, e.seed, e.session == 3, e.target), k);
    EXPECT_TRUE(run) << e.task << " seed " << e.seed << " target " << e.target << " is split";
    if (!fresh) {
      EXPECT_GE(e.session, episodes[size_t(order[k - 1])].session) << "position " << k;
    }
  }
  EXPECT_EQ(demonstrator.size(), paper.tasks.size() * paper.demo_seeds.size());
  EXPECT_EQ(target.size(), (paper.tasks.size() * 25 + 5) * paper.demo_seeds.size());  // 25 targets; 5 fruits

  ASSERT_EQ(paper.guards.size(), 2u);
  for (size_t k = 0; k < order.size(); k += 2) {
    const suite::Episode& a = episodes[size_t(order[k])];
    const suite::Episode& b = episodes[size_t(order[k + 1])];
    EXPECT_TRUE(a.session == b.session && a.task == b.task && a.seed == b.seed && a.target == b.target &&
                a.spec.column() == b.spec.column() && a.spec.db_size == b.spec.db_size &&
                a.spec.workspace_guard != b.spec.workspace_guard)
        << "positions " << k << " and " << k + 1 << ": episodes " << order[k] << " and " << order[k + 1];
  }
}

// Each shard checks (replays) every recording it uses, also those whose replay episode another
// shard runs: one that is not clean is taken again, and every shard must plan from the same take.
// Here the 6 episodes are replay then proposed-2 at targets 0, 12, 24 (proposed-2 plans from 0
// and 24), one target per shard: the shards replay 2 + 3 + 2 recordings, the whole run 3.
TEST(Suite, ShardsCheckEveryRecordingTheyUseAndMergeToTheWholeRun) {
  const ScratchDir dir;
  std::string text = kTinySuite;
  text.replace(text.find("  - {method: conventional-1}"), 28, "  - {method: replay}");
  const std::string suite = dir.write("replay.yaml", text);
  const auto checked = [&](const std::string& out) {
    return nlohmann::json::parse(read_file(out + "/manifest.json")).at("recordings_checked").get<int>();
  };
  ASSERT_EQ(run_furrow("run " + suite + " --out " + dir.file("whole")).exit_code, 0);
  EXPECT_EQ(checked(dir.file("whole")), 3);
  int over_shards = 0;
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = dir.file("s" + std::to_string(i));
    ASSERT_EQ(run_furrow("run " + suite + " --shard " + std::to_string(i) + "/3 --out " + out).exit_code, 0);
    over_shards += checked(out);
    shards += " " + out;
  }
  EXPECT_EQ(over_shards, 2 + 3 + 2);
  ASSERT_EQ(run_furrow("merge" + shards + " --out " + dir.file("merged")).exit_code, 0);
  EXPECT_EQ(read_file(dir.file("merged/episodes.csv")), read_file(dir.file("whole/episodes.csv")));
}

// A recording that is not clean is demonstrated again: irrigation's at target 72 of a 9 x 9 grid
// (a corner) for demonstrator 5 pours 2 mm off the soil at the bed's edge (sim::Demonstrator's
// first take), and its second take is clean. The suite takes it again (a notice, the manifest), its replay
// succeeds, and a shard that plans from it without running its replay (ProMP over the whole
// grid, at target 0) plans from the same take: the merged shards equal the whole run.
TEST(Suite, ARecordingThatIsNotCleanIsTakenAgainAndEveryShardPlansFromTheRetake) {
  const ScratchDir dir;
  const std::string suite = dir.write("retake.yaml", "suite: retake\nsessions: [2]\ntasks: [irrigation]\n"
                                                     "grid: {rows: 9, columns: 9}\ntargets: [0, 72]\ndemo_seeds: [5]\n"
                                                     "workspace_guard: [false]\nmethods:\n  - {method: replay}\n"
                                                     "  - {method: promp, db_size: 81}\n");
  // the two takes, by the demonstrator alone: the first is not clean, the second is
  const suite::SuiteSpec spec = suite::load_suite(suite);
  const sim::TaskSpec task = suite::suite_task("irrigation", spec);
  const kinematics::Chain chain = io::load_tiago_chain();
  const sim::ModelPtr scene = sim::load_model(task.scene);
  EXPECT_EQ(sim::Demonstrator(task, chain).record(72, 5).take, 0);
  try {
    sim::Demonstrator(task, chain, scene).record(72, 5);
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(sim::Demonstrator(task, chain, scene).record(72, 5).take, 1);
  EXPECT_EQ(sim::Demonstrator(task, chain, scene).record(0, 5).take, 0);

  const auto whole = run_furrow("run " + suite + " --out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_NE(whole.output.find("the demonstration at target 72 (demonstrator seed 5) is not clean: its replay fails (goal)"),
            std::string::npos) << whole.output;
  EXPECT_NE(whole.output.find("off the soil"), std::string::npos) << whole.output;
  EXPECT_NE(whole.output.find("; take 2 is clean\n"), std::string::npos) << whole.output;
  const nlohmann::json manifest = nlohmann::json::parse(read_file(dir.file("whole/manifest.json")));
  EXPECT_EQ(manifest.at("recordings_retaken"), 1);
  const std::string csv = read_file(dir.file("whole/episodes.csv"));
  int replays = 0;
  for (const std::string& line : io::split(csv, '\n')) {
    if (line.find(",irrigation,replay,") == std::string::npos) continue;
    EXPECT_TRUE(episode::parse_row(line, "episodes.csv").success) << "every recording's replay succeeds: " << line;
    ++replays;
  }
  EXPECT_EQ(replays, 2);
  std::string shards;
  for (int i = 1; i <= 2; ++i) {
    const std::string out = dir.file("s" + std::to_string(i));
    const auto r = run_furrow("run " + suite + " --shard " + std::to_string(i) + "/2 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(read_file(out + "/manifest.json")).at("recordings_retaken"), 1) << "shard " << i;
    shards += " " + out;
  }
  ASSERT_EQ(run_furrow("merge" + shards + " --out " + dir.file("merged")).exit_code, 0);
  EXPECT_EQ(read_file(dir.file("merged/episodes.csv")), csv);
}

// Only the first demonstrator's recordings stay in memory while the suite runs; a later one's
// are recorded again when its episodes start. Its rows must be those of a run of it alone.
TEST(Suite, ALaterDemonstratorsRowsAreThoseOfARunOfItAlone) {
  const ScratchDir dir;
  std::string two = kTinySuite;
  two.replace(two.find("demo_seeds: [1]"), 15, "demo_seeds: [1, 2]");
  std::string alone = kTinySuite;
  alone.replace(alone.find("demo_seeds: [1]"), 15, "demo_seeds: [2]");
  ASSERT_EQ(run_furrow("run " + dir.write("two.yaml", two) + " --render none --out " + dir.file("two")).exit_code, 0);
  ASSERT_EQ(run_furrow("run " + dir.write("alone.yaml", alone) + " --render none --out " + dir.file("alone")).exit_code, 0);
  const auto rows_of_seed_two = [](const std::string& csv) {
    std::string rows;
    for (const std::string& line : io::split(csv, '\n')) {
      if (!line.empty() && io::split(line, ',')[5] == "2") rows += line + "\n";
    }
    return rows;
  };
  const std::string expected = rows_of_seed_two(read_file(dir.file("alone/episodes.csv")));
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 6);
  EXPECT_EQ(rows_of_seed_two(read_file(dir.file("two/episodes.csv"))), expected);
}

TEST(Suite, AnInterruptedRunResumesToTheSameResult) {
  const ScratchDir dir;
  const std::string suite = dir.write("tiny.yaml", kTinySuite);
  ASSERT_EQ(run_furrow("run " + suite + " --out " + dir.file("full")).exit_code, 0);
  // keep the header, two finished episodes and half of a third line, as a kill mid-write leaves it
  std::filesystem::create_directories(dir.file("cut"));
  const std::string journal = read_file(dir.file("full/journal.csv"));
  size_t second = journal.find('\n', journal.find('\n', journal.find('\n') + 1) + 1);
  dir.write("cut/journal.csv", journal.substr(0, second + 1) + journal.substr(second + 1, 12));
  EXPECT_EQ(run_furrow("run " + suite + " --out " + dir.file("cut")).exit_code, 2) << "refuses without --resume";
  const auto resumed = run_furrow("run " + suite + " --resume --out " + dir.file("cut"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran 4 episode(s)"), std::string::npos) << resumed.output;
  EXPECT_EQ(read_file(dir.file("cut/episodes.csv")), read_file(dir.file("full/episodes.csv")));
}

/// Every output of a whole run has its documented fields (suite.h).
void expect_schema(const std::string& out, const nlohmann::json& summary) {
  const std::string csv = read_file(out + "/episodes.csv");
  const std::vector<std::string> lines = io::split(csv.substr(0, csv.size() - 1), '\n');
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines.front(), episode::csv_header());
  const size_t fields = io::split(episode::csv_header(), ',').size();
  for (const std::string& line : lines) EXPECT_EQ(io::split(line, ',').size(), fields) << line;
  for (const char* key : {"suite", "episodes", "episodes_run", "sessions", "wilcoxon_npe", "wilcoxon_hli", "max_npe"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  for (const auto& [session, tasks] : summary.at("sessions").items()) {
    for (const auto& [task, methods] : tasks.items()) {
      for (const auto& [method, g] : methods.items()) {
        for (const char* key : {"n", "sr", "paper_sr", "npe", "hli", "grasp_position_error",
                                "grasp_orientation_error", "dbt_minutes", "failures"}) {
          EXPECT_TRUE(g.contains(key)) << session << "/" << task << "/" << method << ": " << key;
        }
        EXPECT_TRUE(g.at("npe").contains("mean") && g.at("npe").contains("sd"));
      }
    }
  }
  for (const auto& [task, by_guard] : summary.at("wilcoxon_npe").items()) {
    for (const auto& [guard, pairs] : by_guard.items()) {
      for (const auto& [pair, w] : pairs.items()) {
        for (const char* key : {"p", "n", "method", "bonferroni_threshold", "significant"}) {
          EXPECT_TRUE(w.contains(key)) << pair << ": " << key;
        }
      }
    }
  }
  const nlohmann::json manifest = nlohmann::json::parse(read_file(out + "/manifest.json"));
  for (const char* key : {"suite", "demo_seeds", "git_revision", "versions", "machine", "gl_renderer", "wall_time_s",
                          "episodes_per_second", "peak_memory_mb"}) {
    EXPECT_TRUE(manifest.contains(key)) << key;
  }
  EXPECT_TRUE(manifest.at("versions").contains("mujoco"));
  // report.md links only to plots that exist, and each is a PNG
  const std::string report = read_file(out + "/report.md");
  size_t at = 0, links = 0;
  while ((at = report.find("](plots/", at)) != std::string::npos) {
    const std::string png = report.substr(at + 2, report.find(')', at) - at - 2);
    EXPECT_EQ(read_file(out + "/" + png).substr(1, 3), "PNG") << png;
    ++links;
    ++at;
  }
  EXPECT_GE(links, 1u) << report;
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
  expect_schema(dir.file("out"), summary);
  const int m = summary.at("M_i").at("irrigation").at("no_guard").at("1");  // per demonstrator seed
  EXPECT_GE(m, 1);
  EXPECT_LE(m, 25);
  const std::string report = read_file(dir.file("out/report.md"));
  EXPECT_NE(report.find("| irrigation | 6 | " + std::to_string(m) + " |"), std::string::npos) << report;
  // rendered nothing (the suite's default): the run and the report say how to
  EXPECT_NE(r.output.find("renders: none; draw a sample of the episodes with: furrow run " + suite + " --resume --out " +
                          dir.file("out") + " --render sample"),
            std::string::npos)
      << r.output;
  EXPECT_NE(report.find("- renders: none in this run. `furrow run s1 --resume --out DIR --render sample`"),
            std::string::npos)
      << report;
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

TEST(Suite, SessionThreeRunsOnThePlantAtItsFiveFruits) {
  const ScratchDir dir;
  const std::string suite = dir.write("plant.yaml", R"(suite: plant
sessions: [3]
tasks: [harvesting]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: proposed-2}
)");
  const auto r = run_furrow("run " + suite + " --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the fruits of models/scenes/harvesting_plant.xml, in order
  const double fruits[5][3] = {{0.68, -0.26, 0.72}, {0.66, -0.12, 0.76}, {0.70, -0.38, 0.88},
                               {0.68, -0.14, 0.96}, {0.70, -0.28, 0.98}};
  const std::string csv = read_file(dir.file("out/episodes.csv"));
  const std::vector<std::string> lines = io::split(csv.substr(0, csv.size() - 1), '\n');
  ASSERT_EQ(lines.size(), 1u + 5u);
  for (int f = 0; f < 5; ++f) {
    const std::vector<std::string> c = io::split(lines[size_t(f) + 1], ',');
    EXPECT_EQ(c[0], "3");
    EXPECT_EQ(c[1], "harvesting");
    EXPECT_EQ(c[6], std::to_string(f));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(std::stod(c[size_t(7 + a)]), fruits[f][a], 1e-12) << "fruit " << f;
  }
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
  const nlohmann::json& g = summary.at("sessions").at("3").at("harvesting").at("proposed-2");
  EXPECT_EQ(g.at("n"), 5);
  EXPECT_NE(read_file(dir.file("out/report.md")).find("## Session 3: harvesting on the plant"), std::string::npos);

  // it checks the recordings it stands on: the demonstrator's at the five fruits, on the plant,
  // and the two of the lab proposed-2 plans from (targets 0 and 24), in the lab, as the episode
  // command does; each row is that command's episode (another code path)
  const nlohmann::json manifest = nlohmann::json::parse(read_file(dir.file("out/manifest.json")));
  EXPECT_EQ(manifest.at("recordings_checked"), 5 + 2);
  for (int f = 0; f < 5; ++f) {
    const episode::EpisodeRow row = episode::parse_row(lines[size_t(f) + 1], "episodes.csv");
    const auto one = run_furrow("episode --json --plant --task harvesting --method proposed-2 --target-id " + std::to_string(f));
    ASSERT_EQ(one.exit_code, 0) << one.output;
    const nlohmann::json e = nlohmann::json::parse(one.output);
    EXPECT_EQ(row.success, e.at("success").get<bool>()) << "fruit " << f;
    EXPECT_EQ(row.reason, e.at("reason").get<std::string>()) << "fruit " << f;
    for (const auto& [column, value] : {std::pair{"npe", row.npe}, {"exec_key_position_error", row.exec_key_position_error}}) {
      const nlohmann::json& v = e.at(column);  // null: not measured (NaN in the row)
      EXPECT_TRUE(v.is_null() ? std::isnan(value) : value == v.get<double>()) << column << " at fruit " << f << ": " << value << " in the row, " << v << " from the episode";
    }
  }
}

TEST(Suite, CtrlCKeepsWhatFinishedAndResumeCompletesTheSameResult) {
  const ScratchDir dir;
  const std::string suite = dir.write("tiny.yaml", kTinySuite);
  ASSERT_EQ(run_furrow("run " + suite + " --jobs 1 --out " + dir.file("full")).exit_code, 0);
  const pid_t pid = testing::spawn_furrow({"run", suite, "--jobs", "1", "--out", dir.file("cut")}, dir.file("log"));
  ASSERT_GT(pid, 0);
  // interrupt once the first episode is journaled
  constexpr double kTimeoutS = 120.0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kTimeoutS);
  while (journal_episodes(read_file(dir.file("cut/journal.csv"))) < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGINT);
  const int status = testing::wait_or_kill(pid, kTimeoutS);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(dir.file("log"));
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_file(dir.file("log"));
  const long kept = journal_episodes(read_file(dir.file("cut/journal.csv")));
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 6) << "Ctrl-C came after the first episode: the rest must not have run";
  EXPECT_FALSE(std::filesystem::exists(dir.file("cut/episodes.csv")));
  const auto resumed = run_furrow("run " + suite + " --resume --out " + dir.file("cut"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran " + std::to_string(6 - kept) + " episode(s)"), std::string::npos) << resumed.output;
  EXPECT_EQ(read_file(dir.file("cut/episodes.csv")), read_file(dir.file("full/episodes.csv")));
}

TEST(Suite, ReportRewritesTheResultsOfAFinishedRunAndRefusesAnUnfinishedOne) {
  const ScratchDir dir;
  const std::string suite = dir.write("tiny.yaml", kTinySuite);
  const auto r = run_furrow("run " + suite + " --seed 2 --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("episodes, "), std::string::npos) << "progress lines: " << r.output;
  const std::string csv = read_file(dir.file("out/episodes.csv"));
  EXPECT_NE(csv.find("\n2,seeding,proposed-2,0,0,2,12,"), std::string::npos) << "--seed 2 is the demo_seed: " << csv;
  const std::string summary = read_file(dir.file("out/summary.json"));
  std::filesystem::remove(dir.file("out/summary.json"));
  std::filesystem::remove(dir.file("out/episodes.csv"));
  const auto again = run_furrow("report " + dir.file("out"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_file(dir.file("out/summary.json")), summary);
  EXPECT_EQ(read_file(dir.file("out/episodes.csv")), csv);
  // a shard alone is not a finished run
  ASSERT_EQ(run_furrow("run " + suite + " --shard 1/2 --out " + dir.file("half")).exit_code, 0);
  const auto refused = run_furrow("report " + dir.file("half"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("holds 3 of the suite's 6 episodes"), std::string::npos) << refused.output;
}

void expect_bad_suite(const std::string& yaml, const std::string& fragment);  // below

TEST(Suite, AGridOfItsOwnKeepsTheTaskGridsCornersAndMiddle) {
  const ScratchDir dir;
  const std::string suite = dir.write("grid7.yaml", R"(suite: grid7
sessions: [1, 2]
tasks: [irrigation]
targets: [0, 24, 48]
grid: {rows: 7, columns: 7}
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-db}
  - {method: proposed-2}
)");
  const auto r = run_furrow("run " + suite + " --render none --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // irrigation's 5 x 5 grid (models/tasks/irrigation.yaml): x 0.44 .. 0.68, y -0.42 .. -0.18;
  // a 7 x 7 grid of the same extent has its corners there and its middle (24) at the centre
  constexpr double kTol = 1e-12;
  const double expected[3][2] = {{0.44, -0.42}, {0.56, -0.30}, {0.68, -0.18}};
  const std::string csv = read_file(dir.file("out/episodes.csv"));
  const std::vector<std::string> lines = io::split(csv.substr(0, csv.size() - 1), '\n');
  long session_one = 0;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = io::split(lines[i], ',');
    if (c[0] == "1") ++session_one;
    if (c[0] != "2" || c[2] != "proposed-2") continue;
    const int which = std::stoi(c[6]) / 24;
    EXPECT_NEAR(std::stod(c[7]), expected[which][0], kTol) << lines[i];
    EXPECT_NEAR(std::stod(c[8]), expected[which][1], kTol) << lines[i];
  }
  EXPECT_EQ(session_one, 49 * 3) << "session 1 runs k = 1..49 at each target";
  expect_bad_suite(R"(suite: g
sessions: [2]
tasks: [seeding]
grid: {rows: 6}
demo_seeds: [1]
workspace_guard: [false]
methods: [{method: proposed-2}]
)", "key 'grid.rows': expected an odd number 3..101 (the grid has a middle), got 6");
  expect_bad_suite(R"(suite: g
sessions: [2]
tasks: [seeding]
grid: {extent: 3}
demo_seeds: [1]
workspace_guard: [false]
methods: [{method: proposed-2}]
)", "lies outside the task's workspace box");
}

// `fit:` in a suite: every task's DMPs fitted by least squares (sim::TaskSpec::fit). An explicit
// `fit: lwr` runs the default's episodes; `fit: ls` plans other moves, and each of its rows is
// what `furrow episode --fit ls` gives for that episode on its own (another code path: one
// episode, its demonstrations recorded there). A task file's `fit:` is read, and the suite's
// overrides it. report.md says which tasks were fitted by least squares, whichever file said so.
TEST(Suite, ASuitesFitIsEveryTasksAndMatchesOneEpisodeWithFit) {
  const ScratchDir dir;
  const auto rows_of = [&](const std::string& fit) {
    std::string text = kTinySuite;
    if (!fit.empty()) text += "fit: " + fit + "\n";
    const std::string out = dir.file("out-" + (fit.empty() ? std::string("default") : fit));
    const auto r = run_furrow("run " + dir.write("tiny-" + fit + ".yaml", text) + " --render none --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const bool said = read_file(out + "/report.md").find("fitted by ridge least squares (`fit: ls`)") != std::string::npos;
    EXPECT_EQ(said, fit == "ls") << "report.md says how the DMPs were fitted";
    const std::string csv = read_file(out + "/episodes.csv");
    return io::split(csv.substr(0, csv.empty() ? 0 : csv.size() - 1), '\n');
  };
  const std::vector<std::string> lwr = rows_of(""), explicit_lwr = rows_of("lwr"), ls = rows_of("ls");
  ASSERT_EQ(lwr.size(), 1u + 6u);
  EXPECT_EQ(explicit_lwr, lwr);
  ASSERT_EQ(ls.size(), lwr.size());
  constexpr int kNpe = 13;  // episodes.csv's npe column
  for (size_t i = 1; i < ls.size(); ++i) {
    const std::vector<std::string> a = io::split(lwr[i], ','), b = io::split(ls[i], ',');
    ASSERT_EQ(a[2], b[2]);  // the same episode, in the same order
    ASSERT_EQ(a[6], b[6]);
    EXPECT_NE(a[kNpe], b[kNpe]) << "the least-squares fit plans another move: " << ls[i];
    const auto one = run_furrow("episode --task seeding --method " + b[2] + " --target-id " + b[6] + " --fit ls --json");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    EXPECT_EQ(nlohmann::json::parse(one.output).at("npe").get<double>(), std::stod(b[kNpe])) << ls[i];
  }
  // the task file's fit, and the suite's over it
  std::string task = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  EXPECT_EQ(io::load_task(dir.write("seeding-lwr.yaml", task)).fit, dmp::FitMethod::kLwr);
  const std::string ls_task = dir.write("seeding-ls.yaml", task + "fit: ls\n");
  EXPECT_EQ(io::load_task(ls_task).fit, dmp::FitMethod::kLeastSquares);
  suite::SuiteSpec spec = suite::load_suite(dir.write("s.yaml", std::string(kTinySuite) + "fit: lwr\n"));
  spec.task_files = {{"seeding", ls_task}};  // as a suite's own task file
  EXPECT_EQ(suite::suite_task("seeding", spec).fit, dmp::FitMethod::kLwr);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir.file("out-default/summary.json")));
  const auto report_says_ls = [&] {
    return suite::detail::report_markdown(spec, summary, {}, "").find("fitted by ridge least squares") != std::string::npos;
  };
  EXPECT_FALSE(report_says_ls()) << "the suite's fit: lwr";
  spec.fit.reset();
  EXPECT_EQ(suite::suite_task("seeding", spec).fit, dmp::FitMethod::kLeastSquares);
  EXPECT_TRUE(report_says_ls()) << "the task file's fit: ls, which a suite runs when it sets none";
}

// A task's name is the task of models/tasks, whatever the folder furrow runs in holds: here a
// folder `seeding` (demos written with --out seeding) and a file `digging` that is not a task.
// A path is still a path.
TEST(Suite, ATaskNameIsTheModelsTaskWhateverTheWorkingFolderHolds) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.file("seeding"));
  dir.write("digging", "task: [not a task\n");
  const std::string episode = " episode --method replay --target-id 0 --json --task ";
  const auto here = testing::run_command("cd " + dir.file("") + " && " + FURROW_BIN + episode + "seeding");
  const auto elsewhere = run_furrow(episode + "seeding");
  ASSERT_EQ(here.exit_code, 0) << here.output;
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.output;
  nlohmann::json a = nlohmann::json::parse(here.output), b = nlohmann::json::parse(elsewhere.output);
  a.erase("time_ms");
  b.erase("time_ms");
  EXPECT_EQ(a, b) << "the same episode: models/tasks/seeding.yaml's";
  const auto digging = testing::run_command("cd " + dir.file("") + " && " + FURROW_BIN + episode + "digging");
  EXPECT_EQ(digging.exit_code, 0) << digging.output;
  const auto path = testing::run_command("cd " + dir.file("") + " && " + FURROW_BIN + episode + "./digging");
  EXPECT_EQ(path.exit_code, 2) << path.output;
  EXPECT_NE(path.output.find("./digging:2: malformed YAML"), std::string::npos) << path.output;
}

// A researcher's own task in a suite: a task file in the suite's folder (models' seeding under
// another name, so that its demonstrator draws demonstrations of its own) runs as `furrow episode
// --task FILE` runs it (two code paths: the suite's runners and the episode command), and the
// results keep a copy of it: with the lab's folder gone, the shards resume, merge and report alone.
TEST(Suite, ATaskFileOfOnesOwnRunsAsTheEpisodeCommandRunsItAndTheResultsKeepACopy) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.file("lab/tasks"));
  std::string task = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  const size_t name_at = task.find("\ntask: seeding\n");
  ASSERT_NE(name_at, std::string::npos);
  task.replace(name_at, 15, "\ntask: sowing\n");
  const std::string task_file = dir.write("lab/tasks/sowing.yaml", task);
  const std::string suite = dir.write("lab/own.yaml", "suite: own\nsessions: [2]\ntasks: [tasks/sowing.yaml, digging]\n"
                                                      "targets: [12]\ndemo_seeds: [1]\nworkspace_guard: [false]\n"
                                                      "methods:\n  - {method: replay}\n  - {method: proposed-2}\n");
  for (const char* shard : {"1", "2"}) {
    const auto r = run_furrow("run " + suite + " --shard " + shard + "/2 --out " + dir.file(std::string("s") + shard));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  // the copy is the file, and the results' suite.yaml names it
  EXPECT_EQ(read_file(dir.file("s1/tasks/sowing/sowing.yaml")), task);
  EXPECT_NE(read_file(dir.file("s1/suite.yaml")).find("tasks: [tasks/sowing/sowing.yaml, digging]"), std::string::npos);
  std::filesystem::rename(dir.file("lab"), dir.file("gone"));
  const auto resumed = run_furrow("run " + dir.file("s2/suite.yaml") + " --shard 2/2 --resume --out " + dir.file("s2"));
  ASSERT_EQ(resumed.exit_code, 0) << "the copy is the run's task: " << resumed.output;
  const auto merged = run_furrow("merge " + dir.file("s1") + " " + dir.file("s2") + " --out " + dir.file("all"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(read_file(dir.file("all/tasks/sowing/sowing.yaml")), task);
  const std::string csv = read_file(dir.file("all/episodes.csv"));
  EXPECT_NE(csv.find("\n2,sowing,replay,0,0,1,12,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,digging,proposed-2,0,0,1,12,"), std::string::npos) << csv;
  std::filesystem::remove(dir.file("all/episodes.csv"));
  const auto report = run_furrow("report " + dir.file("all"));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_EQ(read_file(dir.file("all/episodes.csv")), csv);
  std::filesystem::rename(dir.file("gone"), dir.file("lab"));
  int compared = 0;
  for (const std::string& line : io::split(csv, '\n')) {
    if (line.rfind("2,sowing,", 0) != 0) continue;
    const episode::EpisodeRow row = episode::parse_row(line, "episodes.csv");
    const auto one = run_furrow("episode --json --target-id 12 --method " + row.method + " --task " + task_file);
    ASSERT_EQ(one.exit_code, 0) << one.output;
    const nlohmann::json e = nlohmann::json::parse(one.output);
    EXPECT_EQ(e.at("task"), "sowing");
    EXPECT_EQ(row.success, e.at("success").get<bool>()) << row.method;
    EXPECT_EQ(row.reason, e.at("reason").get<std::string>()) << row.method;
    EXPECT_EQ(row.detail, episode::csv_text(e.at("detail").get<std::string>())) << row.method;
    EXPECT_EQ(row.npe, e.at("npe").get<double>()) << row.method;
    EXPECT_EQ(row.exec_key_position_error, e.at("exec_key_position_error").get<double>()) << row.method;
    ++compared;
  }
  EXPECT_EQ(compared, 2) << "replay and proposed-2 at target 12: " << csv;
}

// A suite's own task file: inside the suite's folder, a plain file, named otherwise than
// models/tasks' own, and a valid task (its errors name the task file); a scene of its own reads
// nothing outside that folder.
TEST(Suite, ATaskFileOfOnesOwnStaysInTheSuitesFolderAndKeepsANameOfItsOwn) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.file("lab"));
  const std::string seeding = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  dir.write("lab/seeding.yaml", seeding);
  dir.write("outside.yaml", seeding);
  dir.write("lab/broken.yaml", "task: broken\nscene: [\n");
  std::filesystem::create_symlink(dir.file("outside.yaml"), dir.file("lab/link.yaml"));
  ASSERT_EQ(::mkfifo(dir.file("lab/fifo.yaml").c_str(), 0600), 0);
  // a scene of one's own that includes furrow's robot by a relative path: its results' copy, in
  // another folder, could not reach it
  const std::string body = std::string(FURROW_MODEL_DIR) + "/tiago/tiago_body.xml";
  std::string scene = read_file(std::string(FURROW_MODEL_DIR) + "/scenes/seeding.xml");
  scene.replace(scene.find("../tiago/tiago_body.xml\""), 24, std::filesystem::relative(body, dir.file("lab")).string() + "\"");
  dir.write("lab/bed.xml", scene);
  std::string bed = seeding;
  bed.replace(bed.find("task: seeding"), 13, "task: bed").replace(bed.find("scene: scenes/seeding.xml"), 25, "scene: bed.xml");
  dir.write("lab/bed.yaml", bed);
  const std::string head = "suite: own\nsessions: [2]\ntargets: [12]\ndemo_seeds: [1]\nworkspace_guard: [false]\n"
                           "methods:\n  - {method: replay}\ntasks: [";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"seeding.yaml", "key 'tasks': the task file 'seeding.yaml' is named 'seeding', a task of models/tasks/"},
      {"none/sowing.yaml", "key 'tasks': no such task file '" + dir.file("lab/none/sowing.yaml") + "'"},
      {"../outside.yaml", "key 'tasks': '../outside.yaml' leaves the suite file's folder"},
      {dir.file("outside.yaml"), "key 'tasks': '" + dir.file("outside.yaml") + "' leaves the suite file's folder"},
      {"link.yaml", "key 'tasks': 'link.yaml' leaves the suite file's folder"},
      {"fifo.yaml", "key 'tasks': 'fifo.yaml' is not a plain file"},
      {"broken.yaml", "lab/broken.yaml:3: malformed YAML"},
      {"bed.yaml", body + ": read by task bed's scene " + dir.file("lab/bed.xml") + ", outside the task file's folder"},
      {"sowing", "key 'tasks': unknown task 'sowing' (a task of models/tasks/, or a task file's path ending in .yaml)"}};
  for (const auto& [entry, fragment] : cases) {
    const std::string suite = dir.write("lab/own.yaml", head + entry + "]\n");
    const auto r = run_furrow("run " + suite + " --out " + dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << entry << ": " << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << fragment << " in " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << entry;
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

// A method in Python beside the built-in ones: examples/methods/nearest_demo.py replays the
// nearest listed demonstration, so at a listed demonstration's own target its row is replay's row
// in every column but the method's name (two code paths: the recording executed in-process, and
// its joints through REQUEST.json, a Python program and PLAN.csv). A program that fails gives
// method-error rows, and the suite goes on.
TEST(Suite, AnExternalMethodRunsBesideTheBuiltInOnesAndItsFailuresAreEpisodes) {
  const ScratchDir dir;
  const std::string script = std::string(FURROW_SOURCE_DIR) + "/examples/methods/nearest_demo.py";
  const std::string failing = dir.write("failing.py", "import sys\nsys.exit('no plan today')\n");
  const std::string suite = dir.write("ext.yaml", "suite: ext\nsessions: [2]\ntasks: [seeding]\ntargets: [0, 12]\n"
                                                  "demo_seeds: [1]\nworkspace_guard: [false]\nmethods:\n"
                                                  "  - {method: replay}\n"
                                                  "  - {method: external, name: nearest, command: [python3, " + script +
                                                  "], demos: [0, 12, 24]}\n"
                                                  "  - {method: external, name: broken, command: [python3, " + failing +
                                                  "], demos: [0], timeout_s: 10}\n");
  // a suite's programs run only with the user's consent: without it, exit 2 before anything is written
  const auto refused = run_furrow("run " + suite + " --out " + dir.file("refused"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("external method 'nearest' runs the program 'python3': a suite's programs run only with "
                                "--allow-external"), std::string::npos) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("refused")));
  const auto r = run_furrow("run " + suite + " --allow-external --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the first method-error of each method is said, with the program's last stderr line
  const size_t said = r.output.find("furrow: broken (seeding, target ");
  ASSERT_NE(said, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("): method-error: 'python3' exited with status 1 (stderr: no plan today)\n", said),
            r.output.find(')', said)) << r.output;
  EXPECT_EQ(r.output.find("furrow: broken (", said + 1), std::string::npos) << "said once: " << r.output;
  const std::vector<std::string> rows = io::split(read_file(dir.file("out/episodes.csv")), '\n');
  std::map<std::string, std::map<std::string, std::string>> by_method;  // method -> target -> the row without its method
  for (size_t i = 1; i < rows.size(); ++i) {
    std::vector<std::string> cells = io::split(rows[i], ',');
    if (cells.size() < 7) continue;
    const std::string method = cells[2], target = cells[6];
    cells[2].clear();
    std::string rest;
    for (const std::string& c : cells) rest += c + ",";
    by_method[method][target] = rest;
  }
  ASSERT_EQ(by_method["nearest"].size(), 2u);
  for (const auto& [target, row] : by_method["replay"]) EXPECT_EQ(by_method["nearest"][target], row) << "target " << target;
  ASSERT_EQ(by_method["broken"].size(), 2u);
  for (const auto& [target, row] : by_method["broken"]) {
    EXPECT_NE(row.find(",method-error,"), std::string::npos) << row;
    // the detail column keeps what the program said
    EXPECT_NE(row.find(",'python3' exited with status 1 (stderr: no plan today),"), std::string::npos) << row;
  }
  // the journal's rows are the suite's episodes: the report is written again (and runs no program)
  const auto report = run_furrow("report " + dir.file("out"));
  EXPECT_EQ(report.exit_code, 0) << report.output;
  // DBT counts the demonstrations it was given (5 minutes each by default)
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
  EXPECT_EQ(summary.at("sessions").at("2").at("seeding").at("nearest").at("dbt_minutes"), 3 * 5.0);
  EXPECT_EQ(summary.at("sessions").at("2").at("seeding").at("broken").at("dbt_minutes"), 1 * 5.0);
}

TEST(SuiteBadInput, AnExternalMethodWithAMissingCommandOrDemosOffTheGrid) {
  const std::string base = kTinySuite;
  expect_bad_suite(base + "  - {method: external, name: x, command: [no-such-program-here], demos: [0]}\n",
                   "command: 'no-such-program-here' not found");
  expect_bad_suite(base + "  - {method: external, name: x, command: [python3], demos: [25]}\n",
                   "expected a target id in 0..24, got 25");
  expect_bad_suite(base + "  - {method: external, name: proposed-2, command: [python3], demos: [0]}\n",
                   "is the id of a built-in method");
  expect_bad_suite(base + "  - {method: external, name: x, command: [python3], demos: [0], shell: yes}\n",
                   "unknown key");
  expect_bad_suite(base + "  - {method: promp, db_size: 1}\n", "promp: db_size 1 must be in 2..25");
  expect_bad_suite(base + "  - {method: nearest}\n", "expected one of replay, external, conventional-1");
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
  std::string session = base;
  session.replace(session.find("sessions: [2]"), 13, "sessions: [4]");
  expect_bad_suite(session, "key 'sessions': expected 1, 2 or 3, got 4");
  expect_bad_suite(base + "render: sometimes\n", "key 'render': expected none, failures, sample or all, got 'sometimes'");
}

}  // namespace
}  // namespace furrow
