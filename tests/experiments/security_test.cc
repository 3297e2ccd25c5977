// Hostile files are harmless and runs keep their identity (issue 14), where a bad-input case
// (tests/bad_inputs/cases.yaml) cannot show it: what must succeed (an --out full of shell
// characters, a seed past 2^31, --force, a resume that keeps the suite's copy) and the journal's
// reader against every damage a byte can do.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/suite/journal.h"
#include "furrow/io/plot.h"
#include "furrow/suite/suite.h"
#include "furrow/planner/error.h"
#include "furrow/sim/model.h"
#include "furrow/sim/render.h"
#include "test_util.h"

namespace furrow {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_command;
using testing::run_furrow;
using testing::ScratchDir;

const std::string kTwo = std::string(FURROW_TESTDATA_DIR) + "/../bad_inputs/suite/good_two.yaml";

TEST(HostileNames, AnOutFolderOfShellCharactersIsJustAFolderAndItsPlotsAreDrawn) {
  const ScratchDir dir;
  const std::string out = "o$(touch INJECTED)`touch INJECTED2`;touch INJECTED3 'q\"";
  // single quotes for the test's own shell; furrow gets the name as it is
  const auto r = run_command("cd '" + dir.path() + "' && " + FURROW_BIN + " run " + kTwo + " --out 'o$(touch INJECTED)" +
                             "`touch INJECTED2`;touch INJECTED3 '\\''q\"'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* marker : {"INJECTED", "INJECTED2", "INJECTED3"}) EXPECT_FALSE(fs::exists(dir.file(marker))) << marker;
  EXPECT_EQ(read_file(dir.file(out + "/plots/fig9_indices.png")).substr(1, 3), "PNG");
  EXPECT_FALSE(read_file(dir.file(out + "/episodes.csv")).empty());
}

TEST(HostileNames, OneQuotingFunctionForGnuplotRefusesControlCharacters) {
  EXPECT_EQ(io::gnuplot_quote("it's a_b"), "'it''s a\\_b'");
  for (const char* text : {"a\nb", "a\rb", "a\x01", "\x7f"}) EXPECT_THROW(io::gnuplot_quote(text), Error) << text;
  EXPECT_TRUE(io::is_valid_name("conventional-db.v2_x"));
  for (const char* name : {"", ".x", "-x", "a/b", "a b", "a$(b)", "\xc3\xa9t\xc3\xa9"}) EXPECT_FALSE(io::is_valid_name(name)) << name;
  EXPECT_FALSE(io::is_valid_name(std::string(65, 'a')));
  EXPECT_TRUE(io::is_valid_name(std::string(64, 'a')));
}

TEST(Seeds, ASeedPastTwoToThe31IsKeptAsWrittenThroughShardsMergeAndReport) {
  const ScratchDir dir;
  for (const char* shard : {"1/2", "2/2"}) {
    const auto r = run_furrow("run " + kTwo + " --seed 3000000000 --shard " + shard + " --out " + dir.file(std::string("s") + shard[0]));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto resumed = run_furrow("run " + kTwo + " --seed 3000000000 --shard 2/2 --resume --out " + dir.file("s2"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto merged = run_furrow("merge " + dir.file("s1") + " " + dir.file("s2") + " --out " + dir.file("m"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const auto report = run_furrow("report " + dir.file("m"));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(read_file(dir.file("m/episodes.csv")).find(",conventional-1,0,0,3000000000,24,"), std::string::npos);
  EXPECT_NE(read_file(dir.file("m/suite.yaml")).find("3000000000"), std::string::npos);
  const nlohmann::json manifest = nlohmann::json::parse(read_file(dir.file("m/manifest.json")));
  EXPECT_EQ(manifest.at("fingerprint_parts").at("suite.demo_seeds"), nlohmann::json::array({3000000000u}));
}

TEST(OutputFolders, ForceWritesIntoAFolderOfTheUsersAndAResumeKeepsTheSuitesCopy) {
  const ScratchDir dir;
  fs::create_directories(dir.file("mine"));
  dir.write("mine/notes.txt", "my notes\n");
  EXPECT_EQ(run_furrow("run " + kTwo + " --out " + dir.file("mine")).exit_code, 2);
  const auto forced = run_furrow("run " + kTwo + " --force --out " + dir.file("mine"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(read_file(dir.file("mine/notes.txt")), "my notes\n");
  // the same suite with other comments and layout: the same run; its copy stays as first written
  const std::string original = read_file(kTwo);
  const std::string suite = dir.write("two.yaml", "# re-laid out\n" + original + "\n\n");
  const std::string copy = read_file(dir.file("mine/suite.yaml"));
  const auto resumed = run_furrow("run " + suite + " --resume --out " + dir.file("mine"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_file(dir.file("mine/suite.yaml")), copy);
  // furrow's own folder (a manifest) needs no --force
  const auto again = run_furrow("run " + kTwo + " --resume --render none --out " + dir.file("mine"));
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

TEST(Signals, SigtermKeepsWhatFinishedExitsWith143AndResumeCompletes) {
  const ScratchDir dir;
  std::string text = read_file(kTwo);
  text.replace(text.find("targets: [0, 24]"), 16, "targets: [0, 6, 12, 18, 24]");
  const std::string suite = dir.write("five.yaml", text);
  const pid_t pid = testing::spawn_furrow({"run", suite, "--jobs", "1", "--out", dir.file("cut")}, dir.file("log"));
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (testing::journal_episodes(read_file(dir.file("cut/journal.csv"))) < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGTERM);
  const int status = testing::wait_or_kill(pid, 120);
  ASSERT_TRUE(status != -1 && WIFEXITED(status)) << read_file(dir.file("log"));
  EXPECT_EQ(WEXITSTATUS(status), 143) << read_file(dir.file("log"));
  EXPECT_NE(read_file(dir.file("log")).find("interrupted (SIGTERM)"), std::string::npos) << read_file(dir.file("log"));
  const long kept = testing::journal_episodes(read_file(dir.file("cut/journal.csv")));
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 5) << "SIGTERM came after the first episode: the rest must not have run";
  const auto resumed = run_furrow("run " + suite + " --resume --out " + dir.file("cut"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran " + std::to_string(5 - kept) + " episode(s)"), std::string::npos) << resumed.output;
}

// ---- the journal's reader against every damage one byte can do --------------------------------

/// A journal of three episodes and the rows it holds.
struct Sample {
  std::string text;
  std::map<long, std::string> rows = {{0, "a,1"}, {1, "b,2"}, {2, "c,3"}};
  std::vector<size_t> line_ends;  ///< the offset of each line's newline
  Sample() {
    text = journal::header_line({"f00d", {{"suite.suite", "x"}}, "1/1"});
    for (const auto& [i, r] : rows) text += journal::episode_line(i, r);
    for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 1)) line_ends.push_back(at);
  }
  int line_of(size_t byte) const {
    int line = 1;
    while (byte > line_ends[size_t(line - 1)]) ++line;
    return line;
  }
};

const journal::RowCheck kAnyRow = [](long, const std::string&, const std::string&) {};

TEST(Journal, ReadsBackWhatItWrote) {
  const Sample s;
  const journal::Contents c = journal::parse(s.text, "j.csv", kAnyRow);
  EXPECT_EQ(c.rows, s.rows);
  EXPECT_EQ(c.header.fingerprint, "f00d");
  EXPECT_EQ(c.header.shard, "1/1");
  EXPECT_EQ(c.dropped_line, 0);
  EXPECT_EQ(c.whole_bytes, s.text.size());
}

TEST(Journal, EveryCutKeepsEveryWholeLineAndDropsOnlyTheCutOne) {
  const Sample s;
  for (size_t k = 0; k < s.text.size(); ++k) {
    SCOPED_TRACE("cut to " + std::to_string(k) + " bytes");
    const std::string cut = s.text.substr(0, k);
    if (k <= s.line_ends[0]) {  // no whole header: not a journal
      EXPECT_THROW(journal::parse(cut, "j.csv", kAnyRow), Error);
      continue;
    }
    const journal::Contents c = journal::parse(cut, "j.csv", kAnyRow);
    std::map<long, std::string> whole;
    for (const auto& [i, r] : s.rows) {
      if (s.line_ends[size_t(i) + 1] < k) whole[i] = r;
    }
    EXPECT_EQ(c.rows, whole);
    const bool at_line_end = cut.back() == '\n';
    EXPECT_EQ(c.dropped_line, at_line_end ? 0 : s.line_of(k - 1));
    EXPECT_EQ(c.whole_bytes, cut.rfind('\n') + 1);
  }
}

TEST(Journal, EveryChangedByteIsAnErrorNamingItsLineButTheLastNewline) {
  const Sample s;
  for (size_t i = 0; i < s.text.size(); ++i) {
    SCOPED_TRACE("byte " + std::to_string(i) + " changed");
    std::string damaged = s.text;
    damaged[i] = static_cast<char>(damaged[i] ^ 0x01);
    if (i == s.text.size() - 1) {  // the last newline gone: a cut last line, dropped
      const journal::Contents c = journal::parse(damaged, "j.csv", kAnyRow);
      EXPECT_EQ(c.dropped_line, 4);
      EXPECT_EQ(c.rows.size(), 2u);
      continue;
    }
    try {
      journal::parse(damaged, "j.csv", kAnyRow);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("j.csv:" + std::to_string(s.line_of(i)) + ":"), std::string::npos) << e.what();
    }
  }
}

TEST(Journal, TheWriterCutsOffACutLineAndAppendsWholeSyncedLines) {
  const ScratchDir dir;
  const std::string path = dir.file("journal.csv");
  {
    journal::Writer w(path, journal::Header{"f00d", {{"suite.suite", "x"}}, "1/1"});
    w.append(0, "a,1");
    w.append(1, "b,2");
    w.close();
  }
  std::string text = read_file(path);
  dir.write("journal.csv", text + "2,c,");  // a crash mid-line
  const journal::Contents c = journal::read(path, kAnyRow).value();
  EXPECT_EQ(c.dropped_line, 4);
  {
    journal::Writer w(path, c);
    w.append(2, "c,3");
    w.close();
  }
  EXPECT_EQ(read_file(path), text + journal::episode_line(2, "c,3"));
  EXPECT_EQ(journal::read(path, kAnyRow)->rows.size(), 3u);
  // a header with another fingerprint is named before any row
  EXPECT_THROW(journal::read(path, kAnyRow, [](const journal::Header& h) {
                 if (h.fingerprint != "beef") throw Error("another run");
               }),
               Error);
}

TEST(Fingerprint, HoldsTheSuiteItsSeedsTheFilesAndTheVersionAndSaysWhatDiffers) {
  suite::SuiteSpec s = suite::load_suite(kTwo);
  const suite::Fingerprint a = suite::fingerprint(s);
  for (const char* part : {"suite.suite", "suite.targets", "suite.demo_seeds", "suite.methods",
                           "file models/tasks/seeding.yaml", "file models/scenes/seeding.xml",
                           "file models/tiago/tiago_body.xml", "file models/tiago/tiago.urdf", "furrow"}) {
    EXPECT_TRUE(a.parts.contains(part)) << part << " in " << a.parts.dump();
  }
  EXPECT_EQ(a.parts.at("file models/tasks/seeding.yaml"), io::sha256_hex(read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml")));
  EXPECT_EQ(suite::fingerprint(s).hash, a.hash) << "deterministic";
  s.demo_seeds = {2};
  const suite::Fingerprint b = suite::fingerprint(s);
  EXPECT_NE(b.hash, a.hash);
  EXPECT_EQ(suite::fingerprint_difference(a.parts, b.parts, "there", "here"), "suite.demo_seeds: [1] there, [2] here");
  EXPECT_EQ(suite::fingerprint_difference(a.parts, a.parts, "there", "here"), "");
}

/// A binary STL of the tetrahedron (0,0,0), (s,0,0), (0,s,0), (0,0,s) [m].
std::string tetrahedron_stl(float s) {
  const float v[4][3] = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, s}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string stl(80, ' ');
  const std::uint32_t n = 4;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};  // MuJoCo computes its own
    stl.append(reinterpret_cast<const char*>(normal), 12);
    for (int k : f) stl.append(reinterpret_cast<const char*>(v[k]), 12);
    stl.append(2, '\0');
  }
  return stl;
}

// What a scene reads is what the fingerprint hashes and a suite's results copy: a mesh in
// meshdir, also one an included file names, and a texture in texturedir, each against the main
// file's folder, as MuJoCo 2.2 reads them; never a file of the same name where MuJoCo does not
// look.
TEST(ModelFiles, AreTheFilesMuJoCoReadsMeshesFromMeshdirAndTexturesFromTexturedir) {
  const ScratchDir dir;
  fs::create_directories(dir.file("lab/meshes"));
  fs::create_directories(dir.file("lab/assets"));
  fs::create_directories(dir.file("lab/parts"));
  dir.write("lab/meshes/pot.stl", tetrahedron_stl(0.1f));
  dir.write("lab/meshes/lid.stl", tetrahedron_stl(0.05f));
  dir.write("lab/pot.stl", "not a mesh: MuJoCo does not read it");
  sim::write_png(dir.file("lab/assets/grain.png"), {2, 2, std::vector<std::uint8_t>(12, 128)});
  dir.write("lab/parts/lid.xml", R"(<mujoco><asset><mesh name="lid" file="lid.stl"/></asset></mujoco>)");
  const std::string scene = dir.write("lab/scene.xml", R"(<mujoco>
  <compiler meshdir="meshes" texturedir="assets"/>
  <asset>
    <mesh name="pot" file="pot.stl"/>
    <texture name="grain" type="2d" file="grain.png"/>
    <material name="soil" texture="grain"/>
  </asset>
  <include file="parts/lid.xml"/>
  <worldbody>
    <geom type="mesh" mesh="pot" material="soil"/>
    <geom type="mesh" mesh="lid" pos="0 0 0.2"/>
  </worldbody>
</mujoco>)");
  const sim::ModelPtr model = sim::load_model(scene);  // MuJoCo finds them (another reader)
  EXPECT_EQ(model->nmesh, 2);
  EXPECT_EQ(model->ntex, 1);
  std::vector<std::string> files;
  for (const std::string& f : io::model_files(scene)) files.push_back(fs::path(f).lexically_relative(dir.file("lab")).string());
  EXPECT_EQ(files, (std::vector<std::string>{"scene.xml", "meshes/pot.stl", "assets/grain.png", "parts/lid.xml", "meshes/lid.stl"}));
}

// A suite's own task with a scene of its own: the results' copy holds the task file and all its
// scene reads, the robot it includes and a mesh in meshdir among them, by their paths from the
// task's folder (suite::own_task_files; Suite.ATaskFileOfOnesOwn... runs such a copy).
TEST(ModelFiles, ASuitesOwnTaskCopiesWhatItsSceneReads) {
  const ScratchDir dir;
  fs::create_directories(dir.file("lab/meshes"));
  dir.write("lab/meshes/marker.stl", tetrahedron_stl(0.1f));
  dir.write("lab/tiago_body.xml", read_file(std::string(FURROW_MODEL_DIR) + "/tiago/tiago_body.xml"));
  std::string scene = read_file(std::string(FURROW_MODEL_DIR) + "/scenes/seeding.xml");
  scene.replace(scene.find("../tiago/tiago_body.xml\""), 24, "tiago_body.xml\"");
  scene.replace(scene.find("<asset>"), 7, R"(<compiler meshdir="meshes"/><asset><mesh name="marker" file="marker.stl"/>)");
  dir.write("lab/bed.xml", scene);
  std::string task = read_file(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml");
  task.replace(task.find("task: seeding"), 13, "task: bed").replace(task.find("scene: scenes/seeding.xml"), 25, "scene: bed.xml");
  dir.write("lab/bed.yaml", task);
  const suite::SuiteSpec s = suite::load_suite(dir.write("lab/suite.yaml", "suite: own\nsessions: [2]\ntasks: [bed.yaml]\ndemo_seeds: [1]\nworkspace_guard: [false]\n"
                                                                             "methods:\n  - {method: replay}\n"));
  std::vector<std::string> copied;
  for (const auto& [relative, path] : suite::own_task_files(s, "bed")) {
    copied.push_back(relative);
    EXPECT_EQ(fs::path(path), fs::path(dir.file("lab/" + relative)).lexically_normal());
  }
  EXPECT_EQ(copied, (std::vector<std::string>{"bed.yaml", "bed.xml", "tiago_body.xml", "meshes/marker.stl"}));
}

}  // namespace
}  // namespace furrow
