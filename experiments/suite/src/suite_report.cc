// What a researcher reads of a suite: report.md (furrow's figures beside the paper's, and why
// they differ) and the paper's Figs. 8-11 drawn with gnuplot from furrow's data.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/files.h"
#include "furrow/io/plot.h"
#include "furrow/io/process.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/sim/contacts.h"
#include "furrow/sim/model.h"
#include "suite_results.h"

namespace furrow::suite::detail {
namespace {

using nlohmann::json;

// The paper's published figures (Sec. IV.C)
const std::map<std::string, int> kPaperMi = {{"harvesting", 5}, {"digging", 9}, {"seeding", 4}, {"irrigation", 6}};
const std::map<std::string, std::string> kPaperTaskId = {
    {"harvesting", "T1"}, {"digging", "T2"}, {"seeding", "T3"}, {"irrigation", "T4"}};
/// Eq. 7 ratios above this are at risk of amplification [-]: the range is twice the net
/// displacement, so a new (g - y0) scales the excursion by twice as much as it moves the goal.
constexpr double kEq7Risk = 2.0;
/// A DoF whose range over a move exceeds its net displacement by less than this is called
/// monotonic there [m]: three times the demonstrator's 3 mm jitter, so that settling onto a
/// pose does not count as going out and back.
constexpr double kOutAndBack = 0.01;
/// An SR [%] at or above this is 100 % as the report prints it (no decimals).
constexpr double kAllPassed = 99.5;
const std::map<std::string, double> kPaperMaxNpe = {
    {"conventional-1", 0.32}, {"conventional-db", 0.09}, {"proposed-2", 0.16}};

/// A number in the report: `decimals` digits after the point, "-" when not measured (NaN).
std::string cell(double v, int decimals) { return std::isfinite(v) ? format_fixed(v, decimals) : "-"; }
/// The same with `digits` significant digits (p values).
std::string cell_sig(double v, int digits) { return std::isfinite(v) ? format_sig(v, digits) : "-"; }

double number(const json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : NAN;
}

std::string mean_sd(const json& m, int decimals, double scale = 1.0) {
  const double mean = number(m, "mean") * scale, sd = number(m, "sd") * scale;
  return cell(mean, decimals) + (std::isfinite(sd) ? " ± " + cell(sd, decimals) : "");
}

/// The method's name without database size or guard: "conventional-db/9+guard" -> "conventional-db".
std::string base_method(const std::string& label) { return label.substr(0, label.find_first_of("/+")); }

/// The guard setting the report and plots show: without the guard if the suite ran it.
bool shown_guard(const SuiteSpec& suite) {
  return std::find(suite.guards.begin(), suite.guards.end(), false) == suite.guards.end();
}

/// "12 collision, 3 ik": the counts, largest first (at most `most`, then "...").
std::string failure_list(const json& failures, size_t most = 99) {
  std::vector<std::pair<int, std::string>> v;
  for (const auto& [reason, n] : failures.items()) v.emplace_back(n.get<int>(), reason);
  std::sort(v.rbegin(), v.rend());
  std::string s;
  for (size_t i = 0; i < v.size() && i < most; ++i) s += (s.empty() ? "" : ", ") + std::to_string(v[i].first) + " " + v[i].second;
  if (v.size() > most) s += ", ...";
  return s.empty() ? "none" : s;
}

/// An SR from fewer episodes than this per demonstrator is flagged as a small sample: one
/// episode then moves it by more than 10 points.
constexpr int kSmallSample = 10;
/// The mark of a small sample and the note that explains it below a table.
constexpr const char* kSmallMark = " †";
std::string small_sample_note() {
  return "† from fewer than " + std::to_string(kSmallSample) + " episodes per demonstrator: one episode moves "
         "the SR by 100/n points (33 at n = 3). Read it as a smoke test of the method, not as its rate.\n\n";
}

/// Episodes per demonstrator behind a group's SR.
double per_demonstrator(const json& g) {
  const size_t seeds = std::max<size_t>(1, g.value("sr_by_seed", json::object()).size());
  return number(g, "n") / double(seeds);
}

/// An SR: over several demonstrators their mean ± SD, else the one value; kSmallMark after it
/// (and `small` set) when it stands on fewer than kSmallSample episodes per demonstrator.
std::string sr_text(const json& g, const char* pooled, const char* over_seeds, bool& small) {
  const json& m = g.value(over_seeds, json::object());
  const bool few = per_demonstrator(g) < kSmallSample;
  small = small || few;
  return (std::isfinite(number(m, "sd")) ? mean_sd(m, 0) : cell(number(g, pooled), 0)) + (few ? kSmallMark : "");
}
/// The same in prose: no mark.
std::string sr_text(const json& g, const char* pooled, const char* over_seeds) {
  const json& m = g.value(over_seeds, json::object());
  return std::isfinite(number(m, "sd")) ? mean_sd(m, 0) : cell(number(g, pooled), 0);
}

/// The session-2 method labels of `task`, in a stable order (the suite's), shown guard only.
std::vector<std::string> methods_of(const json& session, const std::string& task, bool guard) {
  std::vector<std::string> out;
  if (!session.contains(task)) return out;
  for (const auto& [label, g] : session.at(task).items()) {
    if ((label.find("+guard") != std::string::npos) == guard) out.push_back(label);
  }
  return out;
}

std::string image_link(const std::vector<std::string>& plots, const std::string& prefix, const std::string& alt) {
  std::string s;
  for (const std::string& p : plots) {
    if (p.rfind("plots/" + prefix, 0) == 0) s += "![" + alt + "](" + p + ")\n";
  }
  return s.empty() ? "" : "\n" + s;
}

/// Eq. 7's ratio a / |g - y0| per hand-path move and DoF of the middle demonstrations
/// (summary "eq7"), as a table with the moves where the (g - y0) scaling is at risk.
std::string amplification_section(const json& summary) {
  if (!summary.contains("eq7")) return "";
  std::ostringstream md;
  md << "## Where (g - y0) scaling is at risk (Eq. 7)\n\nFor each hand-path move of the middle target's "
        "demonstration (conventional-1's), the range a of each position DoF over the move against its net "
        "displacement |g - y0| (cm). a / |g - y0| = 1 is a monotonic motion, which the scaling of Eq. 2 generalises "
        "safely; the larger the ratio, the more a new (g - y0) amplifies the shape (paper Sec. III.C). Ratios above "
     << cell(kEq7Risk, 0) << " are in bold. Moves whose start and goal do not depend on the target keep their "
        "demonstrated amplitude (marked fixed), whatever their ratio.\n\n| task | segment | move | x | y | z |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [task, moves] : summary.at("eq7").items()) {
    for (const json& m : moves) {
      md << "| " << task << " | " << m.value("segment", "") << " | " << m.value("move", 0)
         << (m.value("fixed", false) ? " (fixed)" : "");
      for (const char* dof : {"x", "y", "z"}) {
        const json& d = m.at(dof);
        const double ratio = number(d, "ratio");
        const std::string r = std::isfinite(ratio) ? cell(ratio, 1) : "∞";
        md << " | " << (ratio > kEq7Risk && !m.value("fixed", false) ? "**" + r + "**" : r) << " ("
           << cell(100.0 * number(d, "displacement"), 1) << ")";
      }
      md << " |\n";
    }
  }
  return md.str() + "\n";
}

/// The mean SR of `label`'s base method over the tasks of session `session` (NaN if absent).
double mean_sr(const json& session, const std::string& base, bool guard) {
  std::vector<double> v;
  for (const auto& [task, ms] : session.items()) {
    for (const std::string& label : methods_of(session, task, guard)) {
      if (base_method(label) == base) v.push_back(number(ms.at(label), "sr"));
    }
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / static_cast<double>(v.size());
}

/// Fig. 11's paragraph: which of seeding's position DoFs go out and back within a target-dependent
/// move (range over net displacement, summary "eq7"), and whether conventional-1's plan leaves
/// the workspace.
std::string fig11_paragraph(const json& summary, const json& s2, bool guard) {
  if (!summary.contains("eq7") || !summary.at("eq7").contains("seeding")) return "";
  std::map<std::string, double> excursion;  // the largest range - displacement per DoF [m]
  for (const json& m : summary.at("eq7").at("seeding")) {
    if (m.value("fixed", false)) continue;
    for (const char* dof : {"x", "y", "z"}) {
      const double e = number(m.at(dof), "range") - number(m.at(dof), "displacement");
      if (std::isfinite(e)) excursion[dof] = std::max(excursion[dof], e);
    }
  }
  std::string monotonic, not_monotonic;
  for (const auto& [dof, e] : excursion) {
    std::string& list = e < kOutAndBack ? monotonic : not_monotonic;
    list += (list.empty() ? "" : ", ") + dof + " (" + cell(100.0 * e, 1) + " cm)";
  }
  std::ostringstream md;
  md << "- **Fig. 11 (seeding, tool x, y, z).** The paper's seeding has y monotonic and x going out and back. "
        "furrow's, by the largest excursion beyond the net displacement within a target-dependent move: "
     << (monotonic.empty() ? "" : "monotonic " + monotonic) << (monotonic.empty() || not_monotonic.empty() ? "" : "; ")
     << (not_monotonic.empty() ? "" : "going out and back " + not_monotonic) << ". ";
  std::string left;
  for (const std::string& label : methods_of(s2, "seeding", guard)) {
    if (base_method(label) != "conventional-1") continue;
    const json& g = s2.at("seeding").at(label);
    const double paper = number(g, "paper_sr");
    left = paper < kAllPassed ? "conventional-1's plan leaves the workspace on seeding (paper-rule SR " +
                              sr_text(g, "paper_sr", "paper_sr_over_seeds") +
                              " %): the paper's failure mode, amplification out of the workspace, reproduced."
                        : "conventional-1's plan never leaves the workspace on seeding: the paper's failure mode does "
                          "not show.";
  }
  md << left << "\n";
  return md.str();
}

/// A paragraph per paper figure: where furrow agrees, and where not, whether that is a finding
/// about the methods or a property of the simulation.
std::string figures_section(const SuiteSpec& suite, const json& summary, bool guard) {
  if (!summary.contains("sessions")) return "";
  const json& sessions = summary.at("sessions");
  std::ostringstream md;
  md << "## furrow and the paper, figure by figure\n\n";
  if (sessions.contains("1") && summary.contains("M_i")) {
    int paper = 0, ours = 0, never = 0;
    for (const auto& [task, by_guard] : summary.at("M_i").items()) {
      const auto it = kPaperMi.find(task);
      paper += it == kPaperMi.end() ? 0 : it->second;
      int largest = 0;
      const json by_seed = by_guard.value(guard ? "guard" : "no_guard", json::object());
      for (const auto& [seed, m] : by_seed.items()) largest = std::max(largest, m.get<int>());
      ours += largest;
      never += largest == suite.n_targets();
    }
    md << "- **Fig. 8 (session 1).** The paper needs " << paper << " demonstrations over its four tasks; furrow needs "
       << ours << " (the largest M_i per task over the demonstrators)"
       << (never ? ", and on " + std::to_string(never) + " task(s) conventional-db never passes 90 %" : "") << ". "
       << (ours > paper ? "A property of the simulation as much as of the method: every furrow episode is executed and "
                          "judged on contacts, tracking and the task's goal, where the paper's SR counted the workspace "
                          "rule alone."
                        : "furrow agrees: a few evenly spread demonstrations suffice.")
       << "\n";
  }
  if (sessions.contains("2")) {
    const json& s2 = sessions.at("2");
    const double proposed = mean_sr(s2, "proposed-2", guard), single = mean_sr(s2, "conventional-1", guard),
                 db = mean_sr(s2, "conventional-db", guard), ceiling = mean_sr(s2, episode::kReplay, guard);
    md << "- **Fig. 9 (session 2, SR).** Mean SR over the tasks: replay " << cell(ceiling, 0) << " %, proposed-2 "
       << cell(proposed, 0) << " %, conventional-db " << cell(db, 0) << " %, conventional-1 "
       << cell(single, 0) << " % (the paper: 95.6 %, > 90 %, about 52 % on digging and seeding). ";
    double fewest = INFINITY;  // episodes per demonstrator behind an SR
    for (const auto& [task, ms] : s2.items()) {
      for (const auto& [label, g] : ms.items()) fewest = std::min(fewest, per_demonstrator(g));
    }
    if (fewest < kSmallSample) {
      md << "Some SRs stand on " << cell(fewest, 0) << " targets per demonstrator (†): a ranking on them is a "
            "smoke test, not a finding; the paper suite runs 25. ";
    }
    if (!std::isfinite(proposed) || !std::isfinite(single) || !std::isfinite(db)) {
      md << "The suite does not run all of proposed-2, conventional-db and conventional-1, so the paper's ranking "
            "is not compared.";
    } else if (proposed >= single && proposed >= db) {
      md << "The ranking agrees with the paper's: interpolating two demonstrations generalises better than scaling "
            "one, a finding about the methods, since every method is executed the same way and the replay ceiling "
         << (!std::isfinite(ceiling) ? "was not run." : ceiling >= kAllPassed ? "is 100 %." : "is below 100 % (see its failures).");
    } else {
      md << "The ranking differs from the paper's: proposed-2 is not the best. ";
      if (ceiling >= kAllPassed) {  // false for NaN: replay not run
        md << "Since replay shows the recordings themselves execute everywhere and every method is executed the "
              "same way, this is a finding about the methods on furrow's tasks: see the failure reasons above and "
              "the Eq. 7 table.";
      } else {
        md << "Replay " << (std::isfinite(ceiling) ? "itself stays below 100 %" : "was not run")
           << ", so part of the difference may lie in the recordings or the simulation, not the methods.";
      }
    }
    md << " Where SR falls short of the paper's rule, the failures are execution failures the paper did not count.\n";
    // Fig. 10: NPE near the demonstrations and far from them
    std::string near_far, no_growth;
    double far_max = 0.0;
    for (const auto& [task, ms] : s2.items()) {
      for (const std::string& label : methods_of(s2, task, guard)) {
        if (base_method(label) != "conventional-1") continue;
        const json& g = ms.at(label);
        const double near = number(g, "npe_max_near"), far = number(g, "npe_max_far");
        near_far += (near_far.empty() ? "" : "; ") + task + " " + cell(near, 3) + " → " + cell(far, 3);
        if (!(far > near)) no_growth += (no_growth.empty() ? "" : ", ") + task;
        if (std::isfinite(far)) far_max = std::max(far_max, far);
      }
    }
    if (!near_far.empty()) {
      md << "- **Fig. 10 (NPE over the grid).** The paper: conventional-1's largest NPE grows from 0.04 next to its "
            "demonstration to 0.32 far from it. furrow, conventional-1's largest NPE within one grid step of its "
            "demonstration → elsewhere: " << near_far << ". "
         << (no_growth.empty() ? "The growth with distance agrees. "
                               : "It does not grow with distance on " + no_growth + ", where the paper's does. ")
         << (far_max < 0.32 ? "furrow's largest values stay under the paper's 0.32: its targets span the task's "
                              "workspace box (models/tasks/), where the paper's spanned the robot's reachable "
                              "workspace (a property of the task geometry, not of the method).\n"
                            : "furrow's largest values reach the paper's.\n");
    }
    md << fig11_paragraph(summary, s2, guard);
  }
  if (sessions.contains("3") && sessions.at("3").contains("harvesting")) {
    const json& h = sessions.at("3").at("harvesting");
    const std::string label = std::string("proposed-2") + (guard ? "+guard" : "");
    if (h.contains(label)) {
      const json& g = h.at(label);
      md << "- **Session 3 (the plant).** The paper: proposed-2 grasps within 8 ± 2 mm and 0.09 ± 0.02 rad, SR 100 %. "
            "furrow: " << mean_sd(g.at("grasp_position_error"), 1, 1000.0) << " mm, "
         << mean_sd(g.at("grasp_orientation_error"), 3) << " rad, SR " << sr_text(g, "sr", "sr_over_seeds")
         << " %. Smaller errors are a property of the simulation (no calibration or perception error)"
         << (number(g, "sr") < kAllPassed ? "; an SR below the paper's is a finding about extrapolating the lab's vertical "
                                      "grid to fruits in 3-D: see the session 3 failures below.\n"
                                    : "; the SR agrees.\n");
    }
  }
  return md.str() + "\n";
}

/// How the DMPs were fitted, when not by the paper's Eq. 6 for every task (a suite's `fit:`, or
/// a task file's).
std::string fit_note(const SuiteSpec& suite) {
  std::vector<std::string> ls;
  for (const std::string& name : suite.tasks) {
    const sim::TaskSpec task = suite_task(name, suite);
    if (task.fit == dmp::FitMethod::kLeastSquares) ls.push_back(task.name);
  }
  if (ls.empty()) return "";
  if (ls.size() == suite.tasks.size()) {
    return " Every DMP's weights were fitted by ridge least squares (`fit: ls`), not by the paper's Eq. 6.";
  }
  return " The DMP weights of " + io::join(ls, ", ") + " were fitted by ridge least squares (`fit: ls` in " +
         (ls.size() > 1 ? "their task files" : "its task file") + "), the other tasks' by the paper's Eq. 6.";
}

}  // namespace

std::string report_markdown(const SuiteSpec& suite, const json& summary, const std::vector<std::string>& plots,
                            const std::string& renders_index) {
  std::ostringstream md;
  const bool guard = shown_guard(suite);
  const std::string shown = guard ? "with the workspace guard" : "without the workspace guard";
  const size_t n_seeds = suite.demo_seeds.size();
  std::string seeds;
  for (std::uint64_t s : suite.demo_seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  md << "# furrow report: suite `" << suite.name << "`\n\n"
     << summary.value("episodes", 0) << " episodes (" << summary.value("episodes_run", 0) << " run"
     << (summary.value("episodes", 0) > summary.value("episodes_run", 0) ? ", the rest derived from session 1" : "")
     << "), " << n_seeds << " simulated demonstrator" << (n_seeds > 1 ? "s" : "") << " (seed" << (n_seeds > 1 ? "s " : " ")
     << seeds << "). Tables show the runs " << shown
     << "; every number, both guard settings and every seed included, is in `summary.json`, every episode in "
        "`episodes.csv`, timings and the machine in `timings.csv` and `manifest.json`."
     << fit_note(suite) << "\n\n"
     << "**How furrow differs from the paper by construction.** The paper's demonstrations came from one person "
        "guiding a real Tiago; furrow's come from a simulated demonstrator (`sim/demonstrator.h`: minimum-jerk "
        "hand paths, Fitts-law timing, seeded person-to-person jitter, one arm posture carried over the grid), "
        "fixed before any method ran, and every recording is replayed and judged before it is used. The paper "
        "counted an episode as a success when the planned path stayed in the task's reachable workspace (its SR, "
        "Eq. 12); furrow executes every plan in MuJoCo, the same way for every method (`sim/arm_ik.h`), and also "
        "fails it for IK and joint speed, for contacts that push (a normal force above "
     << cell(sim::kCollisionForce, 0) << " N held for " << cell(1000.0 * sim::kCollisionHold, 0)
     << " ms, or a held object pressed " << cell(1000.0 * sim::kHeldPenetration, 0)
     << " mm into something), for tracking and for the task's goal. The paper's own rule is reported beside "
        "furrow's as \"paper rule\". `replay` executes each target's own recording as it is: the ceiling of every "
        "method.";
  if (n_seeds > 1) md << " SRs are the mean ± SD over the demonstrators of each demonstrator's SR over the targets.";
  md << "\n\n";

  // session 1
  if (summary.contains("M_i")) {
    md << "## Session 1: demonstrations needed for SR > 90 % (M_i)\n\n| task | paper | furrow |\n|---|---|---|\n";
    int paper_total = 0, furrow_total = 0;
    for (const auto& [task, by_guard] : summary.at("M_i").items()) {
      const auto it = kPaperMi.find(task);
      const json& by_seed = by_guard.value(guard ? "guard" : "no_guard", json::object());
      std::string ms;
      int largest = 0;
      for (const std::uint64_t seed : suite.demo_seeds) {  // the suite's order, not the keys' text order
        if (!by_seed.contains(std::to_string(seed))) continue;
        const int m = by_seed.at(std::to_string(seed)).get<int>();
        ms += (ms.empty() ? "" : ", ") + std::to_string(m);
        largest = std::max(largest, m);
      }
      md << "| " << task << " | " << (it == kPaperMi.end() ? "-" : std::to_string(it->second)) << " | " << ms
         << (largest == suite.n_targets() ? " (" + std::to_string(suite.n_targets()) + ": never above 90 %)" : "") << " |\n";
      paper_total += it == kPaperMi.end() ? 0 : it->second;
      furrow_total += largest;
    }
    md << "| total | " << paper_total << " | " << furrow_total << " (the largest per task) |\n\n"
       << (n_seeds > 1 ? "One M_i per demonstrator, in the suite's seed order. " : "")
       << "The database grows by farthest-point sampling from the middle target, so k demonstrations cover the "
          "grid evenly; a target is planned from its nearest demonstration.\n"
       << image_link(plots, "fig8", "Fig. 8: SR and NPE against the number of demonstrations") << "\n";
  }

  // session 2
  if (summary.contains("sessions") && summary.at("sessions").contains("2")) {
    const json& s2 = summary.at("sessions").at("2");
    md << "## Session 2: every method over the targets\n\n### Success rate [%]: furrow and the paper's rule\n\n"
          "The paper: proposed-2 and conventional-db > 90 % on every task (mean 95.6 %), conventional-1 about "
          "52 % on digging and seeding.\n\n| task | method | SR | paper rule | NPE | HLI [m/s²] | DBT [min] | "
          "max NPE (paper) | failures | first collisions |\n|---|---|---|---|---|---|---|---|---|---|\n";
    bool small = false;
    for (const auto& [task, ms] : s2.items()) {
      for (const std::string& label : methods_of(s2, task, guard)) {
        const json& g = ms.at(label);
        const auto paper_max = kPaperMaxNpe.find(base_method(label));
        const double max_npe = summary.contains("max_npe") && summary.at("max_npe").contains(task)
                                   ? number(summary.at("max_npe").at(task), label.c_str())
                                   : NAN;
        md << "| " << task << " | " << label << " | " << sr_text(g, "sr", "sr_over_seeds", small) << " | "
           << sr_text(g, "paper_sr", "paper_sr_over_seeds", small) << " | " << mean_sd(g.at("npe"), 3) << " | "
           << mean_sd(g.at("hli"), 2) << " | " << cell(number(g, "dbt_minutes"), 0) << " | "
           << cell(max_npe, 3) << (paper_max == kPaperMaxNpe.end() ? "" : " (" + cell(paper_max->second, 2) + ")")
           << " | " << failure_list(g.value("failures", json::object())) << " | "
           << failure_list(g.value("collision_pairs", json::object()), 3) << " |\n";
      }
    }
    md << (small ? "\n" + small_sample_note() : "")
       << image_link(plots, "fig9", "Fig. 9: NPE, HLI, DBT and SR per method and task")
       << image_link(plots, "fig10", "Fig. 10: NPE over the target grid") << image_link(plots, "fig11", "Fig. 11")
       << "\n";

    md << "### Statistics\n\nWilcoxon signed-rank tests on the per-episode NPE and HLI, paired by demonstrator "
          "and target, Bonferroni-corrected (p < 0.05 / N_c); all p-values are in `summary.json` (`wilcoxon_npe`, "
          "`wilcoxon_hli`). Significant NPE differences " << shown << ":\n\n";
    if (summary.contains("wilcoxon_npe")) {
      for (const auto& [task, by_guard] : summary.at("wilcoxon_npe").items()) {
        const char* key = guard ? "guard" : "no_guard";
        if (!by_guard.contains(key)) continue;
        std::string sig;
        for (const auto& [pair, w] : by_guard.at(key).items()) {
          if (w.value("significant", false)) sig += (sig.empty() ? "" : "; ") + pair + " (p " + cell_sig(number(w, "p"), 2) + ")";
        }
        md << "- " << task << ": " << (sig.empty() ? "none" : sig) << "\n";
      }
    }
    md << "\n";
  }
  md << amplification_section(summary);
  md << figures_section(suite, summary, guard);

  // session 3
  if (summary.contains("sessions") && summary.at("sessions").contains("3")) {
    md << "## Session 3: harvesting on the plant (5 fruits)\n\nThe executed grasp frame at the grasp against the "
          "nominal grasp pose at each fruit. The paper (proposed-2, a real tomato plant): 8 ± 2 mm, 0.09 ± 0.02 "
          "rad, SR 100 %.\n\n| method | position error [mm] | orientation error [rad] | SR [%] | failures | first "
          "collisions |\n|---|---|---|---|---|---|\n";
    const json& s3 = summary.at("sessions").at("3");
    bool small = false;
    for (const std::string& label : methods_of(s3, "harvesting", guard)) {
      const json& g = s3.at("harvesting").at(label);
      md << "| " << label << " | " << mean_sd(g.at("grasp_position_error"), 1, 1000.0) << " | "
         << mean_sd(g.at("grasp_orientation_error"), 3) << " | " << sr_text(g, "sr", "sr_over_seeds", small) << " | "
         << failure_list(g.value("failures", json::object())) << " | "
         << failure_list(g.value("collision_pairs", json::object()), 3) << " |\n";
    }
    md << (small ? "\n" + small_sample_note() : "") << "\nThe grasp errors are measured where the execution reached the grasp (rows that failed before it are "
          "left out of the mean). furrow's errors are those of a simulated servo tracking a planned path; the "
          "paper's include a real robot's calibration and perception. The plant's leaves yield and its stems are "
          "sprung (`models/scenes/harvesting_plant.xml`); its fruits sit in 3-D around the lab's vertical grid, so "
          "the plans extrapolate the lab's demonstrations.\n\n";
  }
  md << "## Files\n\n";
  if (!renders_index.empty()) {
    md << "- [the rendered episodes](" << renders_index << "): contact sheets of the sampled failures and "
          "successes, failures first, and their frames\n";
  } else {
    md << "- renders: none in this run. `furrow run " << suite.name << " --resume --out DIR --render sample` "
          "draws a sample of the successes and failures (`failures` or `all` draw more), and "
          "`furrow render --results DIR --episode ID` any one episode\n";
  }
  md << "- `episodes.csv`: one row per episode (its `contact` column names the first collision's pair); "
        "`summary.json`: every figure above and the p-values\n"
        "- `plots/`: the figures; `manifest.json`: revision, versions, machine, wall time, peak memory\n";
  return md.str();
}

namespace {

/// Every string in a script: gnuplot's quoting, which refuses control characters.
std::string gp(const std::string& s) { return io::gnuplot_quote(s); }

/// One colour per series (Dark2 and Paired): a suite's methods fit before any repeats.
const char* kColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02",
                          "#a6761d", "#666666", "#1f78b4", "#b15928", "#fb9a99", "#000000"};
constexpr size_t kNumColours = sizeof kColours / sizeof kColours[0];

/// Fig. 8: session 1's SR and NPE against the number of demonstrations, one line per task.
std::string fig8_script(const SuiteSpec& suite, const json& s1, bool guard) {
  std::ostringstream d, s;
  std::vector<std::string> tasks;
  for (const auto& [task, ms] : s1.items()) {
    tasks.push_back(task);
    for (int k = 1; k <= suite.n_targets(); ++k) {
      const std::string label = "conventional-db/" + std::to_string(k) + (guard ? "+guard" : "");
      if (!ms.contains(label)) continue;
      const json& g = ms.at(label);
      d << k << " " << number(g, "sr") << " " << number(g.at("npe"), "mean") << " " << number(g.at("npe"), "sd") << "\n";
    }
    d << "\n\n";
  }
  s << "$d << EOD\n" << d.str() << "EOD\n"
    << "set terminal pngcairo size 1100,800 font 'sans,11'\nset output out\nset datafile missing 'nan'\n"
    << "set multiplot layout 2,1 title " << gp("Session 1 (suite " + suite.name + "): conventional-db with k demonstrations") << "\n"
    << "set grid\nset xrange [0.5:" << suite.n_targets() + 0.5 << "]\nset xtics " << (suite.n_targets() > 30 ? 5 : 1)
    << "\nset key outside right\nset ylabel 'SR [%]'\nset yrange [0:105]\nset arrow 1 from 0.5,90 to "
    << suite.n_targets() + 0.5 << ",90 nohead dt 2 lc rgb 'black'\n"
    << "plot ";
  for (size_t i = 0; i < tasks.size(); ++i) {
    s << (i ? ", " : "") << "$d index " << i << " using 1:2 with linespoints lw 2 pt 7 lc rgb '" << kColours[i % kNumColours]
      << "' title " << gp(tasks[i]);
  }
  s << "\nunset arrow 1\nset ylabel 'NPE'\nset yrange [0:*]\nset xlabel 'demonstrations in the database (k)'\nplot ";
  for (size_t i = 0; i < tasks.size(); ++i) {
    s << (i ? ", " : "") << "$d index " << i << " using 1:3:4 with yerrorlines lw 2 pt 7 lc rgb '" << kColours[i % kNumColours]
      << "' title " << gp(tasks[i]);
  }
  s << "\nunset multiplot\n";
  return s.str();
}

/// Fig. 9: NPE, HLI (mean, SD), DBT and SR per method and task; a star marks a method whose
/// NPE (HLI) differs significantly from proposed-2's (Wilcoxon, Bonferroni).
std::string fig9_script(const SuiteSpec& suite, const json& summary, bool guard) {
  const json& s2 = summary.at("sessions").at("2");
  // one series per method; with session 1, conventional-db's database size is each task's M_i
  const bool m_i = summary.contains("M_i");
  const auto series_of = [m_i](const std::string& label) {
    if (!m_i || base_method(label) != "conventional-db" || label.find('/') == std::string::npos) return label;
    return "conventional-db/M_i" + std::string(label.find("+guard") != std::string::npos ? "+guard" : "");
  };
  std::vector<std::string> tasks, methods;
  std::map<std::pair<std::string, std::string>, std::string> label_of;  // (task, series) -> label
  for (const auto& [task, ms] : s2.items()) {
    tasks.push_back(task);
    for (const std::string& m : methods_of(s2, task, guard)) {
      label_of[{task, series_of(m)}] = m;
      if (std::find(methods.begin(), methods.end(), series_of(m)) == methods.end()) methods.push_back(series_of(m));
    }
  }
  const std::string gkey = guard ? "guard" : "no_guard";
  const auto star = [&](const char* test, const std::string& task, const std::string& label) {
    const std::string a = label.substr(0, label.find('+'));
    if (a == "proposed-2" || !summary.contains(test) || !summary.at(test).contains(task)) return std::string("\"\"");
    const json& t = summary.at(test).at(task).value(gkey, json::object());
    for (const auto& key : {a + " vs proposed-2", "proposed-2 vs " + a}) {
      if (t.contains(key) && t.at(key).value("significant", false)) return std::string("\"*\"");
    }
    return std::string("\"\"");
  };
  double fewest = INFINITY;  // episodes per demonstrator behind an SR
  for (const auto& [task, ms] : s2.items()) {
    for (const auto& [label, g] : ms.items()) fewest = std::min(fewest, per_demonstrator(g));
  }
  const double width = 0.8 / std::max<size_t>(methods.size(), 1);
  std::ostringstream s;
  struct Panel {
    const char* title;
    const char* field;
    const char* test;
  };
  const Panel panels[] = {{"NPE", "npe", "wilcoxon_npe"}, {"HLI [m/s^2]", "hli", "wilcoxon_hli"},
                          {"DBT [min]", "dbt_minutes", nullptr}, {"SR [%]", "sr", nullptr}};
  for (int p = 0; p < 4; ++p) {
    s << "$p" << p << " << EOD\n";
    for (size_t m = 0; m < methods.size(); ++m) {
      for (size_t t = 0; t < tasks.size(); ++t) {
        const double x = double(t) + (double(m) - (double(methods.size()) - 1.0) / 2.0) * width;
        const auto label = label_of.find({tasks[t], methods[m]});
        if (label == label_of.end()) continue;
        const json& g = s2.at(tasks[t]).at(label->second);
        const json& v = g.at(panels[p].field);
        const double mean = v.is_object() ? number(v, "mean") : v.get<double>();
        const double sd = v.is_object() ? number(v, "sd") : 0.0;
        s << x << " " << mean << " " << (std::isfinite(sd) ? sd : 0.0) << " "
          << (panels[p].test ? star(panels[p].test, tasks[t], label->second) : "\"\"") << "\n";
      }
      s << "\n\n";
    }
    s << "EOD\n";
  }
  s << "set terminal pngcairo size 1400,900 font 'sans,11'\nset output out\nset datafile missing 'nan'\n"
    << "set multiplot layout 2,2 title "
    << gp("Session 2 (suite " + suite.name + "): mean and SD over the targets; * p < 0.05/N_c against proposed-2" +
          (fewest < kSmallSample ? "; small sample: some SRs stand on " + cell(fewest, 0) + " targets per demonstrator" : ""))
    << "\n"
    << "set grid ytics\nset style fill solid 0.8 border -1\nset boxwidth " << width << "\nset xrange [-0.6:"
    << double(tasks.size()) - 0.4 << "]\nset xtics (";
  for (size_t t = 0; t < tasks.size(); ++t) s << (t ? ", " : "") << gp(tasks[t]) << " " << t;
  s << ")\nset key top left font ',9'\n";
  for (int p = 0; p < 4; ++p) {
    s << "set title " << gp(panels[p].title) << "\nset yrange [0:*]\nplot ";
    for (size_t m = 0; m < methods.size(); ++m) {
      s << (m ? ", " : "") << "$p" << p << " index " << m << " using 1:2 with boxes lc rgb '" << kColours[m % kNumColours]
        << "' title " << (p == 0 ? gp(methods[m]) : "''") << ", $p" << p << " index " << m
        << " using 1:2:3 with yerrorbars lc rgb 'black' pt 0 notitle, $p" << p << " index " << m
        << " using 1:($2+$3):4 with labels offset 0,0.6 font ',14' notitle";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

/// Fig. 10: NPE over the target grid per method for one task; the demonstrations marked.
std::string fig10_script(const SuiteSpec& suite, const sim::TaskSpec& task, const std::vector<Row>& rows,
                         bool guard) {
  std::map<std::string, std::map<int, double>> npe;  // label -> target -> NPE (first seed)
  std::vector<std::string> methods;
  std::map<std::string, episode::MethodSpec> spec;  // label -> the method
  for (const Row& r : rows) {
    if (r.session != 2 || r.task != task.name || r.workspace_guard != guard || r.demo_seed != suite.demo_seeds.front()) continue;
    if (!npe.count(label_of(r))) methods.push_back(label_of(r));
    npe[label_of(r)][r.target_id] = r.npe;
    spec.emplace(label_of(r), method_of(r, suite));
  }
  if (methods.empty()) return "";
  std::map<std::string, double> largest;
  double top = 0.0;
  for (const auto& [m, v] : npe) {
    for (const auto& [t, x] : v) {
      if (std::isfinite(x)) largest[m] = std::max(largest[m], x);
    }
    top = std::max(top, largest[m]);
  }
  std::ostringstream s;
  const int cols = std::min<int>(3, static_cast<int>(methods.size()));
  const int lines = (static_cast<int>(methods.size()) + cols - 1) / std::max(cols, 1);
  // each run target a filled cell, so that a grid the suite ran in part is a heat map too
  s << "set terminal pngcairo size " << 420 * cols << "," << 380 * lines + 60 << " font 'sans,10'\nset output out\n"
    << "set multiplot layout " << lines << "," << cols << " title "
    << gp("NPE over the " + task.name + " target grid (suite " + suite.name + "); grey: not run; red dots: the "
          "demonstrations the method uses") << "\n"
    << "set palette defined (0 '#ffffcc', 0.5 '#fd8d3c', 1 '#800026')\nset cbrange [0:" << (top > 0 ? top : 1.0)
    << "]\nset size ratio -1\nset xrange [-0.5:" << task.columns - 0.5 << "]\nset yrange [-0.5:" << task.rows - 0.5
    << "]\nset xtics 1\nset ytics 1\nset xlabel 'grid column'\nset ylabel 'grid row'\nunset key\n"
    << "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb '#e0e0e0' fillstyle solid noborder\n"
    << "set style fill solid 1.0 noborder\n";
  for (const std::string& label : methods) {
    const std::vector<int> demos = episode::database_targets(task, spec.at(label));
    s << "$g << EOD\n";
    int run = 0;
    for (const auto& [id, value] : npe[label]) {
      if (!std::isfinite(value)) continue;
      s << id % task.columns << " " << id / task.columns << " " << value << "\n";
      ++run;
    }
    s << "EOD\n$m << EOD\n";
    for (int id : demos) s << id % task.columns - 0.3 << " " << id / task.columns + 0.3 << "\n";  // the cell's corner
    const std::string of = run < task.n_targets() ? ", " + std::to_string(run) + " of " + std::to_string(task.n_targets()) + " targets" : "";
    s << "EOD\nset title " << gp(label + " (max " + cell(largest[label], 3) + of + ")")
      << "\nplot $g using 1:2:(0.5):(0.5):3 with boxxyerror fillcolor palette, "
         "$g using 1:2:(sprintf('%.3f', $3)) with labels font ',8', $m using 1:2 with points pt 7 ps 1.2 lc rgb 'red'\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

/// Fig. 11: the tool's x, y and z over time at a far target, each session-2 method's plan
/// against the demonstration there.
std::string fig11_script(const SuiteSpec& suite, const sim::TaskSpec& task, int target,
                         const std::vector<std::pair<std::string, Trajectory>>& plans, const Trajectory& demo) {
  std::ostringstream s;
  s << "$d << EOD\n";
  for (const auto* t : [&] {
         std::vector<const Trajectory*> all{&demo};
         for (const auto& [l, p] : plans) all.push_back(&p);
         return all;
       }()) {
    for (int k = 0; k < t->n_samples(); k += 2) {
      s << t->t(k) << " " << t->values(k, 0) << " " << t->values(k, 1) << " " << t->values(k, 2) << "\n";
    }
    s << "\n\n";
  }
  const Eigen::Vector3d p = task.target(target);
  s << "EOD\nset terminal pngcairo size 1100,950 font 'sans,11'\nset output out\n"
    << "set multiplot layout 3,1 title "
    << gp(task.name + " at target " + std::to_string(target) + " (" + cell(p.x(), 2) + ", " + cell(p.y(), 2) +
          ", " + cell(p.z(), 2) + "), the grid corner farthest from the middle demonstration (suite " +
          suite.name + ")")
    << "\nset grid\nset key outside right font ',9'\n";
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    s << "set ylabel '" << axes[a] << " [m]'\n" << (a == 2 ? "set xlabel 't [s]'\n" : "")
      << "plot $d index 0 using 1:" << a + 2 << " with lines lw 3 lc rgb 'black' title 'demonstration at the target'";
    for (size_t i = 0; i < plans.size(); ++i) {
      s << ", $d index " << i + 1 << " using 1:" << a + 2 << " with lines lw 2 lc rgb '" << kColours[i % kNumColours]
        << "' title " << gp(plans[i].first);
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

std::vector<std::string> write_plots(const SuiteSpec& suite, const Results& results, const std::string& out) {
  std::vector<std::string> written;
  const json& summary = results.summary;
  if (!summary.contains("sessions")) return written;
  const bool guard = shown_guard(suite);
  if (!io::program_installed("gnuplot")) {
    std::fprintf(stderr, "furrow: warning: gnuplot is not installed (./furrow installs gnuplot-nox): no plots\n");
    return written;
  }
  std::filesystem::create_directories(out + "/plots");
  const auto draw = [&](const std::string& name, const std::string& script) {
    if (script.empty()) return;  // no data for it
    io::run_gnuplot(script, io::path_under(out, name));  // a failure (a full disk) is an error, not a gap
    written.push_back(name);
  };
  const json& sessions = summary.at("sessions");
  if (sessions.contains("1")) draw("plots/fig8_session1.png", fig8_script(suite, sessions.at("1"), guard));
  if (!sessions.contains("2")) return written;
  draw("plots/fig9_indices.png", fig9_script(suite, summary, guard));
  for (const std::string& name : suite.tasks) {
    const sim::TaskSpec task = suite_task(name, suite);
    draw("plots/fig10_npe_" + name + ".png", fig10_script(suite, task, results.rows, guard));
  }

  // Fig. 11: plan every session-2 method at the far target (planning only: no simulation)
  const std::string name = std::find(suite.tasks.begin(), suite.tasks.end(), "seeding") != suite.tasks.end()
                               ? "seeding" : suite.tasks.front();
  const sim::TaskSpec task = suite_task(name, suite);
  // the grid corner farthest from the middle demonstration, of those proposed-2 was not shown
  const auto from_middle = [&](int id) { return (task.target(id) - task.target(task.middle_target)).norm(); };
  int far = -1;
  for (int id : {0, task.columns - 1, (task.rows - 1) * task.columns, task.n_targets() - 1}) {
    if (id == task.boundary_targets[0] || id == task.boundary_targets[1]) continue;
    if (far < 0 || from_middle(id) > from_middle(far) + 1e-12) far = id;
  }
  const std::uint64_t seed = suite.demo_seeds.front();
  std::vector<std::pair<std::string, episode::MethodSpec>> methods;  // session 2's at the far target
  std::set<int> used = {far};                                         // and the recordings they use
  std::set<std::string> seen;
  for (const Row& r : results.rows) {
    if (r.session != 2 || r.task != name || r.workspace_guard != guard || r.demo_seed != seed || r.target_id != far) continue;
    if (!seen.insert(label_of(r)).second) continue;
    const episode::MethodSpec spec = method_of(r, suite);
    if (spec.method == episode::kExternal) continue;  // a report runs no program
    methods.emplace_back(label_of(r), spec);
    const std::set<int> its = episode::recordings_used(task, spec, far);
    used.insert(its.begin(), its.end());
  }
  const sim::ModelPtr model = sim::load_model(task.scene);
  const std::vector<sim::Demonstration> demos = io::record_task_demos(task, io::load_tiago_chain(), seed, model, used);
  episode::EpisodeRunner runner(task, io::load_tiago_chain(), demos, model);
  std::vector<std::pair<std::string, Trajectory>> plans;
  for (const auto& [label, spec] : methods) {
    const episode::TaskPlan plan = runner.plan(spec, task.target(far));
    if (plan.degenerate.empty()) plans.emplace_back(label, plan.tool);
  }
  draw("plots/fig11_" + name + "_tool_xyz.png", fig11_script(suite, task, far, plans, demos[size_t(far)].tool));
  return written;
}

}  // namespace furrow::suite::detail
