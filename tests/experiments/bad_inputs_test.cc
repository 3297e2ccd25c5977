// Bad input, tried for real: every case of tests/bad_inputs/cases.yaml runs the furrow binary (or
// load_probe, for a URDF) on a malformed or hostile file or argument (after its setup: a run to
// resume, a journal to damage, shards to merge, a symbolic link) and must exit with code 2, print
// a short message holding every expected fragment (the file, the field, the value), change no
// file in or beside its output folder, and run no injected command. Then the targets a planner cannot serve (outside the reachable
// workspace, NaN) and a demonstration whose start equals its goal: failed episodes with a
// reason, never a crash.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/task_yaml.h"
#include "furrow/sim/model.h"
#include "test_util.h"

namespace furrow {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_furrow;
using testing::ScratchDir;

const std::string kCorpus = std::string(FURROW_TESTDATA_DIR) + "/../bad_inputs";
constexpr int kBadInput = 2;
constexpr size_t kMaxMessageLines = 2;  // a message (CLI11 adds "Run with --help"), not a trace

struct Case {
  std::string name;                   ///< unique, [a-z0-9_]
  std::string kind;                   ///< csv, demos, dmp, task, suite, urdf, mjcf, cli, inject, path, ...
  std::string input;                  ///< the file or folder under tests/bad_inputs, or of `files` ("" for cli)
  std::string args;                   ///< after the program, substituted (see substitute)
  std::string program = "furrow";     ///< furrow or load_probe
  std::vector<std::string> expect;    ///< fragments the output must contain
  std::map<std::string, std::string> files;  ///< written into {files} before the setup
  std::vector<std::string> setup;     ///< shell commands run before, in the scratch folder; each must succeed
  std::vector<std::string> absent;    ///< paths that must not exist afterwards
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

/// {in}: tests/bad_inputs; {out}: the case's output folder; {files}: its inline files; {scratch}:
/// the folder holding both (the command's working folder); {marker}: a file that only an
/// injected command would create; {furrow}: the binary; {models}: furrow's models/.
std::string substitute(std::string s, const std::string& scratch) {
  const std::pair<std::string, std::string> keys[] = {
      {"{in}", kCorpus},          {"{out}", scratch + "/out"}, {"{files}", scratch + "/in"},
      {"{marker}", scratch + "/INJECTED"}, {"{scratch}", scratch}, {"{furrow}", FURROW_BIN},
      {"{models}", FURROW_MODEL_DIR}};
  for (const auto& [key, value] : keys) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  }
  return s;
}

std::vector<Case> load_cases() {
  const std::string path = kCorpus + "/cases.yaml";
  const YAML::Node root = YAML::LoadFile(path);
  std::vector<Case> cases;
  for (const YAML::Node& n : root["cases"]) {
    Case c;
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (key == "name") c.name = kv.second.as<std::string>();
      else if (key == "kind") c.kind = kv.second.as<std::string>();
      else if (key == "input") c.input = kv.second.as<std::string>();
      else if (key == "args") c.args = kv.second.as<std::string>();
      else if (key == "program") c.program = kv.second.as<std::string>();
      else if (key == "expect") c.expect = kv.second.as<std::vector<std::string>>();
      else if (key == "files") c.files = kv.second.as<std::map<std::string, std::string>>();
      else if (key == "setup") c.setup = kv.second.as<std::vector<std::string>>();
      else if (key == "absent") c.absent = kv.second.as<std::vector<std::string>>();
      else throw std::runtime_error(path + ": case '" + c.name + "': unknown key '" + key + "'");
    }
    cases.push_back(c);
  }
  return cases;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = load_cases();
  return all;
}

/// Every file, folder and link under `dir` with its content (a link: its target): what a command
/// changed, added or removed shows as a difference.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> tree;
  for (auto e = fs::recursive_directory_iterator(dir); e != fs::recursive_directory_iterator(); ++e) {
    const std::string rel = fs::relative(e->path(), dir).string();
    if (e->is_symlink()) tree[rel] = "-> " + fs::read_symlink(e->path()).string();
    else if (e->is_directory()) tree[rel] = "(folder)";
    else tree[rel] = testing::read_file(e->path().string());
  }
  return tree;
}

/// The first path whose entry differs between two snapshots, or "".
std::string first_difference(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  for (const auto& [path, text] : a) {
    if (!b.count(path)) return path + " (gone)";
    if (b.at(path) != text) return path + " (changed)";
  }
  for (const auto& [path, text] : b) {
    if (!a.count(path)) return path + " (new)";
  }
  return "";
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithCodeTwoAMessageNamingFileFieldAndValueAndWritesNothing) {
  const Case& c = GetParam();
  const ScratchDir dir;
  const std::string scratch = dir.path();
  fs::create_directories(scratch + "/out");
  for (const auto& [name, text] : c.files) {
    fs::create_directories(fs::path(scratch + "/in/" + name).parent_path());
    dir.write("in/" + name, substitute(text, scratch));
  }
  const std::string in_scratch = "cd '" + scratch + "' && ";
  for (const std::string& command : c.setup) {
    const testing::RunResult r = run_command(in_scratch + substitute(command, scratch));
    ASSERT_EQ(r.exit_code, 0) << "setup: " << command << "\n" << r.output;
  }
  const auto before = snapshot(scratch);
  const std::string program = c.program == "load_probe" ? std::string(FURROW_LOAD_PROBE) : std::string(FURROW_BIN);
  const testing::RunResult r = run_command(in_scratch + program + " " + substitute(c.args, scratch));
  EXPECT_EQ(r.exit_code, kBadInput) << c.args << "\n" << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  const size_t lines = static_cast<size_t>(std::count(r.output.begin(), r.output.end(), '\n'));
  EXPECT_GE(lines, 1u) << "no message";
  EXPECT_LE(lines, kMaxMessageLines) << r.output;
  for (const std::string& fragment : c.expect) {
    EXPECT_NE(r.output.find(substitute(fragment, scratch)), std::string::npos)
        << "missing '" << fragment << "' in: " << r.output;
  }
  // nothing written: not in {out} (not even a temporary file), not beside it, no file changed
  const std::string changed = first_difference(before, snapshot(scratch));
  EXPECT_TRUE(changed.empty()) << "the command changed " << changed;
  EXPECT_FALSE(fs::exists(scratch + "/INJECTED")) << "an injected command ran";
  for (const std::string& path : c.absent) {
    EXPECT_FALSE(fs::exists(substitute(path, scratch))) << "written outside its folder: " << substitute(path, scratch);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(BadInputCorpus, CoversEveryKindWithAtLeastOneHundredSixtyCasesAndEveryFileIsUsed) {
  ASSERT_GE(cases().size(), 160u);
  std::map<std::string, int> per_kind;
  std::set<std::string> names, inputs;
  for (const Case& c : cases()) {
    ++per_kind[c.kind];
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate case name " << c.name;
    EXPECT_FALSE(c.expect.empty()) << c.name << ": no expected message";
    if (c.kind == "cli" || c.input.empty()) continue;
    const bool inline_file = c.files.count(c.input) > 0;
    EXPECT_TRUE(inline_file || fs::exists(kCorpus + "/" + c.input)) << c.name << ": no input " << c.input;
    EXPECT_NE(c.args.find((inline_file ? "{files}/" : "{in}/") + c.input), std::string::npos)
        << c.name << ": args do not use " << c.input;
    // the message names the file
    const std::string file = fs::path(c.input).filename().string();
    bool named = false;
    for (const std::string& f : c.expect) named = named || f.find(file) != std::string::npos;
    EXPECT_TRUE(named) << c.name << ": no expected fragment names " << file;
    if (!inline_file) inputs.insert(c.input);
  }
  for (const char* kind : {"csv", "demos", "dmp", "task", "suite", "urdf", "mjcf", "cli", "inject", "path", "output",
                           "journal", "merge", "bounds"}) {
    EXPECT_GE(per_kind[kind], 3) << "kind " << kind;
  }
  // every malformed file of the corpus is a case (the good_* files and fixtures are bases)
  for (const char* kind : {"csv", "dmp", "task", "suite", "urdf", "mjcf"}) {
    for (const auto& e : fs::directory_iterator(kCorpus + "/" + kind)) {
      const std::string rel = std::string(kind) + "/" + e.path().filename().string();
      if (e.path().filename().string().rfind("good_", 0) == 0 || rel == "task/shifted_far.yaml" ||
          rel == "task/shifted_out_of_box.yaml") {
        continue;
      }
      EXPECT_TRUE(inputs.count(rel)) << rel << " is in the corpus but no case uses it";
    }
  }
}

// ---- targets the planner cannot serve, and a degenerate demonstration: failed episodes --------

/// Seeding's demonstrations, recorded once into a folder shared by the tests below.
const std::string& seeding_demos() {
  static const std::string dir = [] {
    const std::string d = (fs::temp_directory_path() / ("furrow-bad-inputs-demos-" + std::to_string(::getpid()))).string();
    const testing::RunResult r = run_furrow("demos --task seeding --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::atexit([] { fs::remove_all(fs::temp_directory_path() / ("furrow-bad-inputs-demos-" + std::to_string(::getpid()))); });
    return d;
  }();
  return dir;
}

nlohmann::json episode_json(const std::string& args) {
  const testing::RunResult r = run_furrow("episode " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  const size_t brace = r.output.find('{');
  if (brace == std::string::npos) return nlohmann::json::object();
  return nlohmann::json::parse(r.output.substr(brace), nullptr, false);
}

TEST(FailedEpisode, ATargetOutsideTheWorkspaceBoxFailsWithReasonWorkspace) {
  // seeding's task and demonstrations; the grid moved 0.6 m away, the box left where it was
  const nlohmann::json j = episode_json("--task " + kCorpus + "/task/shifted_out_of_box.yaml --demos " +
                                        seeding_demos() + " --method proposed-2 --target-id 24");
  ASSERT_TRUE(j.contains("reason")) << j.dump();
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(j.at("paper_success"), false);
  EXPECT_EQ(j.at("reason"), "workspace");
  EXPECT_GT(j.at("max_workspace_violation").get<double>(), 0.3);
}

TEST(FailedEpisode, ATargetOutOfTheArmsReachFailsWithReasonIk) {
  // the same, with the box moved along: the plan is "inside", but no arm reaches it
  for (const char* method : {"proposed-2", "conventional-1"}) {
    const nlohmann::json j = episode_json("--task " + kCorpus + "/task/shifted_far.yaml --demos " +
                                          seeding_demos() + " --method " + method + " --target-id 24");
    ASSERT_TRUE(j.contains("reason")) << j.dump();
    EXPECT_EQ(j.at("success"), false) << method;
    EXPECT_TRUE(j.at("reason") == "ik" || j.at("reason") == "joint-limit") << method << ": " << j.dump();
    EXPECT_NE(j.at("detail").get<std::string>().find("sample"), std::string::npos) << j.dump();
  }
}

TEST(FailedEpisode, ADemonstrationWithStartEqualToGoalFailsWithReasonDegenerate) {
  // the middle demonstration's y ends its second segment where that segment began
  const ScratchDir dir;
  const std::string demos = dir.file("demos");
  fs::copy(seeding_demos(), demos);
  const sim::TaskSpec task = io::load_task_by_name("seeding");
  const std::vector<sim::Demonstration> read = io::read_demos(demos, task);
  const sim::Demonstration& middle = read[static_cast<size_t>(task.middle_target)];
  Trajectory tool = middle.tool;
  tool.values(middle.segment_end[1], 1) = tool.values(middle.segment_end[0], 1);
  io::write_trajectory_csv(demos + "/seeding_" + std::to_string(task.middle_target) + "_tool.csv", tool);

  const nlohmann::json j = episode_json("--task seeding --demos " + demos + " --method conventional-1 --target-id 3");
  ASSERT_TRUE(j.contains("reason")) << j.dump();
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(j.at("reason"), "degenerate");
  const std::string detail = j.at("detail");
  EXPECT_NE(detail.find("seed_placing"), std::string::npos) << detail;
  EXPECT_NE(detail.find("'y'"), std::string::npos) << detail;
  // the relative formulation has no (g - y0) to divide by: the same demos plan fine
  const nlohmann::json p = episode_json("--task seeding --demos " + demos + " --method pastor2009-1 --target-id 3");
  EXPECT_NE(p.value("reason", "degenerate"), "degenerate") << p.dump();
}

TEST(FailedEpisode, ANanTargetFailsWithAReasonAndNeverCrashes) {
  // no file or flag can carry a NaN target (the loaders and --target refuse it, see the corpus):
  // the library call, which session 3 and user code reach directly, must not crash on one either
  const sim::TaskSpec task = io::load_task_by_name("seeding");
  const kinematics::Chain chain = io::load_tiago_chain();
  std::vector<sim::Demonstration> demos = io::read_demos(seeding_demos(), task);
  const sim::Demonstration truth = demos[12];
  const sim::ModelPtr model = sim::load_model(task.scene);
  episode::EpisodeRunner runner(task, chain, std::move(demos), model);
  for (const char* method : {"proposed-2", "conventional-1", "interp-n"}) {
    episode::MethodSpec spec;
    spec.method = method;
    spec.db_size = std::string(method) == "interp-n" ? 4 : 0;
    for (const Eigen::Vector3d& target : {Eigen::Vector3d(NAN, -0.3, 0.5), Eigen::Vector3d(0.6, INFINITY, 0.5)}) {
      episode::EpisodeResult r;
      ASSERT_NO_THROW(r = runner.run_at(spec, target, 12, truth)) << method;
      EXPECT_FALSE(r.success) << method;
      EXPECT_FALSE(r.paper_success) << method;
      EXPECT_FALSE(r.reason.empty()) << method;
      EXPECT_FALSE(r.detail.empty()) << method;
    }
  }
}

}  // namespace
}  // namespace furrow
