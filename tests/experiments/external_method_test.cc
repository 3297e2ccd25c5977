// External methods: the program's plan read back exactly, every way a program can misbehave
// turned into a one-line error (never an exception), the temporary folder always removed, and
// the example method examples/methods/nearest_demo.py replaying the nearest demonstration.
#include "furrow/io/external_method.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "furrow/io/csv.h"
#include "furrow/io/process.h"
#include "furrow/planner/error.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/sim/render.h"
#include "test_util.h"

namespace furrow::io {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kJoints = {"j1", "j2", "j3"};

ExternalRequest two_segment_request() {
  ExternalRequest r;
  r.task = "digging";
  r.target = Eigen::Vector3d(0.6, -0.1, 0.4);
  r.segments = {{"approach", false}, {"scoop", true}};
  r.dt = 0.01;
  r.joint_names = kJoints;
  return r;
}

/// A Python program that copies the file given as its first argument to PLAN.csv (its last).
std::vector<std::string> emit(const testing::ScratchDir& dir, const std::string& plan_text) {
  const std::string script =
      dir.write("emit.py", "import shutil, sys\nshutil.copyfile(sys.argv[1], sys.argv[-1])\n");
  return {"python3", script, dir.write("prepared.csv", plan_text)};
}

/// A Python program made of `code` (sys imported).
std::vector<std::string> python(const testing::ScratchDir& dir, const std::string& code) {
  return {"python3", dir.write("method.py", "import os, sys, time\n" + code)};
}

/// The error of running `plan_text` as the plan of two_segment_request() (expected to fail).
std::string plan_error(const std::string& plan_text) {
  const testing::ScratchDir dir;
  const ExternalPlan p = run_external_method(emit(dir, plan_text), 10.0, two_segment_request());
  EXPECT_FALSE(p.ok) << plan_text;
  EXPECT_EQ(p.error.find('\n'), std::string::npos) << p.error;
  return p.error;
}

TEST(ExternalMethod, AcceptsACartesianPlanAndReadsItBackExactly) {
  const testing::ScratchDir dir;
  const std::string text =
      "t,x,y,z,qw,qx,qy,qz,segment\n"
      "0,0.1,0.2,0.30000000000000004,1,0,0,0,0\n"
      "0.01,0.11,-0.2,0.3,0.7071067811865476,0.7071067811865475,0,0,0\n"
      "\n"
      "0.02,0.12,-0.2,0.3,1,0,0,0,1\n"
      "0.03,1e-300,-0.2,0.3,1,0,0,0,1\n";
  const ExternalPlan p = run_external_method(emit(dir, text), 10.0, two_segment_request());
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.error, "");
  EXPECT_FALSE(p.joint_space);
  EXPECT_EQ(p.plan.names, (std::vector<std::string>{"x", "y", "z", "qw", "qx", "qy", "qz"}));
  ASSERT_EQ(p.plan.n_samples(), 4);
  EXPECT_EQ(p.plan.t(1), 0.01);
  EXPECT_EQ(p.plan.t(3), 0.03);
  EXPECT_EQ(p.plan.values(0, 2), 0.30000000000000004);
  EXPECT_EQ(p.plan.values(1, 3), 0.7071067811865476);
  EXPECT_EQ(p.plan.values(1, 4), 0.7071067811865475);
  EXPECT_EQ(p.plan.values(3, 0), 1e-300);
  EXPECT_EQ(p.segment_end, (std::vector<int>{1, 3}));
  EXPECT_GT(p.ms, 0.0);
}

TEST(ExternalMethod, AcceptsAJointSpacePlan) {
  const testing::ScratchDir dir;
  const std::string text =
      "t,j1,j2,j3,segment\n"
      "1.5,0.1,0.2,0.3,0\n"
      "1.51,0.1,0.2,-0.3,1\n"
      "1.52,0.1,0.2,-3.141592653589793,1\n";
  const ExternalPlan p = run_external_method(emit(dir, text), 10.0, two_segment_request());
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_TRUE(p.joint_space);
  EXPECT_EQ(p.plan.names, kJoints);
  ASSERT_EQ(p.plan.n_samples(), 3);
  EXPECT_EQ(p.plan.t(0), 1.5);  // t as the file gave it
  EXPECT_EQ(p.plan.values(2, 2), -3.141592653589793);
  EXPECT_EQ(p.segment_end, (std::vector<int>{0, 2}));
}

TEST(ExternalMethod, RunsWithAbsolutePathsInAFreshFolderThatIsRemovedAfterwards) {
  const testing::ScratchDir dir;
  const std::string record = dir.file("record.json");
  ExternalRequest request = two_segment_request();
  request.demos.push_back(
      {7, Eigen::Vector3d(0.5, 0.25, 0.125), "/d/tool.csv", "/d/joints.csv", {3, 9}});
  for (const int exit_code : {0, 1}) {
    const ExternalPlan p = run_external_method(
        python(dir,
               "import json, shutil\n"
               "shutil.copyfile(sys.argv[1], '" +
                   record +
                   ".request')\n"
                   "json.dump({'cwd': os.getcwd(), 'argv': sys.argv[1:], 'files': os.listdir('.'),"
                   " 'mode': os.stat('.').st_mode & 0o777}, open('" +
                   record +
                   "', 'w'))\n"
                   "sys.exit(" +
                   std::to_string(exit_code) + ")\n"),
        10.0, request);
    EXPECT_FALSE(p.ok);  // exit 0 but no plan, or exit 1
    const nlohmann::json seen = nlohmann::json::parse(testing::read_file(record));
    const std::string cwd = seen["cwd"];
    EXPECT_EQ(seen["argv"], (nlohmann::json{cwd + "/REQUEST.json", cwd + "/PLAN.csv"}));
    EXPECT_EQ(seen["files"], nlohmann::json{"REQUEST.json"});
    EXPECT_EQ(seen["mode"], 0700);
    EXPECT_TRUE(fs::path(cwd).is_absolute());
    EXPECT_FALSE(fs::exists(cwd)) << cwd << " left behind (exit " << exit_code << ")";
  }
  const nlohmann::json req = nlohmann::json::parse(testing::read_file(record + ".request"));
  EXPECT_EQ(req["task"], "digging");
  EXPECT_EQ(req["target"], (nlohmann::json{0.6, -0.1, 0.4}));
  EXPECT_EQ(req["segments"][1]["name"], "scoop");
  EXPECT_EQ(req["segments"][1]["depends_on_target"], true);
  EXPECT_EQ(req["segments"][0]["depends_on_target"], false);
  EXPECT_EQ(req["demos"][0]["target_id"], 7);
  EXPECT_EQ(req["demos"][0]["target"], (nlohmann::json{0.5, 0.25, 0.125}));
  EXPECT_EQ(req["demos"][0]["tool_csv"], "/d/tool.csv");
  EXPECT_EQ(req["demos"][0]["joints_csv"], "/d/joints.csv");
  EXPECT_EQ(req["demos"][0]["segment_end"], (nlohmann::json{3, 9}));
  EXPECT_EQ(req["dt"], 0.01);
  EXPECT_EQ(req["joint_names"], nlohmann::json(kJoints));
  EXPECT_EQ(req["plan_columns"]["joint"], (nlohmann::json{"t", "j1", "j2", "j3", "segment"}));
  EXPECT_EQ(req["plan_columns"]["cartesian"].size(), 9u);
}

TEST(ExternalMethod, RelativeScriptPathIsFoundFromFurrowsWorkingDirectory) {
  const testing::ScratchDir dir;
  emit(dir, "t,j1,j2,j3,segment\n0,1,2,3,0\n0.01,1,2,3,1\n");  // emit.py and prepared.csv in dir
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  const ExternalPlan p =
      run_external_method({"python3", "emit.py", "prepared.csv"}, 10.0, two_segment_request());
  fs::current_path(before);
  EXPECT_TRUE(p.ok) << p.error;
}

TEST(ExternalMethod, NonZeroExitQuotesTheLastStderrLine) {
  const testing::ScratchDir dir;
  const ExternalPlan p =
      run_external_method(python(dir,
                                 "print('noise on stdout')\nsys.stderr.write('first\\nValueError: "
                                 "no demo near\\n\\n  \\n')\nsys.exit(3)\n"),
                          10.0, two_segment_request());
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error, "'python3' exited with status 3 (stderr: ValueError: no demo near)");
  EXPECT_TRUE(p.plan.names.empty());
  EXPECT_TRUE(p.segment_end.empty());
}

TEST(ExternalMethod, ASignalIsNamed) {
  const testing::ScratchDir dir;
  const ExternalPlan p =
      run_external_method(python(dir, "import signal\nos.kill(os.getpid(), signal.SIGKILL)\n"),
                          10.0, two_segment_request());
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error, "'python3' was killed by signal 9 (SIGKILL)");
}

/// A timeout that leaves Python time to start and write its first line on a loaded machine (it
/// takes 0.05 s when idle, and more than 0.5 s with other builds and suites running) [s].
constexpr double kSlowStart = 3.0;

TEST(ExternalMethod, TimeoutKillsTheProgramAndWhatItStarted) {
  const testing::ScratchDir dir;
  const std::string pid_file = dir.file("child.pid");
  const auto t0 = std::chrono::steady_clock::now();
  const ExternalPlan p =
      run_external_method(python(dir,
                                 "import subprocess\n"
                                 "child = subprocess.Popen(['sleep', '30'])\n"
                                 "open('" +
                                     pid_file +
                                     "', 'w').write(str(child.pid))\n"
                                     "sys.stderr.write('planning...\\n'); sys.stderr.flush()\n"
                                     "time.sleep(10)\n"),
                          kSlowStart, two_segment_request());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error,
            "'python3' ran past its timeout of 3 s and was killed (stderr: planning...)");
  EXPECT_LT(s, 8.0) << "not killed at the timeout";  // 10 s had it waited for the program
  // the program's own child (same process group) is dead too: gone, or a zombie that init has
  // not reaped yet (some container inits take seconds)
  const pid_t child = std::atoi(testing::read_file(pid_file).c_str());
  ASSERT_GT(child, 0);
  const auto dead = [child] {
    const std::string stat = testing::read_file("/proc/" + std::to_string(child) + "/stat");
    const size_t paren = stat.rfind(')');  // "pid (comm) state ..."
    return stat.empty() || (paren != std::string::npos && stat.compare(paren + 1, 3, " Z ") == 0);
  };
  bool gone = dead();
  for (int i = 0; i < 200 && !gone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    gone = dead();
  }
  EXPECT_TRUE(gone) << "sleep 30 (pid " << child << ") still running";
}

TEST(ExternalMethod, TimeoutHoldsForAProgramThatClosedItsOutput) {
  const testing::ScratchDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  const ExternalPlan p = run_external_method(
      python(dir, "os.close(1)\nos.close(2)\ntime.sleep(10)\n"), 0.5, two_segment_request());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(p.error, "'python3' ran past its timeout of 0.5 s and was killed");
  EXPECT_LT(s, 5.0) << "not killed at the timeout";
}

TEST(ExternalMethod, ABackgroundProcessLeftBehindDoesNotHoldTheCallOpen) {
  const testing::ScratchDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  const ExternalPlan p = run_external_method(
      python(dir,
             "import subprocess\n"
             "subprocess.Popen(['sleep', '30'])  # inherits stdout and stderr\n"
             "open(sys.argv[-1], 'w').write('t,j1,j2,j3,segment\\n0,1,2,3,0\\n0.01,1,2,3,1\\n')\n"),
      20.0, two_segment_request());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(p.ok) << p.error;
  EXPECT_LT(s, 10.0) << "waited for the background sleep";
}

TEST(ExternalMethod, ProgramThatCannotStart) {
  const ExternalPlan p =
      run_external_method({"/nonexistent/furrow-method"}, 10.0, two_segment_request());
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error, "could not start '/nonexistent/furrow-method' (No such file or directory)");
}

TEST(ExternalMethod, MissingPlan) {
  const testing::ScratchDir dir;
  const ExternalPlan p =
      run_external_method(python(dir, "print('done')\n"), 10.0, two_segment_request());
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error, "the program exited with status 0 but wrote no PLAN.csv");
}

TEST(ExternalMethod, BadPlansAreOneLineErrorsNamingLineColumnAndValue) {
  const std::string h = "t,j1,j2,j3,segment\n";
  const std::string row0 = "0,1,2,3,0\n";
  const struct {
    std::string plan, error;
  } cases[] = {
      {"",
       "PLAN.csv: empty file, expected the header 't,x,y,z,qw,qx,qy,qz,segment' or "
       "'t,j1,j2,j3,segment'"},
      {"t,j1,j3,j2,segment\n" + row0 + "0.01,1,2,3,1\n",
       "PLAN.csv: line 1: expected the header 't,x,y,z,qw,qx,qy,qz,segment' or "
       "'t,j1,j2,j3,segment', got "
       "'t,j1,j3,j2,segment'"},
      {"t,j1,j2,j3\n0,1,2,3\n0.01,1,2,3\n", "got 't,j1,j2,j3'"},
      {h + row0 + "0.01,1,2,1\n", "PLAN.csv: line 3: expected 5 cells, got 4 (ragged row)"},
      {h + row0 + "0.01,1,2,3,1,\n", "PLAN.csv: line 3: expected 5 cells, got 6 (ragged row)"},
      {h + row0 + "0.01,1,nan,3,1\n",
       "PLAN.csv: line 3: column 'j2': value is nan, expected a finite number"},
      {h + row0 + "0.01,inf,2,3,1\n",
       "PLAN.csv: line 3: column 'j1': value is inf, expected a finite number"},
      {h + row0 + "0.01,1,2,abc,1\n",
       "PLAN.csv: line 3: column 'j3': expected a number, got 'abc'"},
      {h + row0 + "0.01,1,2,,1\n", "PLAN.csv: line 3: column 'j3': expected a number, got ''"},
      {h + row0 + "0.01,1e999,2,3,1\n",
       "PLAN.csv: line 3: column 'j1': value 1e999 is out of the range of a double"},
      {h + row0, "PLAN.csv: expected at least 2 samples, got 1"},
      {h + row0 + "0.02,1,2,3,1\n",
       "PLAN.csv: line 3: column 't': step 0.02 s (from 0 to 0.02) differs from the request's dt "
       "0.01 s"},
      {h + row0 + "0.01,1,2,3,0\n0.01,1,2,3,1\n",
       "PLAN.csv: line 4: column 't': step 0 s (from 0.01 to 0.01) differs from the request's dt "
       "0.01 s"},
      {h + row0 + "0.01,1,2,3,0\n0.02,1,2,3,0\n",
       "PLAN.csv: the last sample is in segment 0, so segment 1 ('scoop') has no sample"},
      {h + "0,1,2,3,1\n0.01,1,2,3,1\n",
       "PLAN.csv: line 2: column 'segment': 1 in the first sample, so segment 0 ('approach') has "
       "no sample"},
      {h + row0 + "0.01,1,2,3,1\n0.02,1,2,3,0\n0.03,1,2,3,1\n",
       "PLAN.csv: line 4: column 'segment': 0 after 1 (segments must not decrease)"},
      {h + row0 + "0.01,1,2,3,2\n",
       "PLAN.csv: line 3: column 'segment': expected a segment index 0..1, got '2'"},
      {h + row0 + "0.01,1,2,3,0.5\n",
       "PLAN.csv: line 3: column 'segment': expected a segment index 0..1, got '0.5'"},
      {h + row0 + "0.01,1,2,3,-1\n",
       "PLAN.csv: line 3: column 'segment': expected a segment index 0..1, got '-1'"},
  };
  for (const auto& c : cases) {
    const std::string error = plan_error(c.plan);
    EXPECT_NE(error.find(c.error), std::string::npos) << "plan:\n" << c.plan << "error: " << error;
  }
}

TEST(ExternalMethod, SegmentsSkippedInTheMiddle) {
  const testing::ScratchDir dir;
  ExternalRequest request = two_segment_request();
  request.segments.push_back({"lift", false});
  const ExternalPlan p = run_external_method(
      emit(dir, "t,j1,j2,j3,segment\n0,1,2,3,0\n0.01,1,2,3,0\n0.02,1,2,3,2\n"), 10.0, request);
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.error,
            "PLAN.csv: line 4: column 'segment': 2 after 0, so segment 1 ('scoop') has no sample");
}

TEST(ExternalMethod, ABadPlanQuotesStderrToo) {
  const testing::ScratchDir dir;
  const ExternalPlan p =
      run_external_method(python(dir,
                                 "sys.stderr.write('warning: 1 demo only\\n')\nopen(sys.argv[-1], "
                                 "'w').write('t,a\\n0,1\\n')\n"),
                          10.0, two_segment_request());
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.error.find("got 't,a' (stderr: warning: 1 demo only)"), std::string::npos) << p.error;
}

TEST(ExternalMethod, FurrowsOwnMistakesThrow) {
  ExternalRequest request = two_segment_request();
  EXPECT_THROW(run_external_method({"true"}, 0.0, request), Error);
  request.dt = 0.0;
  EXPECT_THROW(run_external_method({"true"}, 1.0, request), Error);
}

TEST(ExternalMethod, CheckExternalCommand) {
  const testing::ScratchDir dir;
  EXPECT_NO_THROW(check_external_command({"python3", "whatever.py"}));
  EXPECT_NO_THROW(check_external_command({"/bin/sh"}));
  const auto message = [](const std::vector<std::string>& command) {
    try {
      check_external_command(command);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"furrow-no-such-program"}),
            "command: 'furrow-no-such-program' not found in PATH");
  EXPECT_EQ(message({}), "command: expected a program and its arguments, got an empty list");
  EXPECT_EQ(message({""}), "command: the program's name is empty");
  EXPECT_EQ(message({dir.file("missing.py")}),
            "command: '" + dir.file("missing.py") + "' not found (No such file or directory)");
  EXPECT_EQ(message({dir.path()}), "command: '" + dir.path() + "' is not a regular file");
  const std::string script = dir.write("plain.py", "print(1)\n");
  EXPECT_NE(message({script}).find("' is not executable"), std::string::npos) << message({script});
  ::chmod(script.c_str(), 0755);
  EXPECT_NO_THROW(check_external_command({script}));
}

// ---- run_process, both overloads ----

TEST(RunProcess, PlainOverloadFeedsStdinAndCollectsBothStreams) {
  const std::string big(1 << 20, 'x');  // more than a pipe holds: stdin and stdout at once
  const ProcessResult r = run_process({"cat"}, big);
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, big);
  const ProcessResult e = run_process({"sh", "-c", "echo oops >&2; exit 4"});
  EXPECT_EQ(e.exit_code, 4);
  EXPECT_EQ(e.err, "oops\n");
  EXPECT_FALSE(e.timed_out);
  const ProcessResult missing = run_process({"furrow-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.spawn_error, ENOENT);
}

/// The lines `env` printed, as a set.
std::set<std::string> env_lines(const std::string& out) {
  std::set<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.insert(line);
  return lines;
}

// furrow's rendering sets LP_NUM_THREADS=0 for itself where the user had not set it; ctest runs
// this test a second time with the user's own (LP_NUM_THREADS=3), which a child does inherit
TEST(RunProcess, AChildGetsTheUsersEnvironmentWithoutWhatFurrowSetForItsRendering) {
  ASSERT_EQ(::setenv("FURROW_TEST_INHERITED", "yes", 1), 0);
  const ProcessResult r = run_process({"env"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::set<std::string> child = env_lines(r.out);
  EXPECT_EQ(child.count("FURROW_TEST_INHERITED=yes"), 1u);
  const char* ours = std::getenv("LP_NUM_THREADS");
  ASSERT_NE(ours, nullptr);
  const std::vector<std::string> furrows = sim::variables_set_for_rendering();
  if (furrows.empty()) {
    EXPECT_EQ(child.count("LP_NUM_THREADS=" + std::string(ours)), 1u) << r.out;
  } else {
    EXPECT_EQ(furrows, std::vector<std::string>{"LP_NUM_THREADS"});
    EXPECT_STREQ(ours, "0");
    for (const std::string& line : child) EXPECT_NE(line.rfind("LP_NUM_THREADS=", 0), 0u) << line;
  }
}

TEST(RunProcess, OptionsSetTheFolderAndTheTimeout) {
  const testing::ScratchDir dir;
  ProcessOptions o;
  o.cwd = dir.path();
  const ProcessResult r = run_process({"pwd"}, "", o);
  EXPECT_EQ(r.out, fs::canonical(dir.path()).string() + "\n");
  o.timeout_s = 0.2;
  const ProcessResult slow = run_process({"sleep", "10"}, "", o);
  EXPECT_TRUE(slow.timed_out);
  EXPECT_EQ(slow.signal, SIGKILL);
  EXPECT_EQ(slow.exit_code, -1);
  const ProcessResult big = run_process({"cat"}, std::string(1 << 20, 'y'), o);
  EXPECT_FALSE(big.timed_out);
  EXPECT_EQ(big.out.size(), size_t(1) << 20);
}

// ---- the example method ----

/// A small demonstration: 12 samples, 2 segments, awkward numbers (no short decimal form).
sim::Demonstration synthetic_demo(int target_id, const Eigen::Vector3d& target, double offset) {
  sim::Demonstration d;
  d.task = "digging";
  d.target_id = target_id;
  d.target = target;
  const int n = 12;
  d.joints.names = {"j3", "j1", "extra", "j2"};  // any order: the files follow joint_names
  d.joints.t.resize(n);
  d.joints.values.resize(n, 4);
  d.tool.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  d.tool.t.resize(n);
  d.tool.values.resize(n, 7);
  for (int k = 0; k < n; ++k) {
    d.joints.t(k) = d.tool.t(k) = 0.01 * k;
    d.joints.values.row(k) << offset + k / 3.0, std::sqrt(2.0) * k + offset, 99.0,
        -offset / 7.0 * k;
    d.tool.values.row(k) << offset + 0.1 * k, 1.0 / 3.0, std::exp(-k), 1, 0, 0, 0;
  }
  d.segment_names = {"approach", "scoop"};
  d.segment_end = {4, n - 1};
  return d;
}

TEST(ExternalMethod, WriteDemoFilesRoundTrips) {
  const testing::ScratchDir dir;
  const sim::Demonstration a = synthetic_demo(3, Eigen::Vector3d(0.1, 0.2, 0.3), 0.25);
  const std::vector<ExternalDemo> files = write_demo_files(dir.file("demos"), {&a}, kJoints);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].target_id, 3);
  EXPECT_EQ(files[0].target, a.target);
  EXPECT_EQ(files[0].segment_end, a.segment_end);
  EXPECT_TRUE(fs::path(files[0].joints_csv).is_absolute());
  const Trajectory joints = read_trajectory_csv(files[0].joints_csv);
  EXPECT_EQ(joints.names, kJoints);
  EXPECT_EQ(joints.t, a.joints.t);
  EXPECT_EQ(joints.values.col(0), a.joints.values.col(1));  // j1
  EXPECT_EQ(joints.values.col(1), a.joints.values.col(3));  // j2
  EXPECT_EQ(joints.values.col(2), a.joints.values.col(0));  // j3
  const Trajectory tool = read_trajectory_csv(files[0].tool_csv);
  EXPECT_EQ(tool.names, a.tool.names);
  EXPECT_EQ(tool.values, a.tool.values);
  EXPECT_THROW(write_demo_files(dir.file("demos"), {&a}, {"j1", "j4"}), Error);
}

TEST(ExternalMethod, NearestDemoExampleReplaysTheNearerDemonstrationExactly) {
  const testing::ScratchDir dir;
  const sim::Demonstration near = synthetic_demo(0, Eigen::Vector3d(0.5, 0.0, 0.25), 0.125);
  const sim::Demonstration far = synthetic_demo(24, Eigen::Vector3d(1.0, 0.0, 0.25), -0.5);
  ExternalRequest request = two_segment_request();
  request.demos = write_demo_files(dir.file("demos"), {&far, &near}, kJoints);
  const std::vector<std::string> command = {
      "python3", std::string(FURROW_SOURCE_DIR) + "/examples/methods/nearest_demo.py"};
  EXPECT_NO_THROW(check_external_command(command));
  for (const auto& [target, expected] :
       {std::pair{Eigen::Vector3d(0.55, 0.1, 0.25), &near},
        std::pair{Eigen::Vector3d(0.9, -0.1, 0.3), &far},
        std::pair{Eigen::Vector3d(0.75, 0.0, 0.25), &far}}) {  // a tie: first listed
    request.target = target;
    const ExternalPlan p = run_external_method(command, 30.0, request);
    ASSERT_TRUE(p.ok) << p.error;
    EXPECT_TRUE(p.joint_space);
    EXPECT_EQ(p.plan.names, kJoints);
    EXPECT_EQ(p.plan.t, expected->joints.t);
    EXPECT_EQ(p.plan.values.col(0), expected->joints.values.col(1));  // bit for bit
    EXPECT_EQ(p.plan.values.col(1), expected->joints.values.col(3));
    EXPECT_EQ(p.plan.values.col(2), expected->joints.values.col(0));
    EXPECT_EQ(p.segment_end, expected->segment_end);
  }
}

}  // namespace
}  // namespace furrow::io
