#pragma once
/// \file suite.h
/// Experiment suites (models/suites/*.yaml): the paper's sessions as a deterministic list of
/// episodes, run by worker threads, journaled as they finish, resumable and shardable.
///
/// Sessions (paper Sec. IV.B.4):
///   1  conventional-db with k = 1..25 demonstrations over the targets of every task. Many k
///      choose the same demonstration for a target; such episodes are computed once (the runners
///      share DMP rollouts by their bytes and outcomes by plan) and the rows are not changed by
///      it. A worker that meets a plan another worker is executing defers that episode.
///   2  every other method of the suite over the targets; conventional-db's rows at M_i demos
///      (the smallest k with SR > 90 % in session 1; 25 if none) are session 1's rows at k = M_i.
///   3  harvesting on the plant scene (models/scenes/harvesting_plant.xml): every method of the
///      suite with a fixed database (conventional-db at M_i is session 2's alone), planned from
///      the lab's demonstrations, at the five fruits fruit_0..4 (target_id = the fruit's
///      number); the NPE reference is the demonstrator at that fruit. Its figures are the
///      executed grasp frame's position and orientation error at the grasp (exec_key_*) and SR.
/// Every session runs for each workspace_guard setting of the suite.
///
/// Files (DIR = --out):
///   .lock          held while a run, merge or report writes into DIR: a second one refuses
///   journal.csv    the run's fingerprint, then one line per finished episode (journal.h),
///                  appended and synced; --resume skips the indices it holds (a cut last line
///                  is dropped, any other damage refused) and refuses another run's journal
///   suite.yaml     the suite as it ran (suite_text); tasks/NAME/ the copies of its own task files
///   episodes.csv   every row, in the suite's order: byte-identical whatever --jobs or --shard
///                  and after an interrupted-then-resumed run. It holds no timings, which vary
///                  from run to run: those are in timings.csv.
///   timings.csv    index, plan, IK, simulation, physics (inside mj_step) and total [ms]
///   summary.json   per session, task and method: SR, paper SR, NPE, HLI and the grasp errors
///                  (mean, SD), DBT; M_i per task; session 2's pairwise Wilcoxon tests
///   report.md      the paper's figures beside furrow's; plots/*.png, the paper's Figs. 8-11
///   index.html     report.md as a page, and every episode in a table that filters by task,
///                  method, seed, outcome and reason, with each rendered one's contact sheet,
///                  frames and video (report_html.cc; static, it works opened from disk)
///   manifest.json  suite, fingerprint, seeds, git revision, versions, GL renderer, machine, wall
///                  and render time, episodes per second, peak memory; written first, so that
///                  the folder is furrow's (a non-empty --out without it is refused)
/// With a render policy other than none, the selected episodes of a whole run are rendered
/// afterwards into renders_dir, out/renders (frames, contact sheets, videos, index.md;
/// episode_renderer.h), and report.md and index.html are written again to link them.
/// episodes.csv, summary.json, report.md, index.html and plots/ are written when the journal holds every
/// episode (a whole run, `furrow merge` of all shards, or `furrow report`).

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "furrow/episode/episode_runner.h"
#include "furrow/episode/episode_row.h"
#include "furrow/render/episode_renderer.h"

namespace furrow::suite {

/// A suite's own target grid, replacing every task's 5 x 5 one: `rows` x `columns` targets (odd
/// numbers, so that there is a middle target) spanning `extent` times the task grid's span about
/// its middle. proposed-2's boundary targets stay the same corners.
struct GridSpec {
  int rows = 5, columns = 5;
  double extent = 1.0;
};

struct SuiteSpec {
  std::string name;
  std::string source;                    ///< the YAML file
  std::vector<int> sessions;             ///< of 1, 2
  std::vector<std::string> tasks;        ///< names: of models/tasks/, or given by task_files
  std::map<std::string, std::string> task_files;  ///< the tasks the suite names by file: name -> path
  std::vector<int> targets;              ///< grid target ids; empty: all of them
  std::vector<std::uint64_t> demo_seeds; ///< one demonstration set per seed
  std::vector<bool> guards;              ///< workspace_guard settings to run
  std::vector<episode::MethodSpec> methods;
  double dbt_minutes_per_demo = 5.0;     ///< DBT's recording time per demonstration [min]
  std::string render = "none";           ///< none | failures | sample | all (issue 7)
  GridSpec grid;                         ///< the paper's 5 x 5 unless the suite says otherwise
  std::optional<dmp::FitMethod> fit;     ///< every task's fit (sim::TaskSpec::fit), if given
  nlohmann::json document;               ///< the file's keys but render, normalised (identity)
  int n_targets() const { return grid.rows * grid.columns; }  ///< session 1's largest database
};

/// `task` (loaded from its YAML) on the suite's grid (GridSpec). \throws furrow::Error when a
/// target falls outside the task's workspace box.
sim::TaskSpec on_grid(sim::TaskSpec task, const SuiteSpec& suite);

/// The YAML file of the suite's task `name`: the file the suite names, else models/tasks/<name>.yaml.
std::string task_file(const SuiteSpec& suite, const std::string& name);

/// The files of the suite's own task `name` (a key of task_files) that are not furrow's: the task
/// file, then what its scene reads beside it, each as (its path from the task file's folder, its
/// path). A run copies them into tasks/<name>/ beside its results, and its suite.yaml names the copy.
/// \throws furrow::Error when a scene beside the task file reads a file elsewhere, models/ too:
/// the copy could not reach it by the same relative path (a scene of one's own holds a copy of
/// what it includes, models/tiago/tiago_body.xml for instance).
std::vector<std::pair<std::string, std::string>> own_task_files(const SuiteSpec& suite, const std::string& name);

/// The task `name` as the suite runs it: its YAML on the suite's grid, with the suite's fit.
sim::TaskSpec suite_task(const std::string& name, const SuiteSpec& suite);

/// A suite by name (models/suites/<name>.yaml) or path. A task is a name of models/tasks/ or the
/// path of a task file of one's own (one with a '/' or ending in .yaml), relative to the suite
/// file and inside its folder, named otherwise than models/tasks/' own. Unknown keys, a missing
/// task, an empty target list, a session other than 1-3 or a database size past the grid are
/// errors naming the file, line and key.
SuiteSpec load_suite(const std::string& name_or_path);

/// A run's identity: the suite file's keys normalised (comments, layout and key order aside; the
/// render policy left out: it changes no episode), its demonstrator seeds (--seed's if given),
/// the SHA-256 of every task, scene (and what it includes) and robot file it reads, and furrow's
/// version; `hash` is the SHA-256 of them all. The journal's header and manifest.json carry it.
struct Fingerprint {
  std::string hash;
  nlohmann::json parts;  ///< {"suite.<key>": value, "file <path>": sha256, "furrow": version}; the
                         ///< path of a suite's own task file is its copy's, "tasks/NAME/..."
};
Fingerprint fingerprint(const SuiteSpec& suite);

/// What differs between two fingerprints' parts, "<part>: <there> there, <here> here; ..." ("" if
/// nothing), `there` and `here` naming the two sides.
std::string fingerprint_difference(const nlohmann::json& there, const nlohmann::json& here,
                                   const std::string& there_name, const std::string& here_name);

/// The most episodes one suite may hold (its list is made in memory) and one run (a shard) may run.
inline constexpr long kMaxSuiteEpisodes = 4'000'000;
inline constexpr long kMaxRunEpisodes = 500'000;

/// The number of episodes of enumerate(suite), counted without making the list.
long count_episodes(const SuiteSpec& suite);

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

/// The order --shard splits a suite's episodes in (their indices of enumerate()): N shards run N
/// equal consecutive parts of it. It keeps together the episodes that can share work in one
/// process: a task's episodes of one demonstrator (its recordings), and among them those at one
/// target, in every session, method, database and guard, whose plans often coincide (the guard
/// does not change a plan; session 2's conventional-1 plans as session 1's conventional-db of 1
/// demonstration does, and databases of k and k + 1 often pick the same). Tasks in the order they
/// first appear, then seeds, then the lab before the plant (session 3), then targets.
std::vector<long> shard_order(const SuiteSpec& suite, const std::vector<Episode>& episodes);

struct RunOptions {
  std::string out;        ///< output folder
  int jobs = 0;           ///< worker threads; 0: the number of cores
  int shard = 1;          ///< this shard, 1..shards
  /// Shard I of N runs positions n (I-1) / N up to n I / N of shard_order() (n episodes).
  int shards = 1;
  bool resume = false;    ///< skip the episodes already in out/journal.csv
  bool force = false;     ///< write into a non-empty folder that holds no results of furrow's
  bool progress_tty = false;  ///< redraw a progress bar in place (stderr is a terminal)
  /// After a whole run: none | failures | sample | all (episode_renderer.h), into renders_dir.
  std::string render = "none";
  std::string renders_dir;
  /// quality, camera, format (--render-format png | mp4 | both) of the renders
  render::RenderSettings render_settings;
};

struct RunStats {
  int ran = 0;               ///< episodes run now
  int failed = 0;            ///< of which failed
  int checked = 0;           ///< recordings replayed to check them (see run())
  int retaken = 0;           ///< of which demonstrated again, not clean at first (sim::Demonstrator)
  bool interrupted = false;  ///< Ctrl-C or SIGTERM stopped it (what finished is in the journal)
  int signal = 0;            ///< which: SIGINT or SIGTERM
  bool complete = false;     ///< the journal holds every episode: the results were written
  double wall_s = 0.0;     ///< the episodes and the results
  double render_s = 0.0;   ///< rendering, after them
};

/// Runs the shard's episodes, then writes the results if the journal is whole. Ctrl-C (SIGINT)
/// or SIGTERM lets the episodes in hand finish and stops; a second one kills. Refuses (before
/// writing anything) a journal of another run (fingerprint, shard) or a damaged one, a non-empty
/// folder that is not furrow's (unless force), and a suite too big (kMaxSuiteEpisodes,
/// kMaxRunEpisodes). \throws furrow::Error
/// when the output folder is locked, exists without --resume, or cannot be written (what was
/// journaled is kept).
RunStats run(const SuiteSpec& suite, const RunOptions& options);

/// Combines the journals of `dirs` (the shards of one suite) into `out`, then writes the
/// results. \throws furrow::Error naming the folders for shards of different runs (fingerprints),
/// shards that overlap or are missing, and a damaged journal.
void merge(const SuiteSpec& suite, const std::vector<std::string>& dirs, const std::string& out, bool force = false);

/// Writes the results of a finished run in `dir` again from its journal and suite.yaml (after
/// a change in the report, or for shards merged by hand).
void report(const std::string& dir);

/// `furrow render --results DIR --episode ID`: episode ID is the 0-based row of DIR/episodes.csv
/// (the first row after the header is 0). Reads DIR/suite.yaml, records the demonstrations
/// with the row's seed and runs the row's episode again with frames. Session 3 rows are not
/// supported yet (furrow::Error). renders_dir "" is results_dir/renders (where
/// `furrow run` renders and index.html looks: `furrow report` then adds the episode there).
render::RenderedEpisode render_results_row(const std::string& results_dir, long episode_id,
                                           const std::string& renders_dir, const render::RenderSettings& settings);

/// The method of a row of episodes.csv: the suite's entry of that method (its kernels; an
/// external method's command), with the row's database size and guard setting.
episode::MethodSpec method_of(const episode::EpisodeRow& row, const SuiteSpec& suite);

/// Success rates of `summary.json` (the file at `summary_path`) as a regression baseline:
/// {"tolerance_episodes": 1, "sr": {"<task>": {"<method label>": SR [%]}}} for session 2.
nlohmann::json baseline_from_summary(const std::string& summary_path);

/// Compares a summary with a baseline. Returns "" when every SR is within the baseline's
/// tolerance (in episodes of its group), else a table: task, method, baseline, now, delta.
std::string compare_with_baseline(const nlohmann::json& summary, const nlohmann::json& baseline);

}  // namespace furrow::suite
