// summary.json from a suite's rows: success rates, the indices' moments, M_i, Wilcoxon tests.
#include "suite_results.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <tuple>

#include "furrow/io/demos.h"
#include "furrow/sim/demonstrator.h"

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/planner/error.h"
#include "furrow/planner/stats.h"

namespace furrow::suite {
namespace detail {
namespace {

constexpr double kSessionOneSr = 90.0;  // M_i: the smallest k with SR above this [%]
constexpr double kAlpha = 0.05;         // Bonferroni: p < alpha / N_c

nlohmann::json moments(const std::vector<double>& v) {
  return {{"mean", v.empty() ? NAN : stats::mean(v)}, {"sd", v.size() < 2 ? NAN : stats::standard_deviation(v)}};
}

/// M_i per (task, seed, guard): the smallest session-1 database with SR > 90 % (every target
/// if none).
std::map<std::tuple<std::string, std::uint64_t, bool>, int> m_i_of(const std::vector<Row>& rows, int n_targets) {
  std::map<std::tuple<std::string, std::uint64_t, bool>, std::map<int, std::pair<int, int>>> by_k;
  for (const Row& r : rows) {
    if (r.session != 1) continue;
    auto& [n, ok] = by_k[std::make_tuple(r.task, r.demo_seed, r.workspace_guard)][r.db_size];
    ++n;
    ok += r.success;
  }
  std::map<std::tuple<std::string, std::uint64_t, bool>, int> m_i;
  for (const auto& [key, ks] : by_k) {
    int m = n_targets;
    for (const auto& [k, n_ok] : ks) {
      if (100.0 * n_ok.second / n_ok.first > kSessionOneSr) {
        m = k;
        break;
      }
    }
    m_i[key] = m;
  }
  return m_i;
}

/// Pairwise Wilcoxon signed-rank tests of `index` between the methods of one session-2 task and
/// guard setting, paired by target and seed, with the Bonferroni threshold.
nlohmann::json pairwise_wilcoxon(const std::vector<const Row*>& rows, double Row::*index) {
  std::map<std::string, std::map<std::pair<std::uint64_t, int>, double>> by_method;
  for (const Row* r : rows) {
    // the replay's indices are zero by construction: nothing to compare
    if (r->method != episode::kReplay) by_method[episode::MethodSpec(r->method, r->db_size).label()][{r->demo_seed, r->target_id}] = (*r).*index;
  }
  std::vector<std::string> names;
  for (const auto& [m, v] : by_method) names.push_back(m);
  const int n_c = std::max(1, static_cast<int>(names.size() * (names.size() - 1) / 2));
  nlohmann::json out = nlohmann::json::object();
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
      out[names[a] + " vs " + names[b]] = {{"p", w.p_value},
                                           {"n", w.n_eff},
                                           {"method", stats::to_string(w.method)},
                                           {"bonferroni_threshold", stats::bonferroni_threshold(kAlpha, n_c)},
                                           {"significant", stats::bonferroni_significant(w.p_value, kAlpha, n_c)}};
    }
  }
  return out;
}

}  // namespace

std::string label_of(const Row& r) { return episode::MethodSpec(r.method, r.db_size, r.workspace_guard).label(); }

Results summarize(const SuiteSpec& suite, const std::map<long, std::string>& journal) {
  Results out;
  std::vector<Row>& rows = out.rows;
  for (const auto& [i, text] : journal) rows.push_back(episode::parse_row(text, "journal.csv, episode " + std::to_string(i)));
  nlohmann::json& summary = out.summary;
  summary["suite"] = suite.name;
  summary["episodes_run"] = rows.size();

  // M_i from session 1; session 2's conventional-db rows are session 1's at k = M_i
  const auto m_i = m_i_of(rows, suite.n_targets());
  for (const auto& [key, m] : m_i) {
    summary["M_i"][std::get<0>(key)][std::get<2>(key) ? "guard" : "no_guard"][std::to_string(std::get<1>(key))] = m;
  }
  if (std::find(suite.sessions.begin(), suite.sessions.end(), 2) != suite.sessions.end()) {
    std::vector<Row> derived;
    for (const Row& r : rows) {
      const auto it = m_i.find(std::make_tuple(r.task, r.demo_seed, r.workspace_guard));
      if (r.session == 1 && it != m_i.end() && r.db_size == it->second) {
        Row d = r;
        d.session = 2;
        derived.push_back(d);
      }
    }
    rows.insert(rows.end(), derived.begin(), derived.end());
  }
  summary["episodes"] = rows.size();

  // per session, task and method (label): SR, paper SR, the indices' mean and SD, DBT
  std::map<std::string, sim::TaskSpec> tasks;  // the suite's grid of each task (session 2's targets)
  for (const std::string& t : suite.tasks) tasks.emplace(t, suite_task(t, suite));
  std::map<std::tuple<int, std::string, std::string>, std::vector<const Row*>> groups;
  for (const Row& r : rows) groups[std::make_tuple(r.session, r.task, label_of(r))].push_back(&r);
  for (const auto& [key, group] : groups) {
    std::vector<double> npe, hli, pos, ori;
    int ok = 0, paper = 0;
    double speed = 0.0;
    std::map<std::string, int> reasons, contacts;  // why the failures failed; the collisions' pairs
    std::map<std::uint64_t, std::pair<int, std::pair<int, int>>> by_seed;  // n, (successes, paper rule)
    for (const Row* r : group) {
      ok += r->success;
      paper += r->paper_success;
      auto& [n_seed, ok_seed] = by_seed[r->demo_seed];
      ++n_seed;
      ok_seed.first += r->success;
      ok_seed.second += r->paper_success;
      if (!r->success) ++reasons[r->reason];
      if (!r->success && r->reason == "collision") ++contacts[r->contact];
      if (std::isfinite(r->max_joint_speed_ratio)) speed = std::max(speed, r->max_joint_speed_ratio);
      for (auto [v, x] : {std::pair{&npe, r->npe}, {&hli, r->hli}, {&pos, r->exec_key_position_error},
                          {&ori, r->exec_key_orientation_error}}) {
        if (std::isfinite(x)) v->push_back(x);
      }
    }
    nlohmann::json g;
    g["n"] = group.size();
    g["sr"] = 100.0 * ok / static_cast<double>(group.size());
    g["paper_sr"] = 100.0 * paper / static_cast<double>(group.size());
    g["npe"] = moments(npe);
    g["hli"] = moments(hli);
    g["grasp_position_error"] = moments(pos);
    g["grasp_orientation_error"] = moments(ori);
    g["failures"] = reasons;
    g["collision_pairs"] = contacts;
    g["max_joint_speed_ratio"] = speed;
    // the spread over demonstrators: SR per demonstrator seed, its mean and SD
    std::vector<double> sr_seeds, paper_seeds;
    for (const auto& [seed, counts] : by_seed) {
      const double n_seed = counts.first;
      sr_seeds.push_back(100.0 * counts.second.first / n_seed);
      paper_seeds.push_back(100.0 * counts.second.second / n_seed);
      g["sr_by_seed"][std::to_string(seed)] = sr_seeds.back();
    }
    g["sr_over_seeds"] = moments(sr_seeds);
    g["paper_sr_over_seeds"] = moments(paper_seeds);
    const std::string& task_name = std::get<1>(key);
    const sim::TaskSpec grid_task = tasks.count(task_name) ? tasks.at(task_name) : suite_task(task_name, suite);
    g["dbt_minutes"] = episode::demos_recorded(grid_task, method_of(*group.front(), suite)) * suite.dbt_minutes_per_demo;
    if (std::get<0>(key) == 2 && tasks.count(task_name)) {
      // the largest NPE within one grid step of a demonstration the method uses, and elsewhere
      const sim::TaskSpec& task = tasks.at(task_name);
      const Row& first = *group.front();
      std::vector<int> demos;
      if (first.method != episode::kReplay) demos = episode::database_targets(task, method_of(first, suite));
      const double step = std::max(task.row_step.norm(), task.column_step.norm()) + 1e-9;
      double near = NAN, far = NAN;
      for (const Row* r : group) {
        double d = std::numeric_limits<double>::infinity();
        for (int id : demos) d = std::min(d, (task.target(id) - task.target(r->target_id)).norm());
        double& slot = d <= step ? near : far;
        if (std::isfinite(r->npe)) slot = std::isnan(slot) ? r->npe : std::max(slot, r->npe);
      }
      g["npe_max_near"] = near;
      g["npe_max_far"] = far;
    }
    summary["sessions"][std::to_string(std::get<0>(key))][std::get<1>(key)][std::get<2>(key)] = g;
  }

  // session 2: pairwise Wilcoxon signed-rank tests on NPE and HLI, paired by demonstrator seed
  // and target, Bonferroni
  std::map<std::pair<std::string, bool>, std::vector<const Row*>> by_task;
  for (const Row& r : rows) {
    if (r.session == 2) by_task[{r.task, r.workspace_guard}].push_back(&r);
  }
  for (const auto& [key, group] : by_task) {
    const char* guard = key.second ? "guard" : "no_guard";
    summary["wilcoxon_npe"][key.first][guard] = pairwise_wilcoxon(group, &Row::npe);
    summary["wilcoxon_hli"][key.first][guard] = pairwise_wilcoxon(group, &Row::hli);
  }
  // the largest NPE per session-2 method and task (the paper quotes maxima)
  for (const Row& r : rows) {
    if (r.session != 2 || !std::isfinite(r.npe) || r.method == episode::kReplay) continue;
    nlohmann::json& m = summary["max_npe"][r.task][label_of(r)];
    if (m.is_null() || r.npe > m.get<double>()) m = r.npe;
  }
  return out;
}

nlohmann::json amplification(const SuiteSpec& suite) {
  nlohmann::json out = nlohmann::json::object();
  const kinematics::Chain chain = io::load_tiago_chain();
  for (const std::string& name : suite.tasks) {
    const sim::TaskSpec task = suite_task(name, suite);
    const sim::ModelPtr scene = io::load_scene(task.scene);
    const sim::Demonstration d = sim::Demonstrator(task, chain, scene).record(task.middle_target, suite.demo_seeds.front());
    int a = 0, index = 0;
    nlohmann::json moves = nlohmann::json::array();
    for (const sim::DemoMove& m : d.moves) {
      size_t s = 0;
      while (s + 1 < d.segment_end.size() && m.last > d.segment_end[s]) ++s;
      ++index;
      if (!m.joint_space) {
        nlohmann::json j;
        j["segment"] = d.segment_names[s];
        j["move"] = index;
        j["fixed"] = episode::move_is_fixed(task, d, index - 1);
        for (int c = 0; c < 3; ++c) {
          const Eigen::VectorXd v = d.tool.values.col(c).segment(a, m.last - a + 1);
          const double displacement = std::abs(v(v.size() - 1) - v(0)), range = v.maxCoeff() - v.minCoeff();
          j[std::string(1, "xyz"[c])] = {{"displacement", displacement}, {"range", range},
                                          {"ratio", displacement > 0.0 ? range / displacement : INFINITY}};
        }
        moves.push_back(j);
      }
      a = m.last;
    }
    out[name] = moves;
  }
  return out;
}

}  // namespace detail

nlohmann::json baseline_from_summary(const std::string& summary_path) {
  std::ifstream in = io::open_for_reading(summary_path);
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

}  // namespace furrow::suite
