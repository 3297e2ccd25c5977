#pragma once
/// \file suite.h
/// Experiment suites (models/suites/*.yaml): the paper's sessions as a deterministic list of
/// episodes, run by worker threads, journaled as they finish, resumable and shardable.
///
/// Sessions (paper Sec. IV.B.4):
///   1  conventional-db with k = 1..25 demonstrations over the targets of every task. Many k
///      choose the same demonstration for a target; such episodes are computed once (the runner
///      caches outcomes by plan) and the rows are not changed by it.
///   2  every other method of the suite over the targets; conventional-db's rows at M_i demos
///      (the smallest k with SR > 90 % in session 1; 25 if none) are session 1's rows at k = M_i.
/// Both run for each workspace_guard setting of the suite.
///
/// Files (DIR = --out):
///   journal.csv    one line per finished episode, "<index>,<row>", appended and flushed;
///                  --resume skips the indices it holds (a cut last line is dropped)
///   episodes.csv   every row, in the suite's order: byte-identical whatever --jobs or --shard
///                  and after an interrupted-then-resumed run (no timings here)
///   timings.csv    index, plan/IK/simulation/total milliseconds (these vary run to run)
///   summary.json   per session, task, method and guard: SR, paper SR, NPE and HLI mean and SD,
///                  DBT; M_i per task; pairwise Wilcoxon p-values of session 2 with Bonferroni
/// episodes.csv and summary.json are written when the journal holds every episode (a whole run,
/// or `furrow merge` of all shards).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "furrow/experiments/episode.h"

namespace furrow::suite {

struct SuiteSpec {
  std::string name;
  std::string source;                    ///< the YAML file
  std::vector<int> sessions;             ///< of 1, 2
  std::vector<std::string> tasks;
  std::vector<int> targets;              ///< grid target ids; empty: all of them
  std::vector<std::uint64_t> demo_seeds; ///< one demonstration set per seed
  std::vector<bool> guards;              ///< workspace_guard settings to run
  std::vector<episode::MethodSpec> methods;
  double dbt_minutes_per_demo = 5.0;     ///< DBT's recording time per demonstration [min]
};

/// A suite by name (models/suites/<name>.yaml) or path. Unknown keys, a missing task, an empty
/// target list or a database size past the grid are errors naming the file, line and key.
SuiteSpec load_suite(const std::string& name_or_path);

/// One episode of a suite.
struct Episode {
  int session = 2;
  std::string task;
  episode::MethodSpec spec;
  std::uint64_t seed = 1;
  int target = 0;
};

/// The episodes the runner runs, in the suite's order (session 2's conventional-db rows are
/// derived, not run).
std::vector<Episode> enumerate(const SuiteSpec& suite);

struct RunOptions {
  std::string out;        ///< output folder
  int jobs = 0;           ///< worker threads; 0: the number of cores
  int shard = 1;          ///< this shard, 1..shards
  int shards = 1;         ///< episodes i with i % shards == shard - 1 are this shard's
  bool resume = false;    ///< skip the episodes already in out/journal.csv
};

/// Runs the shard's episodes, then writes episodes.csv and summary.json if the journal is whole.
/// Returns the number of episodes run now.
int run(const SuiteSpec& suite, const RunOptions& options);

/// Combines the journals of `dirs` (the shards of one suite) into `out`, then writes
/// episodes.csv and summary.json.
void merge(const SuiteSpec& suite, const std::vector<std::string>& dirs, const std::string& out);

/// The header of episodes.csv.
std::string csv_header();

/// Success rates of `summary.json` (the file at `summary_path`) as a regression baseline:
/// {"tolerance_episodes": 1, "sr": {"<task>": {"<method label>": SR [%]}}} for session 2.
nlohmann::json baseline_from_summary(const std::string& summary_path);

/// Compares a summary with a baseline. Returns "" when every SR is within the baseline's
/// tolerance (in episodes of its group), else a table: task, method, baseline, now, delta.
std::string compare_with_baseline(const nlohmann::json& summary, const nlohmann::json& baseline);

}  // namespace furrow::suite
