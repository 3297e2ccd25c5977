#include "furrow/suite/suite.h"

#include <fcntl.h>
#include <malloc.h>
#include <mujoco/mujoco.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/episode/episode_row.h"
#include "furrow/io/files.h"
#include "furrow/suite/journal.h"
#include "furrow/io/model_check.h"
#include "furrow/io/process.h"
#include "furrow/render/episode_renderer.h"
#include "furrow/io/task_yaml.h"
#include "furrow/io/yaml_reader.h"
#include "furrow/planner/error.h"
#include "furrow/sim/judge.h"
#include "furrow/sim/model.h"
#include "furrow/io/progress.h"
#include "suite_results.h"

namespace furrow::suite {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The episode's line of episodes.csv.
std::string row(const Episode& e, const episode::EpisodeResult& r) {
  return episode::format_row(episode::make_row(e.session, e.spec, e.seed, r));
}

/// The checkout's git revision, or "unknown" (git started with an argv, never a shell).
std::string git_revision() {
  const io::ProcessResult r = io::run_process({"git", "-C", FURROW_MODEL_DIR, "rev-parse", "HEAD"});
  const std::string line = r.exit_code == 0 ? r.out.substr(0, r.out.find('\n')) : "";
  return line.empty() ? "unknown" : line;
}

/// manifest.json: what produced these results (suite, fingerprint, seeds, revision, versions,
/// machine, time). Written when a run starts (it marks the folder as furrow's) and when it ends.
void write_manifest(const SuiteSpec& suite, const Fingerprint& fp, const RunOptions& o, const RunStats& stats,
                    const std::string& gl) {
  nlohmann::json m;
  m["suite"] = suite.name;
  m["suite_file"] = suite.source;
  m["fingerprint"] = fp.hash;
  m["fingerprint_parts"] = fp.parts;
  m["complete"] = stats.complete;
  m["demo_seeds"] = suite.demo_seeds;
  m["git_revision"] = git_revision();
  m["versions"] = {{"mujoco", mj_version()},
                   {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                 std::to_string(EIGEN_MINOR_VERSION)},
                   {"compiler", __VERSION__}};
  struct utsname u {};
  m["machine"] = ::uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  m["cores"] = std::thread::hardware_concurrency();
  m["jobs"] = o.jobs;
  m["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
  m["gl_renderer"] = gl;
  m["render_policy"] = o.render;
  m["episodes_run"] = stats.ran;
  m["recordings_checked"] = stats.checked;
  m["recordings_retaken"] = stats.retaken;  // of those, the ones not clean at first (sim::kMaxTakes)
  m["wall_time_s"] = stats.wall_s;  // the episodes and the results, without rendering
  m["render_time_s"] = stats.render_s;
  m["episodes_per_second"] = stats.wall_s > 0.0 ? stats.ran / stats.wall_s : 0.0;
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  m["peak_memory_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  io::write_file_atomically(io::path_under(o.out, "manifest.json"), m.dump(2) + "\n");
}

/// What marks a folder as furrow's results (io::check_output_folder).
const std::vector<std::pair<std::string, std::string>> kResultsMarkers = {{"manifest.json", "\"fingerprint\":"},
                                                                         {"journal.csv", "#furrow-journal "}};

/// Refuses a suite too big to list in memory or, split in `shards` (0: not run), to run at once.
void check_size(const SuiteSpec& suite, int shards) {
  const long n = count_episodes(suite);
  if (n > kMaxSuiteEpisodes) {
    throw Error(suite.source + ": the suite has " + std::to_string(n) + " episodes, more than the " +
                std::to_string(kMaxSuiteEpisodes) + " furrow lists at once: fewer targets, seeds or methods, or a smaller grid");
  }
  const long per_run = shards > 0 ? (n + shards - 1) / shards : 0;
  if (per_run > kMaxRunEpisodes) {
    const long k = (n + kMaxRunEpisodes - 1) / kMaxRunEpisodes;
    throw Error(suite.source + ": this run would hold " + std::to_string(per_run) + " of the suite's " +
                std::to_string(n) + " episodes, more than " + std::to_string(kMaxRunEpisodes) +
                " in one run: split it with --shard 1/" + std::to_string(k) + " .. --shard " + std::to_string(k) + "/" +
                std::to_string(k) + ", then furrow merge");
  }
}

/// Checks each journal row (journal::RowCheck): an index of an episode `held` holds (empty: any of
/// the suite's; else this shard's, `shard` "I/N") whose row is that episode's (session, task,
/// method, database, guard, seed, target).
journal::RowCheck row_check(const std::vector<Episode>& episodes, const std::vector<bool>& held = {},
                            const std::string& shard = "") {
  return [&episodes, held, shard](long i, const std::string& text, const std::string& where) {
    if (i < 0 || i >= long(episodes.size())) {
      throw Error(where + ": episode index " + std::to_string(i) + " is outside the suite's 0.." +
                  std::to_string(long(episodes.size()) - 1));
    }
    if (!held.empty() && !held[size_t(i)]) {
      throw Error(where + ": episode " + std::to_string(i) + " is not shard " + shard + "'s (furrow run --shard)");
    }
    const episode::EpisodeRow r = episode::parse_row(text, where);
    const Episode& e = episodes[size_t(i)];
    if (r.session != e.session || r.task != e.task || r.method != e.spec.column() || r.db_size != e.spec.db_size ||
        r.workspace_guard != e.spec.workspace_guard || r.demo_seed != e.seed || r.target_id != e.target) {
      throw Error(where + ": the row is not the suite's episode " + std::to_string(i) + " (session " +
                  std::to_string(e.session) + ", " + e.task + ", " + e.spec.label() + ", seed " +
                  std::to_string(e.seed) + ", target " + std::to_string(e.target) + ")");
    }
  };
}

/// Which shard of `shards` (1..shards) runs each episode, by index, from shard_order().
std::vector<int> shard_of(const std::vector<long>& order, int shards) {
  const long n = static_cast<long>(order.size());
  std::vector<int> of(order.size());
  int shard = 1;
  for (long k = 0; k < n; ++k) {
    while (k >= n * shard / shards) ++shard;
    of[size_t(order[size_t(k)])] = shard;
  }
  return of;
}

/// Refuses (before anything is written) an output of a run in `out` that is a symbolic link: the
/// files furrow writes there, plots/ and its PNGs.
void refuse_linked_outputs(const std::string& out) {
  for (const char* f : {"journal.csv", "timings.csv", "manifest.json", "suite.yaml", "episodes.csv", "summary.json",
                        "report.md", "index.html", "plots", "renders", "tasks", ".lock"}) {
    io::refuse_symlink(out + "/" + f);
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(out + "/plots", ec)) return;
  for (const auto& e : std::filesystem::directory_iterator(out + "/plots", ec)) io::refuse_symlink(e.path().string());
}

/// Refuses a journal whose suite (its keys and seeds, not its files) is not `fp`'s.
void check_same_suite(const journal::Header& h, const Fingerprint& fp, const std::string& path) {
  nlohmann::json a, b;
  for (const auto& [key, value] : h.parts.items()) {
    if (key.rfind("suite.", 0) == 0) a[key] = value;
  }
  for (const auto& [key, value] : fp.parts.items()) {
    if (key.rfind("suite.", 0) == 0) b[key] = value;
  }
  if (a != b) {
    throw Error(path + ": the journal ran another suite than its folder's suite.yaml: " +
                fingerprint_difference(a, b, "in the journal", "in suite.yaml"));
  }
}

/// Refuses a journal of another run: another fingerprint, or another shard.
void check_identity(const journal::Header& h, const Fingerprint& fp, const std::string& shard,
                    const std::string& path) {
  if (h.fingerprint != fp.hash) {
    throw Error(path + ": the journal is another run's: " +
                fingerprint_difference(h.parts, fp.parts, "in the journal", "now") +
                "; resume it with what it ran, or start a new --out");
  }
  if (h.shard != shard) {
    throw Error(path + ": the journal is shard " + h.shard + "'s, this run is shard " + shard +
                "'s; use that shard's --shard, or another --out");
  }
}

/// A suite's task file `n`: relative to the suite file's folder, and resolving (symbolic links
/// followed) to a plain file inside it, as a task's scene stays beside the task.
std::string suite_task_file(const io::YamlReader& r, const YAML::Node& n, const std::string& suite_path) {
  const std::string t = r.string(n, "tasks");
  const fs::path folder = fs::path(suite_path).parent_path().empty() ? "." : fs::path(suite_path).parent_path();
  const std::string file = (folder / t).string();
  std::error_code ec;
  if (!io::path_exists(file)) r.fail(n, "tasks", "no such task file '" + io::printable(file) + "'");
  if (fs::path(t).is_absolute() || !io::resolves_inside(file, folder.string())) {
    r.fail(n, "tasks", "'" + io::printable(t) + "' leaves the suite file's folder");
  }
  if (!fs::is_regular_file(file, ec)) r.fail(n, "tasks", "'" + io::printable(t) + "' is not a plain file");
  return fs::canonical(file).string();
}

}  // namespace

episode::MethodSpec method_of(const episode::EpisodeRow& row, const SuiteSpec& suite) {
  for (episode::MethodSpec m : suite.methods) {
    if (m.column() == row.method) {
      m.db_size = row.db_size;
      m.workspace_guard = row.workspace_guard;
      return m;
    }
  }
  return episode::MethodSpec(row.method, row.db_size, row.workspace_guard);
}

SuiteSpec load_suite(const std::string& name_or_path) {
  std::string path = name_or_path;
  if (!io::path_exists(path)) {
    // a name of models/suites/, or else a file that is not there
    if (!io::is_valid_name(name_or_path)) throw Error("suite '" + io::printable(name_or_path) + "': no such file");
    path = std::string(FURROW_MODEL_DIR) + "/suites/" + name_or_path + ".yaml";
    if (!io::path_exists(path)) {
      throw Error("suite '" + name_or_path + "': no such file and no models/suites/" + name_or_path + ".yaml");
    }
  }
  const io::YamlReader r(path);
  const YAML::Node& root = r.root();
  r.check_keys(root, "", {"suite", "sessions", "tasks", "targets", "demo_seeds", "workspace_guard",
                          "methods", "dbt_minutes_per_demo", "render", "grid", "fit"});
  SuiteSpec s;
  s.source = path;
  if (root["grid"]) {
    const YAML::Node g = root["grid"];
    r.check_keys(g, "grid", {"rows", "columns", "extent"});
    for (auto [key, field] : {std::pair{"rows", &s.grid.rows}, {"columns", &s.grid.columns}}) {
      if (!g[key]) continue;
      *field = r.integer(g[key], std::string("grid.") + key);
      if (*field < 3 || *field > 101 || *field % 2 == 0) {
        r.fail(g[key], std::string("grid.") + key, "expected an odd number 3..101 (the grid has a middle), got " + g[key].Scalar());
      }
    }
    if (g["extent"]) {
      s.grid.extent = r.number(g["extent"], "grid.extent");
      if (!(s.grid.extent > 0.0 && s.grid.extent <= 4.0)) {
        r.fail(g["extent"], "grid.extent", "expected a factor in (0, 4] of the task grid's span, got " + g["extent"].Scalar());
      }
    }
  }
  if (root["fit"]) s.fit = io::read_fit(r, root["fit"], "fit");
  const int n_targets = s.n_targets();
  s.name = r.name(r.child(root, "", "suite"), "suite");  // results/<suite>, a baseline's file name, plot titles
  for (const auto& kv : root) {
    if (kv.first.Scalar() != "render") s.document[kv.first.Scalar()] = io::normalised(kv.second);
  }
  const auto list = [&](const char* key) {
    const YAML::Node n = r.child(root, "", key);
    if (!n.IsSequence() || n.size() == 0) r.fail(n, key, "expected a non-empty list");
    return n;
  };
  // a value twice would count its episodes twice
  const auto unique = [&](const auto& values, const YAML::Node& n, const std::string& key) {
    if (std::find(values.begin(), values.end(), values.back()) != values.end() - 1) {
      r.fail(n, key, "'" + io::printable(n.IsScalar() ? n.Scalar() : key) + "' is listed twice");
    }
  };
  for (const YAML::Node& n : list("sessions")) {
    const int v = r.integer(n, "sessions");
    if (v < 1 || v > 3) r.fail(n, "sessions", "expected 1, 2 or 3, got " + n.Scalar());
    s.sessions.push_back(v);
    unique(s.sessions, n, "sessions");
  }
  const std::vector<std::string> known = io::task_names();
  for (const YAML::Node& n : list("tasks")) {
    const std::string t = r.string(n, "tasks");
    if (t.find('/') == std::string::npos && fs::path(t).extension() != ".yaml") {
      const std::string name = r.name(n, "tasks");
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        r.fail(n, "tasks", "unknown task '" + name + "' (a task of models/tasks/, or a task file's path ending in .yaml)");
      }
      s.tasks.push_back(name);
    } else {
      const std::string file = suite_task_file(r, n, path);
      const std::string name = io::load_task(file).name;
      if (std::find(known.begin(), known.end(), name) != known.end()) {
        r.fail(n, "tasks", "the task file '" + io::printable(t) + "' is named '" + name +
                               "', a task of models/tasks/: give it a name of its own");
      }
      s.task_files[name] = file;
      s.tasks.push_back(name);
    }
    unique(s.tasks, n, "tasks");
  }
  // the names, not where the files are: their bytes are in the fingerprint, and the results'
  // copy of the suite names its copies of them
  if (!s.task_files.empty()) s.document["tasks"] = s.tasks;
  if (root["targets"]) {
    for (const YAML::Node& n : list("targets")) {
      const int v = r.integer(n, "targets");
      if (v < 0 || v >= n_targets) {
        r.fail(n, "targets", "expected a target id in 0.." + std::to_string(n_targets - 1) + ", got " + n.Scalar());
      }
      s.targets.push_back(v);
      unique(s.targets, n, "targets");
    }
  }
  for (const YAML::Node& n : list("demo_seeds")) {
    s.demo_seeds.push_back(r.seed(n, "demo_seeds"));
    unique(s.demo_seeds, n, "demo_seeds");
  }
  for (const YAML::Node& n : list("workspace_guard")) {
    s.guards.push_back(r.boolean(n, "workspace_guard"));
    unique(s.guards, n, "workspace_guard");
  }
  const YAML::Node methods = list("methods");
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string key = "methods[" + std::to_string(i) + "]";
    const YAML::Node& entry = methods[i];
    r.check_keys(entry, key, {"method", "db_size", "name", "command", "demos", "timeout_s"});  // a map first
    episode::MethodSpec m;
    m.method = r.name(r.child(entry, key, "method"), key + ".method");
    if (m.method == episode::kExternal) {
      r.check_keys(entry, key, {"method", "name", "command", "demos", "timeout_s"});
      m.name = r.name(r.child(entry, key, "name"), key + ".name");
      const YAML::Node command = r.child(entry, key, "command");
      if (!command.IsSequence() || command.size() == 0) r.fail(command, key + ".command", "expected a list: the program, then its arguments");
      for (size_t a = 0; a < command.size(); ++a) m.command.push_back(r.string(command[a], key + ".command[" + std::to_string(a) + "]"));
      const YAML::Node demos = r.child(entry, key, "demos");
      if (!demos.IsSequence() || demos.size() == 0) r.fail(demos, key + ".demos", "expected a non-empty list of target ids");
      for (size_t d = 0; d < demos.size(); ++d) {
        const std::string at = key + ".demos[" + std::to_string(d) + "]";
        m.demos.push_back(r.integer(demos[d], at));
        if (m.demos.back() < 0 || m.demos.back() >= n_targets) {
          r.fail(demos[d], at, "expected a target id in 0.." + std::to_string(n_targets - 1) + ", got " + demos[d].Scalar());
        }
        unique(m.demos, demos[d], at);
      }
      if (entry["timeout_s"]) {
        m.timeout_s = r.number(entry["timeout_s"], key + ".timeout_s");
        if (!(m.timeout_s > 0.0 && m.timeout_s <= 3600.0)) {
          r.fail(entry["timeout_s"], key + ".timeout_s", "expected seconds in (0, 3600], got " + entry["timeout_s"].Scalar());
        }
      }
    } else {
      r.check_keys(entry, key, {"method", "db_size"});
    }
    if (entry["db_size"]) {
      m.db_size = r.integer(entry["db_size"], key + ".db_size");
      if (m.db_size < 1 || m.db_size > n_targets) {
        r.fail(entry["db_size"], key + ".db_size",
               "expected 1.." + std::to_string(n_targets) + " demonstrations, got " + entry["db_size"].Scalar());
      }
    }
    if (m.method == "conventional-db" && m.db_size == 0 &&
        std::find(s.sessions.begin(), s.sessions.end(), 1) == s.sessions.end()) {
      r.fail(methods[i], key, "conventional-db without db_size takes M_i from session 1, which the suite does not run");
    }
    try {
      sim::TaskSpec on_grid;  // the suite's grid
      on_grid.rows = s.grid.rows;
      on_grid.columns = s.grid.columns;
      if (!(m.method == "conventional-db" && m.db_size == 0)) episode::validate(m, on_grid);
    } catch (const Error& e) {
      r.fail(methods[i], key, e.what());
    }
    for (const episode::MethodSpec& other : s.methods) {
      if (other.label() == m.label()) r.fail(methods[i], key, "'" + m.label() + "' is listed twice");
    }
    s.methods.push_back(m);
  }
  if (root["dbt_minutes_per_demo"]) {
    s.dbt_minutes_per_demo = r.number(root["dbt_minutes_per_demo"], "dbt_minutes_per_demo");
    if (s.dbt_minutes_per_demo < 0.0) {
      r.fail(root["dbt_minutes_per_demo"], "dbt_minutes_per_demo", "expected minutes >= 0, got " + root["dbt_minutes_per_demo"].Scalar());
    }
  }
  if (root["render"]) {
    s.render = r.string(root["render"], "render");
    if (s.render != "none" && s.render != "failures" && s.render != "sample" && s.render != "all") {
      r.fail(root["render"], "render", "expected none, failures, sample or all, got '" + s.render + "'");
    }
  }
  return s;
}

sim::TaskSpec on_grid(sim::TaskSpec task, const SuiteSpec& suite) {
  const GridSpec& g = suite.grid;
  if (g.rows == task.rows && g.columns == task.columns && g.extent == 1.0) return task;
  const auto corner = [&](int id, int rows, int columns) {  // the corner of `id`, on another grid
    const int r = id / task.columns == 0 ? 0 : rows - 1, c = id % task.columns == 0 ? 0 : columns - 1;
    return r * columns + c;
  };
  for (int b : task.boundary_targets) {
    if ((b / task.columns) % (task.rows - 1) != 0 || (b % task.columns) % (task.columns - 1) != 0) {
      throw Error(task.source + ": boundary target " + std::to_string(b) + " is not a corner; a suite grid keeps corners");
    }
  }
  const Eigen::Vector3d middle = task.grid_origin + 0.5 * (task.rows - 1) * task.row_step + 0.5 * (task.columns - 1) * task.column_step;
  const Eigen::Vector3d row_step = task.row_step * g.extent * (task.rows - 1) / (g.rows - 1);
  const Eigen::Vector3d column_step = task.column_step * g.extent * (task.columns - 1) / (g.columns - 1);
  for (int& b : task.boundary_targets) b = corner(b, g.rows, g.columns);
  task.grid_origin = middle - 0.5 * (g.rows - 1) * row_step - 0.5 * (g.columns - 1) * column_step;
  task.row_step = row_step;
  task.column_step = column_step;
  task.rows = g.rows;
  task.columns = g.columns;
  task.middle_target = (g.rows / 2) * g.columns + g.columns / 2;
  for (int id = 0; id < task.n_targets(); ++id) {
    const Eigen::Vector3d p = task.target(id);
    if (task.workspace.violation(p) > 0.0) {
      throw Error(suite.source + ": key 'grid': target " + std::to_string(id) + " of " + task.name + " at (" +
                  io::format_double(p.x()) + ", " + io::format_double(p.y()) + ", " + io::format_double(p.z()) +
                  ") lies outside the task's workspace box (" + task.source + ")");
    }
  }
  return task;
}

std::vector<std::pair<std::string, std::string>> own_task_files(const SuiteSpec& suite, const std::string& name) {
  const std::string& file = suite.task_files.at(name);
  const fs::path folder = fs::path(file).parent_path();
  std::vector<std::pair<std::string, std::string>> out = {{fs::path(file).filename().string(), file}};
  const std::string scene = io::load_task(file).scene;
  if (io::resolves_inside(scene, FURROW_MODEL_DIR)) return out;  // furrow's scene, which the copy names as the task does
  for (const std::string& f : io::model_files(scene)) {
    const std::string relative = fs::absolute(f).lexically_normal().lexically_relative(folder).string();
    if (relative.empty() || relative.rfind("..", 0) == 0) {
      throw Error(f + ": read by task " + name + "'s scene " + scene + ", outside the task file's folder " + folder.string() +
                  ": the results' copy of the task could not reach it by the same path (put a copy of it beside the scene)");
    }
    out.emplace_back(relative, f);
  }
  return out;
}

std::string task_file(const SuiteSpec& suite, const std::string& name) {
  const auto file = suite.task_files.find(name);
  return file != suite.task_files.end() ? file->second : std::string(FURROW_MODEL_DIR) + "/tasks/" + name + ".yaml";
}

sim::TaskSpec suite_task(const std::string& name, const SuiteSpec& suite) {
  sim::TaskSpec task = on_grid(io::load_task(task_file(suite, name)), suite);
  if (suite.fit) task.fit = *suite.fit;
  return task;
}

std::vector<Episode> enumerate(const SuiteSpec& suite) {
  std::vector<int> targets = suite.targets;
  if (targets.empty()) {
    for (int t = 0; t < suite.n_targets(); ++t) targets.push_back(t);
  }
  std::vector<Episode> out;
  for (int session : suite.sessions) {
    for (const std::string& task : session == 3 ? std::vector<std::string>{"harvesting"} : suite.tasks) {
      for (std::uint64_t seed : suite.demo_seeds) {
        for (bool guard : suite.guards) {
          if (session == 3 && task != "harvesting") continue;  // the plant: harvesting only
          std::vector<episode::MethodSpec> specs;
          if (session == 1) {
            for (int k = 1; k <= suite.n_targets(); ++k) specs.emplace_back("conventional-db", k, guard);
          } else {
            for (episode::MethodSpec m : suite.methods) {
              // session 2 derives conventional-db at M_i from session 1; session 3 skips it
              if (m.method == "conventional-db" && m.db_size == 0) continue;
              m.workspace_guard = guard;
              specs.push_back(m);
            }
          }
          for (const episode::MethodSpec& spec : specs) {
            if (session == 3) {
              for (int fruit = 0; fruit < episode::kPlantFruits; ++fruit) out.push_back({session, task, spec, seed, fruit});
            } else {
              for (int t : targets) out.push_back({session, task, spec, seed, t});
            }
          }
        }
      }
    }
  }
  return out;
}

std::vector<long> shard_order(const SuiteSpec& suite, const std::vector<Episode>& episodes) {
  // sorts by (task, seed, on the plant, target, session, method and database, guard); an episode's
  // session, method and guard are its place in enumerate()'s block of one session, task and seed,
  // whose parts (one per guard) hold the same methods and targets
  struct Key {
    size_t task, seed;  // ranks: the order tasks first appear in, the suite's seeds
    bool plant;
    int target;
    long block, method, guard;
    bool operator<(const Key& o) const {
      return std::tie(task, seed, plant, target, block, method, guard) <
             std::tie(o.task, o.seed, o.plant, o.target, o.block, o.method, o.guard);
    }
  };
  const long n = static_cast<long>(episodes.size()), guards = static_cast<long>(suite.guards.size());
  const auto same_block = [](const Episode& a, const Episode& b) {
    return a.session == b.session && a.task == b.task && a.seed == b.seed;
  };
  std::vector<std::string> tasks;
  std::vector<Key> keys(episodes.size());
  for (long first = 0, end = 0; first < n; first = end) {
    const Episode& e = episodes[size_t(first)];
    while (end < n && same_block(episodes[size_t(end)], e)) ++end;
    const size_t task = size_t(std::find(tasks.begin(), tasks.end(), e.task) - tasks.begin());
    if (task == tasks.size()) tasks.push_back(e.task);
    const size_t seed = size_t(std::find(suite.demo_seeds.begin(), suite.demo_seeds.end(), e.seed) - suite.demo_seeds.begin());
    const long part = (end - first) / guards;
    for (long i = first; i < end; ++i) {
      keys[size_t(i)] = {task, seed, e.session == 3, episodes[size_t(i)].target, first, (i - first) % part, (i - first) / part};
    }
  }
  std::vector<long> order(episodes.size());
  std::iota(order.begin(), order.end(), 0L);
  std::sort(order.begin(), order.end(), [&keys](long a, long b) { return keys[size_t(a)] < keys[size_t(b)]; });
  return order;
}


namespace {

/// The signal (SIGINT: Ctrl-C, or SIGTERM: kill, Slurm's scancel) that stopped the run, or 0: the
/// workers finish the episode in hand, then stop.
std::atomic<int> g_interrupted{0};

extern "C" void on_signal(int signal) {
  g_interrupted = signal;
  std::signal(signal, SIG_DFL);  // a second one kills at once (the journal is still whole)
}

/// on_signal for SIGINT and SIGTERM while it lives; then the handlers before it.
class SignalHandlers {
 public:
  SignalHandlers() : int_(std::signal(SIGINT, on_signal)), term_(std::signal(SIGTERM, on_signal)) {}
  ~SignalHandlers() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }

 private:
  void (*int_)(int);
  void (*term_)(int);
};

/// DIR/.lock, held (flock) while a run or a merge writes into DIR: a second one refuses. The
/// file is removed when the lock is given up, so a finished folder holds only results.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir) : path_(dir + "/.lock") {
    // a lock file removed by its holder between our open and our flock is no lock: open again
    for (int attempt = 0; fd_ < 0; ++attempt) {
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
      if (fd_ < 0) throw Error(path_ + ": cannot create the lock file (" + std::strerror(errno) + ")");
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        char pid[32] = {0};
        const ssize_t n = ::pread(fd_, pid, sizeof(pid) - 1, 0);
        ::close(fd_);
        throw Error(dir + ": locked by another furrow run (pid " + (n > 0 ? std::string(pid, size_t(n)) : "unknown") +
                    ", lock file " + path_ + "); wait for it, or use another --out");
      }
      struct stat held {}, named {};
      if (::fstat(fd_, &held) != 0 || ::stat(path_.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
          held.st_dev != named.st_dev) {
        ::close(fd_);
        fd_ = -1;
        if (attempt == 10) throw Error(path_ + ": the lock file keeps changing; is another furrow run starting?");
      }
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
      // the lock holds without the pid; only the message of a refused run is poorer
    }
  }
  ~OutputLock() {
    ::unlink(path_.c_str());  // while held: whoever opens the old file next sees it is gone
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

/// report.md and index.html of `results` (whose plots are written) in `out`, linking what is
/// rendered under out/renders (its index.md only when there is one).
void write_pages(const SuiteSpec& suite, const detail::Results& results, const std::string& out) {
  const std::string renders_dir = out + "/renders";
  const std::string index = io::path_exists(renders_dir + "/index.md") ? "renders/index.md" : "";
  const std::string md = detail::report_markdown(suite, results.summary, results.plots, index);
  io::write_file_atomically(out + "/report.md", md);
  io::write_file_atomically(out + "/index.html", detail::report_html(suite, results.rows, md, out, renders_dir));
}

/// Writes a journal's results (episodes.csv, summary.json, plots/, report.md, index.html) into
/// `out`.
detail::Results write_results(const SuiteSpec& suite, const std::map<long, std::string>& journal,
                              const std::string& out) {
  detail::Results results = detail::summarize(suite, journal);
  results.summary["eq7"] = detail::amplification(suite);
  std::string csv = episode::csv_header() + "\n";
  for (const detail::Row& r : results.rows) csv += episode::format_row(r) + "\n";
  io::write_file_atomically(out + "/episodes.csv", csv);
  io::write_file_atomically(out + "/summary.json", results.summary.dump(2) + "\n");
  results.plots = detail::write_plots(suite, results, out);
  write_pages(suite, results, out);
  return results;
}

/// The suite as it runs, kept beside its results as suite.yaml (merge and report read it back):
/// the file's text, or, when --seed replaced its demo_seeds or it names task files of its own,
/// the file with those seeds and with its copies of the task files (write_suite_copy).
std::string suite_text(const SuiteSpec& suite) {
  const std::string text = io::read_text(suite.source);
  const bool seeds = load_suite(suite.source).demo_seeds != suite.demo_seeds;
  if (!seeds && suite.task_files.empty()) return text;
  YAML::Node root = YAML::Load(text);
  std::string changes;
  if (seeds) {
    root["demo_seeds"] = suite.demo_seeds;
    root["demo_seeds"].SetStyle(YAML::EmitterStyle::Flow);
    changes = "demo_seeds from --seed";
  }
  if (!suite.task_files.empty()) {
    std::vector<std::string> tasks;
    for (const std::string& name : suite.tasks) {
      const auto file = suite.task_files.find(name);
      tasks.push_back(file == suite.task_files.end() ? name : "tasks/" + name + "/" + fs::path(file->second).filename().string());
    }
    root["tasks"] = tasks;
    root["tasks"].SetStyle(YAML::EmitterStyle::Flow);
    changes += std::string(seeds ? " and " : "") + "its task files copied into tasks/";
  }
  YAML::Emitter out;
  out << root;
  return "# " + suite.source + " with " + changes + "\n" + std::string(out.c_str()) + "\n";
}

/// suite.yaml (suite_text) into `out`, after the copies of the suite's own task files it names.
void write_suite_copy(const SuiteSpec& suite, const std::string& out) {
  for (const auto& [name, file] : suite.task_files) {
    for (const auto& [relative, source] : own_task_files(suite, name)) {
      const std::string copy = io::path_under(out, "tasks/" + name + "/" + relative);
      std::error_code ec;
      fs::create_directories(fs::path(copy).parent_path(), ec);
      if (ec) throw Error(copy + ": cannot create its folder (" + ec.message() + ")");
      io::write_file_atomically(copy, io::read_text(source));
    }
  }
  io::write_file_atomically(io::path_under(out, "suite.yaml"), suite_text(suite));
}

/// Runs item(j, worker) for j in 0..n-1 on up to `jobs` threads (worker: the thread's index).
/// An item that throws: the error of the first such item (by j, whatever the timing) is thrown
/// once the threads are done; the items after it are skipped.
void in_parallel(int jobs, size_t n, const std::function<void(size_t, int)>& item) {
  std::atomic<size_t> next{0};
  std::mutex mutex;
  size_t failed_at = n;
  std::string failure;
  const auto worker = [&](int w) {
    for (size_t j = next++; j < n; j = next++) {
      {
        std::lock_guard<std::mutex> guard(mutex);
        if (j > failed_at) continue;
      }
      try {
        item(j, w);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> guard(mutex);
        if (j < failed_at) {
          failed_at = j;
          failure = e.what();
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(std::max(1, jobs), static_cast<int>(n)); ++t) threads.emplace_back(worker, t);
  for (std::thread& t : threads) t.join();
  if (!failure.empty()) throw Error(failure);
}

/// What the episodes of a suite share across the workers: per task (and plant) the task, its
/// scene, and per demonstrator seed the demonstrations and a cache of outcomes (the rollouts'
/// cache is one for all). Session 3 runs harvesting's demonstrations (recorded in the lab) on
/// the plant scene. prepare() every episode, then record() the demonstrations, before the
/// workers start.
class Settings {
 public:
  Settings(const SuiteSpec& suite, const kinematics::Chain& chain) : suite_(suite), chain_(chain) {}

  void prepare(const Episode& e) {
    // the recordings this episode stands on (episode::recordings_used): in the lab, its target's
    // (NPE's reference, the replay) and those its method plans from; session 3's at its fruit, on
    // the plant, and the lab's of harvesting it plans from, in the lab
    if (e.session == 3) {
      setting(e.task, true, e.seed).used[e.seed].insert(e.target);
      Setting& lab = setting(e.task, false, e.seed);
      for (int id : episode::database_targets(lab.task, e.spec)) lab.used[e.seed].insert(id);
    } else {
      Setting& s = setting(e.task, false, e.seed);
      const std::set<int> used = episode::recordings_used(s.task, e.spec, e.target);
      s.used[e.seed].insert(used.begin(), used.end());
    }
  }

  /// The recordings replayed by record() so far, and those of them taken again.
  int checked() const { return checked_; }
  int retakes() const { return retakes_; }

  /// Records the demonstrations of every setting and seed prepared, on `jobs` threads (showing
  /// progress when they are many; `tty`: stderr is a terminal), and checks that each the episodes
  /// use is clean: its replay (the target's own joints, executed as they are, judged as any
  /// episode) succeeds. One that does not is demonstrated again (sim::Demonstrator, a notice says
  /// so), and an error naming the task, target, segment and contact when no take is clean. The
  /// replays' outcomes stay in the setting's cache, so the suite's replay episodes cost nothing
  /// more. (Session 3 checks its recordings at the fruits on the plant, and those of the lab it
  /// plans from in the lab, as harvesting does.)
  ///
  /// Only the first seed's recordings stay in memory (the seeds are checked last to first);
  /// hold() records a later seed's again, the same bytes, when its episodes run.
  void record(int jobs, bool tty) {
    size_t total = 0;
    for (std::uint64_t seed : seeds()) {
      for (const auto& [task, s] : recorders(seed)) total += size_t(s->task.n_targets());
    }
    std::mutex mutex;
    ui::Progress progress("run " + suite_.name + ": recording", total, tty, "demonstrations");
    const auto recorded = [&] {
      std::lock_guard<std::mutex> guard(mutex);
      progress.episode_done();
    };
    const std::function<void()> on_demo = total >= ui::kShowDemoProgress ? std::function<void()>(recorded) : nullptr;
    const std::vector<std::uint64_t> all = seeds();
    for (auto seed = all.rbegin(); seed != all.rend(); ++seed) {
      hold(*seed, jobs, on_demo);
      check(*seed, jobs);
      if (*seed != all.front()) release_recordings(*seed);
    }
  }

  /// Makes sure seed's recordings (and session 3's at the fruits) are in memory, recording them
  /// on `jobs` threads if they are not: once per task, since session 3 plans from the lab's
  /// recordings of harvesting (a recording does not see the scene).
  void hold(std::uint64_t seed, int jobs, const std::function<void()>& on_demo = nullptr) {
    const std::vector<std::pair<std::string, Setting*>> tasks = recorders(seed);
    std::vector<Setting*> plants;
    for (auto& [key, s] : settings_) {
      if (!s.fruits.empty() && s.caches.count(seed) && !s.truth.count(seed)) plants.push_back(&s);
    }
    std::vector<episode::Demonstrations> recordings(tasks.size());
    std::vector<std::vector<sim::Demonstration>> truth(plants.size());
    in_parallel(jobs, tasks.size() + plants.size(), [&](size_t k, int) {
      if (k >= tasks.size()) {
        Setting& s = *plants[k - tasks.size()];
        truth[k - tasks.size()] = episode::plant_truth(s.task, chain_, s.fruits, seed);
        return;
      }
      std::vector<sim::Demonstration> demos = io::record_task_demos(tasks[k].second->task, chain_, seed, on_demo);
      for (sim::Demonstration& d : demos) d.hand = Trajectory{};  // the demonstrator's intent: no episode reads it
      recordings[k] = std::make_shared<const std::vector<sim::Demonstration>>(std::move(demos));
    });
    for (size_t k = 0; k < tasks.size(); ++k) {
      for (auto& [key, s] : settings_) {
        if (s.task.name == tasks[k].first && s.caches.count(seed)) s.demos[seed] = recordings[k];
      }
    }
    for (size_t k = 0; k < plants.size(); ++k) plants[k]->truth[seed] = std::move(truth[k]);
    put_back_retakes(seed);
  }

  /// Forgets seed's demonstrations and outcomes, once its episodes are done.
  void release(std::uint64_t seed) {
    release_recordings(seed);
    for (auto& [key, s] : settings_) s.caches.erase(seed);
  }

  /// A runner for one worker; `share` its cache with the other workers'.
  std::unique_ptr<episode::EpisodeRunner> runner(const Episode& e, bool share) const {
    const Setting& s = at(e);
    auto r = std::make_unique<episode::EpisodeRunner>(s.task, chain_, s.demos.at(e.seed), s.model);
    if (share) r->share_cache(s.caches.at(e.seed));
    return r;
  }
  const sim::TaskSpec& task(const Episode& e) const { return at(e).task; }
  const sim::ModelPtr& model(const Episode& e) const { return at(e).model; }
  /// The episode's target position (a grid target, or session 3's fruit).
  Eigen::Vector3d target(const Episode& e) const {
    return e.session == 3 ? at(e).fruits[size_t(e.target)] : at(e).task.target(e.target);
  }
  /// The demonstration at the episode's target (NPE's reference).
  const sim::Demonstration& truth(const Episode& e) const {
    const Setting& s = at(e);
    return (e.session == 3 ? s.truth.at(e.seed) : *s.demos.at(e.seed))[size_t(e.target)];
  }

 private:
  struct Setting {
    sim::TaskSpec task;
    sim::ModelPtr model;
    std::map<std::uint64_t, episode::Demonstrations> demos;          // by seed
    std::map<std::uint64_t, std::vector<sim::Demonstration>> truth;  // session 3: at the fruits
    std::vector<Eigen::Vector3d> fruits;
    std::map<std::uint64_t, std::shared_ptr<episode::EpisodeCache>> caches;  // by seed
    std::map<std::uint64_t, std::set<int>> used;  // by seed: the recordings the episodes use
  };
  const Setting& at(const Episode& e) const { return settings_.at({e.task, e.session == 3}); }
  /// The setting of a task, in the lab or on the plant, its scene loaded and seed's cache made.
  Setting& setting(const std::string& task, bool plant, std::uint64_t seed) {
    Setting& s = settings_[{task, plant}];
    if (!s.model) {
      s.task = suite_task(task, suite_);
      if (plant) s.task = episode::plant_task(s.task);
      s.model = io::load_scene(s.task.scene);  // finite numbers, files inside their folders
      if (plant) s.fruits = episode::plant_fruits(s.model, s.task.scene);
    }
    if (!s.caches.count(seed)) {
      s.caches[seed] = episode::make_episode_cache(first_cache_);
      if (!first_cache_) first_cache_ = s.caches[seed];
    }
    return s;
  }

  /// The demonstrator seeds prepared, in the order their episodes run.
  std::vector<std::uint64_t> seeds() const {
    std::set<std::uint64_t> all;
    for (const auto& [key, s] : settings_) {
      for (const auto& [seed, cache] : s.caches) all.insert(seed);
    }
    return {all.begin(), all.end()};
  }
  /// The tasks whose recordings of `seed` some setting uses and does not hold, each with one of
  /// those settings (by task name: session 3 shares the lab's).
  std::vector<std::pair<std::string, Setting*>> recorders(std::uint64_t seed) {
    std::map<std::string, Setting*> tasks;
    for (auto& [key, s] : settings_) {
      if (s.caches.count(seed) && !s.demos.count(seed)) tasks.emplace(s.task.name, &s);
    }
    return {tasks.begin(), tasks.end()};
  }
  /// Replays every recording of `seed` the episodes use (see record()), on `jobs` threads.
  void check(std::uint64_t seed, int jobs) {
    std::vector<std::pair<Setting*, int>> replays;
    for (auto& [key, s] : settings_) {
      if (!s.caches.count(seed)) continue;
      for (int id : s.used[seed]) {  // none in the lab for session 3 of replay alone
        replays.emplace_back(&s, id);
      }
    }
    checked_ += static_cast<int>(replays.size());
    std::vector<std::string> failures(replays.size());
    // one runner (a MuJoCo state) per worker, for the setting it replays now
    std::vector<std::pair<Setting*, std::unique_ptr<episode::EpisodeRunner>>> runners(size_t(std::max(1, jobs)));
    in_parallel(jobs, replays.size(), [&](size_t j, int worker) {
      Setting& s = *replays[j].first;
      auto& [of, runner] = runners[size_t(worker)];
      if (of != &s) {
        of = &s;
        runner = std::make_unique<episode::EpisodeRunner>(s.task, chain_, s.demos.at(seed), s.model);
        runner->share_cache(s.caches.at(seed));
      }
      failures[j] = not_clean(s, seed, recording(s, seed, replays[j].second), *runner);
    });
    // one that is not clean is demonstrated again, as a person would (sim::Demonstrator), and
    // stays retaken: hold() puts the retake back whenever it records the seed again
    for (size_t j = 0; j < replays.size(); ++j) {
      if (failures[j].empty()) continue;
      Setting& s = *replays[j].first;
      const int id = replays[j].second;
      sim::Demonstrator person(s.task, chain_, s.model);
      sim::Demonstration d = s.fruits.empty() ? person.record(id, seed) : person.record_at(s.fruits[size_t(id)], id, seed);
      if (d.take == 0) throw Error(failures[j]);  // clean to the demonstrator's replay, not to the episode's
      if (s.fruits.empty()) d.hand = Trajectory{};  // as hold() keeps the lab's
      retaken_[{s.task.name, !s.fruits.empty(), seed}].emplace(id, d);
      put_back_retakes(seed);
      episode::EpisodeRunner runner(s.task, chain_, s.demos.at(seed), s.model);
      runner.share_cache(s.caches.at(seed));
      const std::string still = not_clean(s, seed, recording(s, seed, id), runner);
      if (!still.empty()) throw Error(still);
      ++retakes_;
      std::fprintf(stderr, "furrow: notice: %s; take %d is clean\n", failures[j].c_str(), d.take + 1);
    }
  }
  /// The recording `id` of seed that setting s replays: a grid target's, or session 3's at a fruit.
  static const sim::Demonstration& recording(const Setting& s, std::uint64_t seed, int id) {
    return (s.fruits.empty() ? *s.demos.at(seed) : s.truth.at(seed))[size_t(id)];
  }
  /// Why the replay of `d` (the target's own joints, executed as they are, judged as any episode)
  /// fails, or "" when it is clean.
  static std::string not_clean(const Setting& s, std::uint64_t seed, const sim::Demonstration& d,
                               episode::EpisodeRunner& runner) {
    const Eigen::Vector3d at = s.fruits.empty() ? s.task.target(d.target_id) : s.fruits[size_t(d.target_id)];
    const episode::EpisodeResult r = runner.run_at(episode::MethodSpec(episode::kReplay), at, d.target_id, d);
    return r.success ? "" : sim::not_clean(s.task, d, seed, {r.reason, r.detail}, r.execution);
  }
  /// The retakes of seed in place of their first takes, in every setting that holds the
  /// recordings: the lab's of a task (session 3 plans from harvesting's), and those at the fruits.
  void put_back_retakes(std::uint64_t seed) {
    std::map<std::string, episode::Demonstrations> lab;  // by task: its recordings, retakes in place
    for (auto& [key, s] : settings_) {
      const auto in_lab = retaken_.find({s.task.name, false, seed});
      if (in_lab != retaken_.end() && s.demos.count(seed)) {
        episode::Demonstrations& demos = lab[s.task.name];
        if (!demos) {
          std::vector<sim::Demonstration> retaken = *s.demos.at(seed);
          for (const auto& [id, d] : in_lab->second) retaken[size_t(id)] = d;
          demos = std::make_shared<const std::vector<sim::Demonstration>>(std::move(retaken));
        }
        s.demos[seed] = demos;
      }
      const auto at_fruits = retaken_.find({s.task.name, true, seed});
      if (at_fruits != retaken_.end() && s.truth.count(seed)) {
        for (const auto& [id, d] : at_fruits->second) s.truth.at(seed)[size_t(id)] = d;
      }
    }
  }
  void release_recordings(std::uint64_t seed) {
    for (auto& [key, s] : settings_) {
      s.demos.erase(seed);
      s.truth.erase(seed);
    }
  }

  const SuiteSpec& suite_;
  const kinematics::Chain& chain_;
  std::map<std::pair<std::string, bool>, Setting> settings_;  // (task, on the plant)
  std::shared_ptr<episode::EpisodeCache> first_cache_;        // whose rollouts every setting shares
  int checked_ = 0, retakes_ = 0;
  /// The recordings check() took again, by (task, on the plant, seed) and target.
  std::map<std::tuple<std::string, bool, std::uint64_t>, std::map<int, sim::Demonstration>> retaken_;
};

/// Renders the episodes the policy selects from a whole suite's rows (in the suite's order),
/// with `jobs` threads, into renders_dir, and writes its index.md. Returns the GL renderer
/// ("" when nothing was rendered). Without GL: a warning, and no more rendering.
std::string render_selected(const SuiteSpec& suite, const std::vector<detail::Row>& rows, const RunOptions& o,
                            int jobs) {
  const std::vector<size_t> selected = render::select_for_render(render::parse_render_policy(o.render), rows);
  if (selected.empty()) return "";
  std::vector<Episode> chosen;
  for (size_t i : selected) {
    const detail::Row& r = rows[i];
    chosen.push_back({r.session, r.task, method_of(r, suite), r.demo_seed, r.target_id});
  }
  const kinematics::Chain chain = io::load_tiago_chain();
  Settings settings(suite, chain);
  std::set<std::uint64_t> seeds;
  for (const Episode& e : chosen) {
    settings.prepare(e);
    seeds.insert(e.seed);
  }
  settings.record(jobs, o.progress_tty);
  for (std::uint64_t seed : seeds) settings.hold(seed, jobs);  // a few episodes: every seed at once
  std::vector<render::RenderedEpisode> rendered(chosen.size());
  std::atomic<size_t> next{0};
  std::atomic<bool> no_gl{false};
  std::mutex mutex;
  std::string gl;
  ui::Progress progress("run " + suite.name + " renders", chosen.size(), o.progress_tty);
  const auto worker = [&]() {
    for (size_t j = next++; j < chosen.size() && !g_interrupted && !no_gl; j = next++) {
      const Episode& e = chosen[j];
      const auto runner = settings.runner(e, false);
      // session 3's episodes: their own folder and their own group in index.md
      const std::string group = e.session == 3 ? "harvesting_plant" : e.task;
      rendered[j] = render::render_episode(*runner, settings.task(e), settings.model(e), e.spec, e.target,
                                           settings.truth(e), "",
                                           render::episode_dir(o.renders_dir, group, e.spec, e.target, e.seed),
                                           o.render_settings);
      rendered[j].task = group;
      rendered[j].session = e.session;
      rendered[j].seed = e.seed;
      if (rendered[j].error.empty()) render::write_render_json(rendered[j]);
      std::lock_guard<std::mutex> guard(mutex);
      if (rendered[j].no_gl() && !no_gl.exchange(true)) {
        std::fprintf(stderr, "furrow: warning: %s; rendering nothing more (as --render none)\n",
                     rendered[j].error.c_str());
      }
      if (gl.empty()) gl = rendered[j].gl_renderer;
      progress.episode_done(rendered[j].error.empty());
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  std::vector<render::RenderedEpisode> done;
  for (render::RenderedEpisode& r : rendered) {
    if (!r.dir.empty()) done.push_back(std::move(r));
  }
  render::write_render_index(o.renders_dir, done, suite.name);
  return gl;
}

}  // namespace

RunStats run(const SuiteSpec& suite, const RunOptions& o) {
  const Clock::time_point started = Clock::now();
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards) {
    throw Error("--shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": expected I/N with 1 <= I <= N");
  }
  check_size(suite, o.shards);
  const std::vector<Episode> episodes = enumerate(suite);
  // the shard's episodes, run in shard_order(): those that share plans one after another
  const std::vector<long> order = shard_order(suite, episodes);
  const std::vector<int> shard_of_episode = shard_of(order, o.shards);
  std::vector<bool> held(episodes.size());
  for (size_t i = 0; i < episodes.size(); ++i) held[i] = shard_of_episode[i] == o.shard;
  const Fingerprint fp = fingerprint(suite);
  const std::string shard = std::to_string(o.shard) + "/" + std::to_string(o.shards);
  const std::string journal_path = o.out + "/journal.csv";
  const journal::RowCheck check = row_check(episodes, held, shard);
  const journal::HeaderCheck same_run = [&](const journal::Header& h) {
    if (!o.resume) throw Error(journal_path + ": a journal is already there; use --resume to go on, or another --out");
    check_identity(h, fp, shard, journal_path);
  };
  // everything is checked before anything is written: bad input leaves no output
  std::optional<journal::Contents> journal = journal::read(journal_path, check, same_run);
  if (!journal) io::check_output_folder(o.out, kResultsMarkers, o.force);
  refuse_linked_outputs(o.out);
  const auto missing = [&] {
    std::vector<long> todo;
    for (long i : order) {
      if (held[size_t(i)] && (!journal || !journal->rows.count(i))) todo.push_back(i);
    }
    return todo;
  };
  std::vector<long> todo = missing();

  // shared, read-only, ready before anything is written: a task, grid or demonstration that
  // cannot be is bad input, and leaves no output
  const kinematics::Chain chain = io::load_tiago_chain();
  Settings settings(suite, chain);
  for (long i : todo) settings.prepare(episodes[static_cast<size_t>(i)]);
  // A shard checks every recording it uses, also one whose replay episode another shard runs:
  // a recording that is not clean is taken again, and every shard must plan from the same take.
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.record(jobs, o.progress_tty);
  ::malloc_trim(0);  // the recordings' scratch goes back to the system, not into the peak
  RunStats stats;
  stats.checked = settings.checked();
  stats.retaken = settings.retakes();

  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the output folder (" + ec.message() + ")");
  const OutputLock output_lock(o.out);
  journal = journal::read(journal_path, check, same_run);  // as the lock found it
  todo = missing();
  if (journal && journal->dropped_line > 0) {
    std::fprintf(stderr, "furrow: notice: %s:%d: dropped the last line, cut by a crash; its episode runs again\n",
                 journal_path.c_str(), journal->dropped_line);
  }
  std::map<long, std::string> done = journal ? journal->rows : std::map<long, std::string>{};
  write_manifest(suite, fp, o, RunStats{}, "none: running");  // first: the folder is furrow's from now on
  // the suite as it ran stays as it was written first: a resume never rewrites it
  if (!journal || !io::path_exists(o.out + "/suite.yaml")) {
    write_suite_copy(suite, o.out);
  }
  std::optional<journal::Writer> writer;
  if (journal) writer.emplace(journal_path, *journal);
  else writer.emplace(journal_path, journal::Header{fp.hash, fp.parts, shard});
  const int timings = io::open_for_append(io::path_under(o.out, "timings.csv"));
  std::mutex io_mutex;
  std::set<std::string> method_errors;  // methods whose first method-error was said (under io_mutex)
  size_t next = 0;  // the next of the phase's episodes (under io_mutex)
  std::string failure;
  ui::Progress progress("run " + suite.name, todo.size(), o.progress_tty);
  g_interrupted = 0;
  std::optional<SignalHandlers> handlers(std::in_place);
  // an episode whose plan another worker is executing right now waits in `deferred` (instead
  // of its worker), with the count of the phase's episodes started then, and is tried again
  // kRetryAfter episodes later (planned again: its IK is still in the runners' memo), or
  // waited for once the phase's episodes are all started
  constexpr size_t kRetryAfter = 8;
  std::deque<std::pair<long, size_t>> deferred;
  std::vector<long> phase;  // the episodes of the demonstrator seed that runs now
  const auto worker = [&]() {
    std::map<std::pair<std::string, bool>, std::unique_ptr<episode::EpisodeRunner>> runners;  // (task, on the plant)
    try {
      while (!g_interrupted) {
        long i = -1;
        bool wait = false;
        {
          std::lock_guard<std::mutex> lock(io_mutex);
          if (!failure.empty()) break;
          if (!deferred.empty() && (next >= phase.size() || next - deferred.front().second >= kRetryAfter)) {
            i = deferred.front().first;
            wait = next >= phase.size();
            deferred.pop_front();
          } else if (next < phase.size()) {
            i = phase[next++];
          } else {
            break;
          }
        }
        const Episode& e = episodes[static_cast<size_t>(i)];
        auto& runner = runners[{e.task, e.session == 3}];
        if (!runner) runner = settings.runner(e, true);
        const std::optional<episode::EpisodeResult> result =
            wait ? runner->run_at(e.spec, settings.target(e), e.target, settings.truth(e))
                 : runner->try_run_at(e.spec, settings.target(e), e.target, settings.truth(e));
        if (!result) {
          std::lock_guard<std::mutex> lock(io_mutex);
          deferred.emplace_back(i, next);
          continue;
        }
        const episode::EpisodeResult& r = *result;
        const std::string text = row(e, r);
        char times[160];
        const int length = std::snprintf(times, sizeof times, "%ld,%.3f,%.3f,%.3f,%.3f,%.3f\n", i, r.plan_ms, r.ik_ms,
                                         r.sim_ms, r.execution.physics_ms, r.total_ms);
        std::lock_guard<std::mutex> lock(io_mutex);
        writer->append(i, text);  // the writer syncs it at once, in its own thread
        done[i] = text;
        if (::write(timings, times, size_t(length)) != length) {
          // timings are not results: a lost line costs nothing but that episode's timing
        }
        if (r.reason == "method-error" && method_errors.insert(e.spec.label()).second) {
          // the first per method: episodes.csv has the reason, the program's own words are here
          progress.note(e.spec.label() + " (" + e.task + ", target " + std::to_string(e.target) + "): method-error: " + r.detail);
        }
        ++stats.ran;
        stats.failed += !r.success;
        progress.episode_done(r.success);
      }
    } catch (const std::exception& ex) {
      std::lock_guard<std::mutex> lock(io_mutex);
      if (failure.empty()) failure = ex.what();
      next = phase.size();
    }
  };
  // one seed at a time: its runners (a MuJoCo state each), demonstrations and outcomes go when
  // its episodes are done (nothing is shared across seeds but the rollouts and the IK, functions
  // of their inputs, so nothing changes)
  std::map<std::uint64_t, std::vector<long>> by_seed;
  for (long i : todo) by_seed[episodes[static_cast<size_t>(i)].seed].push_back(i);
  for (auto& [seed, ids] : by_seed) {
    settings.hold(seed, jobs);
    phase = std::move(ids);
    next = 0;
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    if (!failure.empty() || g_interrupted) break;
    settings.release(seed);
    ::malloc_trim(0);
  }
  ::close(timings);
  try {
    writer->close();
  } catch (const Error& e) {
    if (failure.empty()) failure = e.what();
  }
  if (!failure.empty()) throw Error(failure);
  stats.interrupted = g_interrupted != 0;
  stats.signal = g_interrupted;

  stats.complete = done.size() == episodes.size();
  std::string gl = "none: this run renders nothing";
  if (stats.complete) {
    const bool rendering = o.render != "none" && !stats.interrupted;
    const detail::Results results = write_results(suite, done, o.out);
    stats.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    if (rendering) {  // Ctrl-C here stops the renders; the results are written
      const Clock::time_point t0 = Clock::now();
      const std::string used = render_selected(suite, results.rows, o, jobs);
      stats.render_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (!used.empty()) gl = used;
      write_pages(suite, results, o.out);  // now with the renders
    }
  } else {
    stats.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  }
  stats.interrupted = g_interrupted != 0;
  stats.signal = g_interrupted;
  handlers.reset();
  write_manifest(suite, fp, o, stats, gl);
  return stats;
}

void merge(const SuiteSpec& suite, const std::vector<std::string>& dirs, const std::string& out, bool force) {
  check_size(suite, 0);
  const std::vector<Episode> episodes = enumerate(suite);
  const long n = static_cast<long>(episodes.size());
  const journal::RowCheck check = row_check(episodes);
  const Fingerprint fp = fingerprint(suite);
  std::map<long, std::string> all;
  std::map<long, size_t> holder;  // which folder holds each episode
  std::vector<journal::Header> headers;
  for (size_t d = 0; d < dirs.size(); ++d) {
    const std::string& dir = dirs[d];
    for (size_t e = 0; e < d; ++e) {
      std::error_code ec;
      if (std::filesystem::equivalent(dirs[e], dir, ec)) throw Error("merge: " + dir + " is given twice");
    }
    const std::optional<journal::Contents> c = journal::read(dir + "/journal.csv", check, [&](const journal::Header& h) {
      if (headers.empty()) check_same_suite(h, fp, dirs.front() + "/journal.csv");
      if (!headers.empty() && h.fingerprint != headers.front().fingerprint) {
        throw Error("merge: " + dir + " is another run than " + dirs.front() + ": " +
                    fingerprint_difference(h.parts, headers.front().parts, "in " + dir, "in " + dirs.front()));
      }
    });
    if (!c) throw Error("merge: " + dir + ": no journal.csv (not the --out of a shard of furrow run)");
    for (const auto& [i, text] : c->rows) {
      if (holder.count(i)) {
        const size_t other = holder[i];
        throw Error("merge: " + dirs[other] + " (shard " + headers[other].shard + ") and " + dir + " (shard " +
                    c->header.shard + ") both hold episode " + std::to_string(i) + ": give each shard once");
      }
      holder[i] = d;
      all[i] = text;
    }
    headers.push_back(c->header);
  }
  if (static_cast<long>(all.size()) != n) {
    const std::string& split = headers.front().shard;
    const int shards = std::stoi(split.substr(split.find('/') + 1));
    const std::vector<int> of = shard_of(shard_order(suite, episodes), shards);
    long a = 0;
    while (all.count(a)) ++a;
    long b = a;  // the missing episodes from a on, of a's shard
    while (b + 1 < n && !all.count(b + 1) && of[size_t(b + 1)] == of[size_t(a)]) ++b;
    const int which = of[size_t(a)];
    throw Error("merge: the folders hold " + std::to_string(all.size()) + " of the suite's " + std::to_string(n) +
                " episodes; episodes " + std::to_string(a) + ".." + std::to_string(b) + " are in none of them (shard " +
                std::to_string(which) + "/" + std::to_string(shards) + ": not given, or not finished: --resume it)");
  }
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (std::filesystem::equivalent(dir, out, ec)) throw Error("merge: --out " + out + " is one of the shards' folders");
  }
  const std::optional<journal::Contents> existing = journal::read(out + "/journal.csv", check, [&](const journal::Header& h) {
    if (h.fingerprint != headers.front().fingerprint) {
      throw Error(out + "/journal.csv: the folder holds another run: " +
                  fingerprint_difference(h.parts, headers.front().parts, "there", "in the shards") + "; use another --out");
    }
  });
  if (!existing) io::check_output_folder(out, kResultsMarkers, force);
  refuse_linked_outputs(out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error(out + ": cannot create the output folder (" + ec.message() + ")");
  const OutputLock output_lock(out);
  write_suite_copy(load_suite(dirs.front() + "/suite.yaml"), out);  // the first shard's, with its copies
  std::string text = journal::header_line({headers.front().fingerprint, headers.front().parts, "1/1"});
  for (const auto& [i, r] : all) text += journal::episode_line(i, r);
  io::write_file_atomically(io::path_under(out, "journal.csv"), text);
  nlohmann::json m = {{"suite", suite.name},      {"fingerprint", headers.front().fingerprint},
                      {"fingerprint_parts", headers.front().parts}, {"merged_from", dirs},
                      {"complete", true},         {"git_revision", git_revision()}};
  io::write_file_atomically(io::path_under(out, "manifest.json"), m.dump(2) + "\n");
  write_results(suite, all, out);
}

void report(const std::string& dir) {
  const SuiteSpec suite = load_suite(dir + "/suite.yaml");
  check_size(suite, 0);
  const std::vector<Episode> episodes = enumerate(suite);
  const std::string path = dir + "/journal.csv";
  const Fingerprint fp = fingerprint(suite);
  const std::optional<journal::Contents> journal =
      journal::read(path, row_check(episodes), [&](const journal::Header& h) {
        check_same_suite(h, fp, path);
        if (h.fingerprint != fp.hash) {  // the same suite, other files: the report is the journal's
          std::fprintf(stderr, "furrow: warning: %s: files changed since the run (%s)\n", path.c_str(),
                       fingerprint_difference(h.parts, fp.parts, "then", "now").c_str());
        }
      });
  if (!journal) throw Error(path + ": no journal: not the output folder of a furrow run");
  const size_t n = episodes.size();
  if (journal->rows.size() != n) {
    throw Error(path + ": holds " + std::to_string(journal->rows.size()) + " of the suite's " +
                std::to_string(n) + " episodes; finish the run with --resume (or merge its shards) first");
  }
  refuse_linked_outputs(dir);
  const OutputLock output_lock(dir);
  write_results(suite, journal->rows, dir);
}

}  // namespace furrow::suite
