// Nothing lost: a suite killed with SIGKILL at a random point resumes to the byte-identical result;
// a journal whose last line was cut mid-write is repaired (the line dropped, its episode run
// again); a full disk or an unwritable output folder gives a clear error (exit 2, the file and the
// reason), keeps every finished episode and leaves no truncated final file; a second run into a
// folder that a run is using refuses through the lock file.
//
// The full-disk and read-only cases mount a small tmpfs (we run as root in CI); where mounting is
// not allowed they are skipped with the reason.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <regex>
#include <set>

#include "test_util.h"

namespace furrow {
namespace {

namespace fs = std::filesystem;
using testing::journal_episodes;
using testing::read_file;
using testing::run_furrow;
using testing::ScratchDir;
using testing::spawn_furrow;
using testing::wait_or_kill;

// 9 episodes, one task: a few seconds
const char* kSuite = R"(suite: crash
sessions: [2]
tasks: [seeding]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-1}
  - {method: proposed-2}
  - {method: pastor2009-1}
)";
constexpr long kEpisodes = 9;

// session 1 over two targets: 50 journal lines (several pages), fast since many databases pick the
// same demonstration and such episodes run once
const char* kLongJournalSuite = R"(suite: crash-long
sessions: [1]
tasks: [irrigation]
targets: [0, 12]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-db}
)";

/// The final files of a whole run (manifest.json and timings.csv hold timings and are left out).
const std::vector<std::string> kFinalFiles = {"episodes.csv", "summary.json", "report.md"};

std::mt19937 make_rng() {
  const char* env = std::getenv("FURROW_CRASH_SEED");
  const unsigned seed = env ? static_cast<unsigned>(std::stoul(env)) : std::random_device{}();
  std::printf("crash_safety_test: random seed %u (set FURROW_CRASH_SEED to replay)\n", seed);
  return std::mt19937(seed);
}

/// "ran N episode(s)" from furrow run's output, or -1.
long episodes_run(const std::string& output) {
  std::smatch m;
  if (std::regex_search(output, m, std::regex("ran (\\d+) episode\\(s\\)"))) return std::stol(m[1]);
  return -1;
}

/// The first `lines` whole lines of a text.
std::string head_lines(const std::string& text, long lines) {
  size_t end = 0;
  for (long i = 0; i < lines; ++i) end = text.find('\n', end) + 1;
  return text.substr(0, end);
}

/// Two files with the same bytes; else their sizes and the first line that differs.
::testing::AssertionResult same_file(const std::string& path, const std::string& reference) {
  if (!fs::exists(path)) return ::testing::AssertionFailure() << path << " is missing";
  const std::string a = read_file(path), b = read_file(reference);
  if (a == b) return ::testing::AssertionSuccess();
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const size_t line = a.rfind('\n', i == 0 ? 0 : i - 1);
  const size_t from = line == std::string::npos ? 0 : line + 1;
  return ::testing::AssertionFailure() << path << " (" << a.size() << " bytes) differs from " << reference << " ("
                                       << b.size() << " bytes) at byte " << i << ", in the line\n  got:  "
                                       << a.substr(from, a.find('\n', from) - from) << "\n  want: "
                                       << b.substr(from, b.find('\n', from) - from);
}

/// The lines of a text, sorted.
std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

/// Commas in a journal line: its index, the row's (as in episodes.csv's header), its check.
long journal_commas(const std::string& reference) {
  const std::string csv = read_file(reference + "/episodes.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  return 2 + std::count(header.begin(), header.end(), ',');
}

/// A journal is its header, then lines "<index>,<a row>,<check>", each ending with '\n';
/// returns the indices.
std::set<long> check_whole_journal(const std::string& journal, long commas) {
  std::set<long> indices;
  EXPECT_TRUE(journal.empty() || journal.back() == '\n') << "the journal ends in a partial line";
  EXPECT_EQ(journal.rfind("#furrow-journal {", 0), 0u) << "no header";
  std::istringstream in(journal);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    if (in.eof() && journal.back() != '\n') break;  // the partial line, reported above
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), commas) << "not a whole journal line: '" << line << "'";
    const long index = std::stol(line.substr(0, line.find(',')));
    EXPECT_TRUE(indices.insert(index).second) << "episode " << index << " is in the journal twice";
  }
  return indices;
}

/// No temporary file of an atomic write is left behind, and every final file there (plots
/// included: gnuplot's PNGs are deterministic) is whole: the same bytes as the reference's.
void expect_no_partial_final_files(const std::string& dir, const std::string& reference) {
  if (!fs::exists(dir)) return;  // killed during start-up, before the run writes anything
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "a temporary file was left: " << entry.path();
  }
  for (const std::string& f : kFinalFiles) {
    if (fs::exists(dir + "/" + f)) {
      EXPECT_TRUE(same_file(dir + "/" + f, reference + "/" + f)) << "a final file that is there must be whole";
    }
  }
  if (fs::exists(dir + "/plots")) {
    for (const auto& entry : fs::directory_iterator(dir + "/plots")) {
      if (entry.path().extension() != ".png") continue;
      EXPECT_TRUE(same_file(entry.path().string(), reference + "/plots/" + entry.path().filename().string()));
    }
  }
}

/// The plots of a folder, by name.
std::set<std::string> plots_of(const std::string& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir + "/plots")) return names;
  for (const auto& entry : fs::directory_iterator(dir + "/plots")) names.insert(entry.path().filename().string());
  return names;
}

/// A reference: the suite run once, uninterrupted.
std::string reference_run(const ScratchDir& dir, const std::string& suite) {
  const std::string out = dir.file("reference");
  const auto r = run_furrow("run " + suite + " --jobs 2 --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(read_file(out + "/episodes.csv").empty());
  return out;
}

/// Starts `furrow run` and SIGKILLs it once its journal holds `lines` whole lines and a further
/// `delay_ms` has passed. Returns true if it was killed (false: it finished first).
bool run_and_kill(const std::string& suite, const std::string& out, bool resume, long lines, int delay_ms) {
  std::vector<std::string> args = {"run", suite, "--jobs", "2", "--out", out};
  if (resume) args.push_back("--resume");
  const pid_t pid = spawn_furrow(args, out + ".log");
  EXPECT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  while (journal_episodes(read_file(out + "/journal.csv")) < lines) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "the journal never reached " << lines << " lines";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

TEST(CrashSafety, KillNineAtRandomPointsThenResumeGivesTheUninterruptedResult) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  std::mt19937 rng = make_rng();
  const std::string out = dir.file("killed");
  // kill the first run, then the resumed run, each at a random point (by finished episodes, then
  // a random delay: during start-up, between episodes, during a journal write, or while the final
  // files are written). The first kill must leave episodes to run, so that the resumed run has
  // work to finish; a first run killed after its last journal line is tried again from scratch.
  long kills = 0;
  for (int round = 0; round < 2; ++round) {
    const long before = journal_episodes(read_file(out + "/journal.csv"));
    for (int attempt = 0; attempt < 4; ++attempt) {
      const long lines = before + std::uniform_int_distribution<long>(0, std::max(0L, kEpisodes - before - 3))(rng);
      const int delay = std::uniform_int_distribution<int>(0, 400)(rng);
      SCOPED_TRACE("round " + std::to_string(round) + ": kill after " + std::to_string(lines) + " lines + " +
                   std::to_string(delay) + " ms");
      const bool first = round == 0;
      if (first) fs::remove_all(out);
      if (run_and_kill(suite, out, /*resume=*/!first, lines, delay) &&
          !(first && journal_episodes(read_file(out + "/journal.csv")) == kEpisodes)) {
        ++kills;
        break;
      }
    }
    const std::string journal = read_file(out + "/journal.csv");
    std::printf("round %d: killed with %ld whole journal line(s)\n", round, journal_episodes(journal));
    expect_no_partial_final_files(out, ref);
  }
  ASSERT_EQ(kills, 2) << "furrow finished before it could be killed";
  // a stale lock file (its owner died) must not stop --resume; after a kill while the final files
  // were written (the whole journal kept), the resume runs no episode and writes them
  const long kept = journal_episodes(read_file(out + "/journal.csv"));
  const auto resumed = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(episodes_run(resumed.output), kEpisodes - kept) << resumed.output;
  EXPECT_EQ(check_whole_journal(read_file(out + "/journal.csv"), journal_commas(ref)).size(), static_cast<size_t>(kEpisodes));
  for (const std::string& f : kFinalFiles) {
    EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
  }
}

TEST(CrashSafety, AJournalCutMidLineIsRepairedAndThatEpisodeRunsAgain) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  const std::string journal = read_file(ref + "/journal.csv");
  ASSERT_EQ(journal_episodes(journal), kEpisodes);
  const std::string whole = head_lines(journal, kEpisodes);  // the header and all but the last episode
  const std::string last = journal.substr(whole.size());  // with its '\n'
  // cut inside the index, just after the comma, mid-row, and all but the newline
  for (const size_t cut : {size_t{1}, last.find(',') + 1, last.size() / 2, last.size() - 1}) {
    SCOPED_TRACE("last line cut to " + std::to_string(cut) + " of " + std::to_string(last.size()) + " bytes");
    const std::string out = dir.file("cut" + std::to_string(cut));
    fs::create_directories(out);
    std::ofstream(out + "/journal.csv", std::ios::binary) << whole << last.substr(0, cut);
    const auto r = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(episodes_run(r.output), 1) << "only the cut episode runs again: " << r.output;
    const std::string repaired = read_file(out + "/journal.csv");
    EXPECT_EQ(check_whole_journal(repaired, journal_commas(ref)).size(), static_cast<size_t>(kEpisodes));
    // the finished lines are kept, the cut one is gone, and its episode's line is back, whole and
    // the same as before (the order of the lines may change)
    EXPECT_EQ(sorted_lines(repaired), sorted_lines(journal));
    for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
  }
}

/// A tmpfs mounted for one test (unmounted at its end).
class Tmpfs {
 public:
  Tmpfs(const std::string& path, const std::string& options) : path_(path) {
    fs::create_directories(path);
    if (::mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) != 0) error_ = std::strerror(errno);
  }
  ~Tmpfs() {
    if (error_.empty()) ::umount2(path_.c_str(), MNT_DETACH);
  }
  /// "" if mounted, else why not
  const std::string& error() const { return error_; }
  bool remount(bool read_only) const {
    return ::mount("tmpfs", path_.c_str(), "tmpfs", MS_REMOUNT | (read_only ? MS_RDONLY : 0), nullptr) == 0;
  }
  /// Fills the file system with `filler` until exactly `pages` free blocks are left.
  void leave_free(long pages, const std::string& filler) const {
    fs::remove(filler);
    struct statvfs s {};
    ASSERT_EQ(::statvfs(path_.c_str(), &s), 0);
    const long free_now = static_cast<long>(s.f_bavail);
    ASSERT_GE(free_now, pages);
    std::ofstream(filler, std::ios::binary) << std::string(static_cast<size_t>(free_now - pages) * s.f_frsize, 'x');
    ASSERT_EQ(::statvfs(path_.c_str(), &s), 0);
    ASSERT_EQ(static_cast<long>(s.f_bavail), pages);
  }

 private:
  std::string path_, error_;
};

#define MOUNT_OR_SKIP(t)                                                                                   \
  if (!(t).error().empty()) GTEST_SKIP() << "cannot mount a tmpfs here (" << (t).error()                    \
                                         << "); this test needs root with CAP_SYS_ADMIN, as in CI"

TEST(CrashSafety, AFullDiskMidRunIsAClearErrorThatKeepsFinishedEpisodes) {
  const ScratchDir dir;
  const std::string suite = dir.write("long.yaml", kLongJournalSuite);
  const std::string ref = reference_run(dir, suite);
  const std::string journal = read_file(ref + "/journal.csv");
  const long n = journal_episodes(journal);
  ASSERT_GT(journal.size(), 2 * 4096u) << "the journal must span pages to fill the disk mid-run";
  const Tmpfs disk(dir.file("disk"), "size=256k");
  MOUNT_OR_SKIP(disk);
  // with a few free pages the journal runs out of room partway; try until that happened once
  bool mid_run = false;
  for (long pages = 2; pages <= 8 && !mid_run; ++pages) {
    SCOPED_TRACE(std::to_string(pages) + " free page(s)");
    const std::string out = dir.file("disk/out");
    fs::remove_all(out);
    disk.leave_free(pages, dir.file("disk/filler"));
    const auto full = run_furrow("run " + suite + " --jobs 2 --out " + out);
    if (full.exit_code == 0) break;  // it all fit: nothing more to learn from more room
    EXPECT_EQ(full.exit_code, 2) << full.output;
    EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
    const std::string kept_text = read_file(out + "/journal.csv");
    const long kept = journal_episodes(kept_text);
    if (full.output.find("journal.csv") != std::string::npos) {
      mid_run = kept > 0;
    }
    std::printf("%ld free page(s): exit %d, %ld of %ld episodes kept: %s", pages, full.exit_code, kept, n,
                full.output.substr(full.output.rfind('\n', full.output.size() - 2) + 1).c_str());
    for (const std::string& f : kFinalFiles) EXPECT_FALSE(fs::exists(out + "/" + f)) << f << " of an unfinished run";
    expect_no_partial_final_files(out, ref);
    // room again: --resume runs only what is missing and gives the uninterrupted result
    fs::remove(dir.file("disk/filler"));
    const auto resumed = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(episodes_run(resumed.output), n - kept) << resumed.output;
    for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
  }
  EXPECT_TRUE(mid_run) << "no free-space setting made the journal fail with finished episodes in it";
}

TEST(CrashSafety, AFullDiskWhileWritingTheFinalFilesLeavesNoneTruncated) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  const Tmpfs disk(dir.file("disk"), "size=4m");
  MOUNT_OR_SKIP(disk);
  // every episode is in the journal: the run only writes the final files (the small ones first,
  // then the plots). Sweep the free space from none up to enough, page by page at first, so that
  // each write in turn is the one that finds the disk full.
  std::vector<long> sweep;
  for (long pages = 0; pages < 12; ++pages) sweep.push_back(pages);
  for (long pages = 12; pages <= 1000; pages += pages / 4) sweep.push_back(pages);
  int failures = 0;
  bool finished = false;
  for (const long pages : sweep) {
    if (finished) break;
    SCOPED_TRACE(std::to_string(pages) + " free page(s)");
    const std::string out = dir.file("disk/out");
    fs::remove(dir.file("disk/filler"));
    fs::remove_all(out);
    fs::create_directories(out);
    fs::copy_file(ref + "/journal.csv", out + "/journal.csv");
    disk.leave_free(pages, dir.file("disk/filler"));
    const auto r = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
    std::printf("%ld free page(s): exit %d%s", pages, r.exit_code,
                r.exit_code == 0 ? "\n" : (": " + r.output.substr(r.output.rfind('\n', r.output.size() - 2) + 1)).c_str());
    EXPECT_EQ(sorted_lines(read_file(out + "/journal.csv")), sorted_lines(read_file(ref + "/journal.csv")))
        << "the journal must be kept";
    expect_no_partial_final_files(out, ref);
    if (r.exit_code == 0) {
      finished = true;
      for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
      EXPECT_EQ(plots_of(out), plots_of(ref)) << "a run that succeeds has drawn every plot";
    } else {
      ++failures;
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find(out), std::string::npos) << "the error names the file: " << r.output;
    }
  }
  EXPECT_TRUE(finished) << "never finished, even with " << sweep.back() << " free pages";
  EXPECT_GE(failures, 2) << "the sweep must hit the disk being full";
}

TEST(CrashSafety, AReadOnlyOutputFolderIsAClearErrorThatKeepsTheJournal) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  const Tmpfs disk(dir.file("ro"), "size=1m");
  MOUNT_OR_SKIP(disk);
  // an interrupted run's folder (4 finished episodes) on a file system that became read-only
  const std::string out = dir.file("ro/out");
  fs::create_directories(out);
  const std::string kept = head_lines(read_file(ref + "/journal.csv"), 1 + 4);  // the header, 4 episodes
  std::ofstream(out + "/journal.csv", std::ios::binary) << kept;
  ASSERT_TRUE(disk.remount(true)) << std::strerror(errno);
  const auto r = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(out), std::string::npos) << "the error names the folder or file: " << r.output;
  EXPECT_EQ(read_file(out + "/journal.csv"), kept);
  // a new output folder there cannot even be created
  const auto fresh = run_furrow("run " + suite + " --out " + dir.file("ro/new"));
  EXPECT_EQ(fresh.exit_code, 2) << fresh.output;
  EXPECT_NE(fresh.output.find(dir.file("ro/new")), std::string::npos) << fresh.output;
  EXPECT_NE(fresh.output.find("Read-only file system"), std::string::npos) << fresh.output;
  // writable again: --resume finishes the suite with the uninterrupted result
  ASSERT_TRUE(disk.remount(false)) << std::strerror(errno);
  const auto resumed = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(episodes_run(resumed.output), kEpisodes - 4) << resumed.output;
  for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
}

TEST(CrashSafety, AnImmutableOutputFolderIsAClearErrorWithNoFinalFiles) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  // every episode finished, but no file can be created in the folder (chattr +i: root is refused
  // too, unlike with permission bits)
  const std::string out = dir.file("frozen");
  fs::create_directories(out);
  fs::copy_file(ref + "/journal.csv", out + "/journal.csv");
  if (testing::run_command("chattr +i " + out).exit_code != 0) {
    GTEST_SKIP() << "chattr +i is not possible here (needs CAP_LINUX_IMMUTABLE and a file system with it)";
  }
  struct Thaw {
    std::string path;
    ~Thaw() { testing::run_command("chattr -i " + path); }
  } thaw{out};
  const auto r = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("Operation not permitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(out), std::string::npos) << r.output;
  EXPECT_EQ(read_file(out + "/journal.csv"), read_file(ref + "/journal.csv"));
  for (const std::string& f : kFinalFiles) EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
  ASSERT_EQ(testing::run_command("chattr -i " + out).exit_code, 0);
  const auto resumed = run_furrow("run " + suite + " --jobs 2 --resume --out " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(episodes_run(resumed.output), 0) << resumed.output;
  for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
}

TEST(CrashSafety, ASecondRunIntoTheSameFolderRefusesThroughTheLock) {
  const ScratchDir dir;
  const std::string suite = dir.write("crash.yaml", kSuite);
  const std::string ref = reference_run(dir, suite);
  const std::string out = dir.file("shared");
  const pid_t first = spawn_furrow({"run", suite, "--jobs", "1", "--out", out}, dir.file("first.log"));
  ASSERT_GT(first, 0);
  // wait until the first run is journaling (so it surely holds the lock)
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (journal_episodes(read_file(out + "/journal.csv")) < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GE(journal_episodes(read_file(out + "/journal.csv")), 1) << read_file(dir.file("first.log"));
  for (const std::string flags : {" --resume", ""}) {
    const auto second = run_furrow("run " + suite + " --jobs 1" + flags + " --out " + out);
    EXPECT_EQ(second.exit_code, 2) << second.output;
    if (flags.empty()) continue;  // without --resume the journal alone already refuses
    EXPECT_NE(second.output.find("locked"), std::string::npos) << second.output;
    EXPECT_NE(second.output.find(std::to_string(first)), std::string::npos)
        << "the message names the other run's pid " << first << ": " << second.output;
  }
  const int status = wait_or_kill(first, 120);
  ASSERT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(dir.file("first.log"));
  EXPECT_EQ(check_whole_journal(read_file(out + "/journal.csv"), journal_commas(ref)).size(), static_cast<size_t>(kEpisodes));
  EXPECT_EQ(journal_episodes(read_file(out + "/journal.csv")), kEpisodes) << "the refused runs wrote nothing";
  for (const std::string& f : kFinalFiles) EXPECT_TRUE(same_file(out + "/" + f, ref + "/" + f));
  // the lock goes with its run, and so does its file
  EXPECT_FALSE(std::filesystem::exists(out + "/.lock"));
  const auto after = run_furrow("run " + suite + " --resume --out " + out);
  EXPECT_EQ(after.exit_code, 0) << after.output;
  EXPECT_EQ(episodes_run(after.output), 0) << after.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/.lock"));
}

}  // namespace
}  // namespace furrow
