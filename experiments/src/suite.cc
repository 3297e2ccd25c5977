#include "furrow/experiments/suite.h"

#include <mujoco/mujoco.h>
#include <sys/utsname.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "furrow/experiments/csv.h"
#include "furrow/experiments/demos.h"
#include "furrow/experiments/task_yaml.h"
#include "furrow/experiments/yaml_reader.h"
#include "furrow/planner/error.h"
#include "furrow/planner/stats.h"
#include "furrow/sim/model.h"

namespace furrow::suite {
namespace {

constexpr int kGridSize = 25;            // the paper's 5 x 5 targets, session 1's k = 1..25
constexpr double kSessionOneSr = 90.0;   // M_i: the smallest k with SR above this [%]
constexpr double kAlpha = 0.05;          // Bonferroni: p < alpha / N_c

std::string row(const Episode& e, const episode::EpisodeResult& r) {
  const auto f = io::format_double;
  std::string s = std::to_string(e.session) + "," + e.task + "," + e.spec.method + "," +
                  std::to_string(e.spec.db_size) + "," + (e.spec.workspace_guard ? "1" : "0") + "," +
                  std::to_string(e.seed) + "," + std::to_string(e.target) + "," + f(r.target.x()) + "," +
                  f(r.target.y()) + "," + f(r.target.z()) + "," + (r.success ? "1" : "0") + "," +
                  (r.paper_success ? "1" : "0") + "," + r.reason + "," + f(r.npe) + "," + f(r.hli) + "," +
                  f(r.key_position_error) + "," + f(r.key_orientation_error) + "," +
                  f(r.max_workspace_violation) + "," + f(r.max_tracking_error) + "," +
                  std::to_string(r.n_collisions) + "," + (r.extrapolated ? "1" : "0") + "," +
                  std::to_string(r.n_warnings);
  return s;
}

/// A parsed row of episodes.csv (the fields the summary needs).
struct Row {
  std::string text;  ///< the row as written
  int session = 0, db_size = 0, target = 0;
  std::string task, method;
  bool guard = false, success = false, paper_success = false;
  std::uint64_t seed = 0;
  double npe = 0.0, hli = 0.0;
};

Row parse_row(const std::string& text) {
  const std::vector<std::string> c = io::split(text, ',');
  if (c.size() < 22) throw Error("journal: malformed row '" + text + "'");
  Row r;
  r.text = text;
  r.session = std::stoi(c[0]);
  r.task = c[1];
  r.method = c[2];
  r.db_size = std::stoi(c[3]);
  r.guard = c[4] == "1";
  r.seed = std::stoull(c[5]);
  r.target = std::stoi(c[6]);
  r.success = c[10] == "1";
  r.paper_success = c[11] == "1";
  r.npe = std::stod(c[13]);
  r.hli = std::stod(c[14]);
  return r;
}

/// index -> row, from a journal; a cut last line (no newline) is dropped.
std::map<long, std::string> read_journal(const std::string& path) {
  std::map<long, std::string> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0;
  while (true) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // the cut last line, if any
    const std::string line = text.substr(start, end - start);
    const size_t comma = line.find(',');
    if (comma != std::string::npos) rows[std::stol(line.substr(0, comma))] = line.substr(comma + 1);
    start = end + 1;
  }
  return rows;
}

/// Rewrites the journal with its whole lines only (after a crash cut the last one).
void repair_journal(const std::string& path, const std::map<long, std::string>& rows) {
  std::string text;
  for (const auto& [i, r] : rows) text += std::to_string(i) + "," + r + "\n";
  io::write_file_atomically(path, text);
}

/// report.md: furrow's headline figures beside the paper's (Sec. IV.C).
std::string report_markdown(const SuiteSpec& suite, const nlohmann::json& summary) {
  std::string md = "# furrow report: suite `" + suite.name + "`\n\n";
  md += std::to_string(summary.value("episodes", 0)) + " episodes (" + std::to_string(summary.value("episodes_run", 0)) +
        " run, the rest derived). Numbers: `summary.json`; every episode: `episodes.csv`.\n\n";
  char buf[256];
  if (summary.contains("M_i")) {
    // the paper's Sec. IV.C: H 5, D 9, S 4, I 6 demonstrations (24 in total)
    const std::map<std::string, int> paper = {{"harvesting", 5}, {"digging", 9}, {"seeding", 4}, {"irrigation", 6}};
    md += "## Session 1: demonstrations needed for SR > 90 % (M_i)\n\n| task | paper | furrow |\n|---|---|---|\n";
    for (const auto& [task, by_guard] : summary.at("M_i").items()) {
      const auto it = paper.find(task);
      std::snprintf(buf, sizeof(buf), "| %s | %s | %d |\n", task.c_str(),
                    it == paper.end() ? "-" : std::to_string(it->second).c_str(),
                    by_guard.value("no_guard", by_guard.begin()->get<int>()));
      md += buf;
    }
    md += "\nfurrow's M_i of 25 means no database size reached SR > 90 %.\n\n";
  }
  if (summary.contains("sessions") && summary.at("sessions").contains("2")) {
    md += "## Session 2: success rate per method [%] (furrow; the paper: proposed-2 > 90 % on every task, mean "
          "95.6 %; conventional-1 about 52 % on digging and seeding; conventional-db > 90 %)\n\n";
    const auto& s2 = summary.at("sessions").at("2");
    std::vector<std::string> methods;
    for (const auto& [task, ms] : s2.items()) {
      for (const auto& [m, g] : ms.items()) {
        if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
      }
    }
    md += "| task |";
    for (const std::string& m : methods) md += " " + m + " |";
    md += "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& [task, ms] : s2.items()) {
      md += "| " + task + " |";
      for (const std::string& m : methods) {
        if (ms.contains(m)) {
          std::snprintf(buf, sizeof(buf), " %.0f (paper rule %.0f) |", ms.at(m).at("sr").get<double>(),
                        ms.at(m).at("paper_sr").get<double>());
          md += buf;
        } else {
          md += " - |";
        }
      }
      md += "\n";
    }
    md += "\n\"paper rule\": the paper's own success criterion, every planned sample inside the workspace box.\n\n";
  }
  if (summary.contains("max_npe")) {
    md += "## Largest NPE per method (the paper: conventional-1 0.32, conventional-db 0.09, proposed-2 0.16)\n\n"
          "| task | method | max NPE |\n|---|---|---|\n";
    for (const auto& [task, ms] : summary.at("max_npe").items()) {
      for (const auto& [m, v] : ms.items()) {
        std::snprintf(buf, sizeof(buf), "| %s | %s | %.3f |\n", task.c_str(), m.c_str(), v.get<double>());
        md += buf;
      }
    }
    md += "\n";
  }
  md += "Not in this report yet: session 3 (the plant), the paper's Figs. 8-11 as plots, and the written "
        "comparison of why furrow differs from the paper.\n";
  return md;
}

using Clock = std::chrono::steady_clock;

/// The first line a shell command prints, or "unknown".
std::string first_line_of(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return "unknown";
  char buf[256] = {0};
  const bool got = std::fgets(buf, sizeof(buf), pipe) != nullptr;
  ::pclose(pipe);
  std::string line = got ? buf : "";
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line.empty() ? "unknown" : line;
}

/// manifest.json: what produced these results (suite, seeds, revision, versions, machine, time).
void write_manifest(const SuiteSpec& suite, const RunOptions& o, double wall_s, int episodes_run) {
  nlohmann::json m;
  m["suite"] = suite.name;
  m["suite_file"] = suite.source;
  m["demo_seeds"] = suite.demo_seeds;
  m["git_revision"] = first_line_of("git -C '" + std::string(FURROW_MODEL_DIR) + "' rev-parse HEAD");
  m["versions"] = {{"mujoco", mj_version()},
                   {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                 std::to_string(EIGEN_MINOR_VERSION)},
                   {"compiler", __VERSION__}};
  struct utsname u {};
  m["machine"] = ::uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  m["cores"] = std::thread::hardware_concurrency();
  m["jobs"] = o.jobs;
  m["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
  m["gl_renderer"] = "none: this run renders nothing";
  m["episodes_run"] = episodes_run;
  m["wall_time_s"] = wall_s;
  io::write_file_atomically(o.out + "/manifest.json", m.dump(2) + "\n");
}

std::string label(const std::string& method, int db_size, bool guard) {
  episode::MethodSpec s;
  s.method = method;
  s.db_size = db_size;
  s.workspace_guard = guard;
  return s.label();
}

/// episodes.csv and summary.json from a whole journal.
void write_results(const SuiteSpec& suite, const std::vector<Episode>& episodes,
                   const std::map<long, std::string>& journal, const std::string& out) {
  std::vector<Row> rows;
  for (const auto& [i, text] : journal) rows.push_back(parse_row(text));

  // M_i per (task, seed, guard) from session 1, then session 2's conventional-db rows
  nlohmann::json summary;
  summary["suite"] = suite.name;
  std::map<std::tuple<std::string, std::uint64_t, bool>, int> m_i;
  for (const Row& r : rows) {
    if (r.session != 1) continue;
    m_i.emplace(std::make_tuple(r.task, r.seed, r.guard), kGridSize);
  }
  for (auto& [key, m] : m_i) {
    for (int k = 1; k <= kGridSize; ++k) {
      int n = 0, ok = 0;
      for (const Row& r : rows) {
        if (r.session == 1 && std::make_tuple(r.task, r.seed, r.guard) == key && r.db_size == k) {
          ++n;
          ok += r.success;
        }
      }
      if (n > 0 && 100.0 * ok / n > kSessionOneSr) {
        m = k;
        break;
      }
    }
    summary["M_i"][std::get<0>(key)][std::get<2>(key) ? "guard" : "no_guard"] = m;
  }
  const bool session_two = std::find(suite.sessions.begin(), suite.sessions.end(), 2) != suite.sessions.end();
  std::vector<Row> derived;
  if (session_two) {
    for (const Row& r : rows) {
      const auto it = m_i.find(std::make_tuple(r.task, r.seed, r.guard));
      if (r.session == 1 && it != m_i.end() && r.db_size == it->second) {
        Row d = r;
        d.session = 2;
        d.text = "2" + r.text.substr(r.text.find(','));
        derived.push_back(d);
      }
    }
  }
  rows.insert(rows.end(), derived.begin(), derived.end());

  std::string csv = csv_header() + "\n";
  for (const Row& r : rows) csv += r.text + "\n";
  io::write_file_atomically(out + "/episodes.csv", csv);

  // per session, task, method: SR, paper SR, NPE and HLI mean and SD, DBT
  std::map<std::string, std::vector<const Row*>> groups;
  for (const Row& r : rows) {
    groups[std::to_string(r.session) + "/" + r.task + "/" + label(r.method, r.db_size, r.guard)].push_back(&r);
  }
  for (const auto& [key, group] : groups) {
    std::vector<double> npe, hli;
    int ok = 0, paper = 0;
    for (const Row* r : group) {
      ok += r->success;
      paper += r->paper_success;
      if (std::isfinite(r->npe)) npe.push_back(r->npe);
      if (std::isfinite(r->hli)) hli.push_back(r->hli);
    }
    const std::vector<std::string> k = io::split(key, '/');
    nlohmann::json g;
    g["n"] = group.size();
    g["sr"] = 100.0 * ok / static_cast<double>(group.size());
    g["paper_sr"] = 100.0 * paper / static_cast<double>(group.size());
    const auto moments = [](const std::vector<double>& v) {
      return nlohmann::json{{"mean", v.empty() ? NAN : stats::mean(v)},
                            {"sd", v.size() < 2 ? NAN : stats::standard_deviation(v)}};
    };
    g["npe"] = moments(npe);
    g["hli"] = moments(hli);
    const Row& first = *group.front();
    const int n_demos = first.method == "proposed-2" ? 2
                        : (first.method == "conventional-db" || first.method == "interp-n") ? first.db_size
                                                                                            : 1;
    g["dbt_minutes"] = n_demos * suite.dbt_minutes_per_demo;
    summary["sessions"][k[0]][k[1]][k[2] + (k.size() > 3 ? "/" + k[3] : "")] = g;
  }

  // session 2: pairwise Wilcoxon signed-rank tests on NPE, paired by target, Bonferroni
  for (const std::string& task : suite.tasks) {
    for (bool guard : suite.guards) {
      std::map<std::string, std::map<int, double>> by_method;
      for (const Row& r : rows) {
        if (r.session == 2 && r.task == task && r.guard == guard) by_method[label(r.method, r.db_size, false)][r.target] = r.npe;
      }
      std::vector<std::string> names;
      for (const auto& [m, v] : by_method) names.push_back(m);
      const int n_c = static_cast<int>(names.size() * (names.size() - 1) / 2);
      for (size_t a = 0; a < names.size(); ++a) {
        for (size_t b = a + 1; b < names.size(); ++b) {
          std::vector<double> x, y;
          for (const auto& [t, v] : by_method[names[a]]) {
            const auto it = by_method[names[b]].find(t);
            if (it != by_method[names[b]].end() && std::isfinite(v) && std::isfinite(it->second)) {
              x.push_back(v);
              y.push_back(it->second);
            }
          }
          const stats::WilcoxonResult w = stats::wilcoxon_signed_rank(x, y);
          summary["wilcoxon_npe"][task][guard ? "guard" : "no_guard"][names[a] + " vs " + names[b]] = {
              {"p", w.p_value}, {"n", w.n_eff}, {"method", stats::to_string(w.method)},
              {"bonferroni_threshold", stats::bonferroni_threshold(kAlpha, std::max(n_c, 1))},
              {"significant", stats::bonferroni_significant(w.p_value, kAlpha, std::max(n_c, 1))}};
        }
      }
    }
  }
  summary["episodes"] = rows.size();
  summary["episodes_run"] = episodes.size();
  // the largest NPE per session-2 method and task (the paper quotes maxima)
  for (const Row& r : rows) {
    if (r.session != 2 || !std::isfinite(r.npe)) continue;
    nlohmann::json& m = summary["max_npe"][r.task][label(r.method, r.db_size, r.guard)];
    if (m.is_null() || r.npe > m.get<double>()) m = r.npe;
  }
  io::write_file_atomically(out + "/summary.json", summary.dump(2) + "\n");
  io::write_file_atomically(out + "/report.md", report_markdown(suite, summary));
}

}  // namespace

std::string csv_header() {
  return "session,task,method,db_size,workspace_guard,demo_seed,target_id,target_x,target_y,target_z,"
         "success,paper_success,reason,npe,hli,key_position_error,key_orientation_error,"
         "max_workspace_violation,max_tracking_error,n_collisions,extrapolated,n_warnings";
}

SuiteSpec load_suite(const std::string& name_or_path) {
  std::string path = name_or_path;
  if (!std::filesystem::exists(path)) {
    path = std::string(FURROW_MODEL_DIR) + "/suites/" + name_or_path + ".yaml";
    if (!std::filesystem::exists(path)) {
      throw Error("suite '" + name_or_path + "': no such file and no models/suites/" + name_or_path + ".yaml");
    }
  }
  const io::YamlReader r(path);
  const YAML::Node& root = r.root();
  r.check_keys(root, "", {"suite", "sessions", "tasks", "targets", "demo_seeds", "workspace_guard",
                          "methods", "dbt_minutes_per_demo"});
  SuiteSpec s;
  s.source = path;
  s.name = r.string(r.child(root, "", "suite"), "suite");
  const auto list = [&](const char* key) {
    const YAML::Node n = r.child(root, "", key);
    if (!n.IsSequence() || n.size() == 0) r.fail(n, key, "expected a non-empty list");
    return n;
  };
  for (const YAML::Node& n : list("sessions")) {
    const int v = r.integer(n, "sessions");
    if (v != 1 && v != 2) r.fail(n, "sessions", "expected 1 or 2, got " + n.Scalar());
    s.sessions.push_back(v);
  }
  const std::vector<std::string> known = io::task_names();
  for (const YAML::Node& n : list("tasks")) {
    const std::string t = r.string(n, "tasks");
    if (std::find(known.begin(), known.end(), t) == known.end()) r.fail(n, "tasks", "unknown task '" + t + "'");
    s.tasks.push_back(t);
  }
  if (root["targets"]) {
    for (const YAML::Node& n : list("targets")) {
      const int v = r.integer(n, "targets");
      if (v < 0 || v >= kGridSize) r.fail(n, "targets", "expected a target id in 0..24, got " + n.Scalar());
      s.targets.push_back(v);
    }
  }
  for (const YAML::Node& n : list("demo_seeds")) s.demo_seeds.push_back(static_cast<std::uint64_t>(r.integer(n, "demo_seeds")));
  for (const YAML::Node& n : list("workspace_guard")) s.guards.push_back(r.boolean(n, "workspace_guard"));
  const YAML::Node methods = list("methods");
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string key = "methods[" + std::to_string(i) + "]";
    r.check_keys(methods[i], key, {"method", "db_size"});
    episode::MethodSpec m;
    m.method = r.string(r.child(methods[i], key, "method"), key + ".method");
    if (methods[i]["db_size"]) {
      m.db_size = r.integer(methods[i]["db_size"], key + ".db_size");
      if (m.db_size < 1 || m.db_size > kGridSize) {
        r.fail(methods[i]["db_size"], key + ".db_size", "expected 1..25 demonstrations, got " + methods[i]["db_size"].Scalar());
      }
    }
    if (m.method == "conventional-db" && m.db_size == 0 &&
        std::find(s.sessions.begin(), s.sessions.end(), 1) == s.sessions.end()) {
      r.fail(methods[i], key, "conventional-db without db_size takes M_i from session 1, which the suite does not run");
    }
    try {
      if (!(m.method == "conventional-db" && m.db_size == 0)) episode::validate(m, sim::TaskSpec{});
    } catch (const Error& e) {
      r.fail(methods[i], key, e.what());
    }
    s.methods.push_back(m);
  }
  if (root["dbt_minutes_per_demo"]) s.dbt_minutes_per_demo = r.number(root["dbt_minutes_per_demo"], "dbt_minutes_per_demo");
  return s;
}

std::vector<Episode> enumerate(const SuiteSpec& suite) {
  std::vector<int> targets = suite.targets;
  if (targets.empty()) {
    for (int t = 0; t < kGridSize; ++t) targets.push_back(t);
  }
  std::vector<Episode> out;
  for (int session : suite.sessions) {
    for (const std::string& task : suite.tasks) {
      for (std::uint64_t seed : suite.demo_seeds) {
        for (bool guard : suite.guards) {
          std::vector<episode::MethodSpec> specs;
          if (session == 1) {
            for (int k = 1; k <= kGridSize; ++k) specs.push_back({"conventional-db", k, guard, 50});
          } else {
            for (episode::MethodSpec m : suite.methods) {
              if (m.method == "conventional-db" && m.db_size == 0) continue;  // derived from session 1
              m.workspace_guard = guard;
              specs.push_back(m);
            }
          }
          for (const episode::MethodSpec& spec : specs) {
            for (int t : targets) out.push_back({session, task, spec, seed, t});
          }
        }
      }
    }
  }
  return out;
}

int run(const SuiteSpec& suite, const RunOptions& o) {
  const Clock::time_point started = Clock::now();
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards) {
    throw Error("--shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": expected I/N with 1 <= I <= N");
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the folder (" + ec.message() + ")");
  const std::string journal_path = o.out + "/journal.csv";
  if (!o.resume && std::filesystem::exists(journal_path)) {
    throw Error(journal_path + ": a journal is already there; use --resume to go on, or another --out");
  }
  std::map<long, std::string> done = read_journal(journal_path);
  repair_journal(journal_path, done);
  {
    std::ifstream src(suite.source, std::ios::binary);
    std::stringstream text;
    text << src.rdbuf();
    io::write_file_atomically(o.out + "/suite.yaml", text.str());
  }

  const std::vector<Episode> episodes = enumerate(suite);
  std::vector<long> todo;
  for (long i = 0; i < static_cast<long>(episodes.size()); ++i) {
    if (i % o.shards == o.shard - 1 && !done.count(i)) todo.push_back(i);
  }

  // shared, read-only: tasks, models, demonstrations (recorded before the workers start)
  const kinematics::Chain chain = io::load_tiago_chain();
  std::map<std::string, sim::TaskSpec> tasks;
  std::map<std::string, sim::ModelPtr> models;
  std::map<std::pair<std::string, std::uint64_t>, std::vector<sim::Demonstration>> demos;
  for (long i : todo) {
    const Episode& e = episodes[i];
    if (!tasks.count(e.task)) {
      tasks[e.task] = io::load_task_by_name(e.task);
      models[e.task] = sim::load_model(tasks[e.task].scene);
    }
    const auto key = std::make_pair(e.task, e.seed);
    if (!demos.count(key)) demos[key] = io::record_task_demos(tasks[e.task], chain, e.seed);
  }

  FILE* journal = std::fopen(journal_path.c_str(), "ab");
  if (!journal) throw Error(journal_path + ": cannot append (" + std::strerror(errno) + ")");
  std::FILE* timings = std::fopen((o.out + "/timings.csv").c_str(), "ab");
  std::mutex io_mutex;
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0};
  std::string failure;
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto worker = [&]() {
    std::map<std::pair<std::string, std::uint64_t>, std::unique_ptr<episode::EpisodeRunner>> runners;
    try {
      for (size_t j = next++; j < todo.size(); j = next++) {
        const long i = todo[j];
        const Episode& e = episodes[i];
        auto& runner = runners[{e.task, e.seed}];
        if (!runner) {
          runner = std::make_unique<episode::EpisodeRunner>(tasks.at(e.task), chain, demos.at({e.task, e.seed}),
                                                            models.at(e.task));
          runner->cache_outcomes(true);
        }
        const episode::EpisodeResult r = runner->run(e.spec, e.target);
        const std::string line = std::to_string(i) + "," + row(e, r) + "\n";
        std::lock_guard<std::mutex> lock(io_mutex);
        std::fputs(line.c_str(), journal);
        std::fflush(journal);
        if (timings) {
          std::fprintf(timings, "%ld,%.3f,%.3f,%.3f,%.3f\n", i, r.plan_ms, r.ik_ms, r.sim_ms, r.total_ms);
          std::fflush(timings);
        }
        const int n = ++finished;
        if (n % 25 == 0 || n == static_cast<int>(todo.size())) {
          std::fprintf(stderr, "furrow run %s: %d/%zu episodes\n", suite.name.c_str(), n, todo.size());
        }
      }
    } catch (const std::exception& ex) {
      std::lock_guard<std::mutex> lock(io_mutex);
      if (failure.empty()) failure = ex.what();
      next = todo.size();
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  std::fclose(journal);
  if (timings) std::fclose(timings);
  if (!failure.empty()) throw Error(failure);

  done = read_journal(journal_path);
  if (done.size() == episodes.size()) write_results(suite, episodes, done, o.out);
  write_manifest(suite, o, std::chrono::duration<double>(Clock::now() - started).count(), finished);
  return finished;
}

nlohmann::json baseline_from_summary(const std::string& summary_path) {
  std::ifstream in(summary_path);
  if (!in) throw Error(summary_path + ": cannot open file (" + std::strerror(errno) + ")");
  const nlohmann::json summary = nlohmann::json::parse(in);
  nlohmann::json baseline;
  baseline["tolerance_episodes"] = 0;  // runs are deterministic on one machine
  for (const auto& [task, methods] : summary.at("sessions").at("2").items()) {
    for (const auto& [method, g] : methods.items()) {
      baseline["sr"][task][method] = g.at("sr");
      baseline["n"][task][method] = g.at("n");
    }
  }
  return baseline;
}

std::string compare_with_baseline(const nlohmann::json& summary, const nlohmann::json& baseline) {
  const int tolerance = baseline.value("tolerance_episodes", 0);
  std::string table;
  char line[160];
  for (const auto& [task, methods] : baseline.at("sr").items()) {
    for (const auto& [method, was] : methods.items()) {
      const nlohmann::json* now = nullptr;
      const auto& s2 = summary.at("sessions").at("2");
      if (s2.contains(task) && s2.at(task).contains(method)) now = &s2.at(task).at(method);
      const double before = was.get<double>();
      const double after = now ? now->at("sr").get<double>() : NAN;
      const int n = baseline.at("n").at(task).at(method);
      if (now && std::abs(after - before) <= 100.0 * tolerance / n + 1e-9) continue;
      std::snprintf(line, sizeof(line), "%-12s %-22s %9.1f %9.1f %+9.1f\n", task.c_str(), method.c_str(), before,
                    after, after - before);
      table += line;
    }
  }
  if (table.empty()) return "";
  std::snprintf(line, sizeof(line), "%-12s %-22s %9s %9s %9s\n", "task", "method", "baseline", "now", "delta");
  return std::string(line) + table;
}

void merge(const SuiteSpec& suite, const std::vector<std::string>& dirs, const std::string& out) {
  std::map<long, std::string> all;
  for (const std::string& dir : dirs) {
    for (const auto& [i, r] : read_journal(dir + "/journal.csv")) all[i] = r;
  }
  const std::vector<Episode> episodes = enumerate(suite);
  if (all.size() != episodes.size()) {
    throw Error("merge: the journals hold " + std::to_string(all.size()) + " of the suite's " +
                std::to_string(episodes.size()) + " episodes");
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  repair_journal(out + "/journal.csv", all);
  write_results(suite, episodes, all, out);
}

}  // namespace furrow::suite
