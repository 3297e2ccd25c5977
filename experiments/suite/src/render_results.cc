// `furrow render --results DIR --episode ID`: a row of a suite's results, run again with frames.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "furrow/io/demos.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/error.h"
#include "furrow/suite/suite.h"

namespace furrow::suite {
namespace fs = std::filesystem;

render::RenderedEpisode render_results_row(const std::string& results_dir, long episode_id,
                                           const std::string& renders_dir, const render::RenderSettings& settings) {
  const std::string csv_path = (fs::path(results_dir) / "episodes.csv").string();
  std::ifstream in(csv_path);
  if (!in) throw Error(csv_path + ": cannot open (give --results the folder `furrow run --out` wrote)");
  std::string line;
  if (!std::getline(in, line) || line != episode::csv_header()) {
    throw Error(csv_path + ":1: not the header of an episodes.csv of furrow run");
  }
  long index = -1;
  std::string text;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (++index == episode_id) {
      text = line;
      break;
    }
  }
  if (episode_id < 0 || text.empty()) {
    throw Error(csv_path + ": no episode " + std::to_string(episode_id) + " (ids are 0-based rows, 0.." +
                std::to_string(index) + ")");
  }
  const std::string where = csv_path + ":" + std::to_string(episode_id + 2);
  const episode::EpisodeRow row = episode::parse_row(text, where);
  if (row.session == 3) throw Error(where + ": session 3 episodes (the plant) cannot be re-rendered by furrow render yet");
  const SuiteSpec s = load_suite((fs::path(results_dir) / "suite.yaml").string());
  // the row names a task and a method of that suite, never a file of its own
  if (std::find(s.tasks.begin(), s.tasks.end(), row.task) == s.tasks.end()) {
    throw Error(where + ": column 'task': '" + io::printable(row.task) + "' is not a task of " + s.source);
  }
  if (!io::is_valid_name(row.method)) throw Error(where + ": column 'method': " + io::name_problem(row.method));
  const episode::MethodSpec spec = method_of(row, s);
  const sim::TaskSpec task = suite_task(row.task, s);  // on the suite's grid
  const kinematics::Chain chain = io::load_tiago_chain();
  if (row.target_id < 0 || row.target_id >= task.n_targets()) {
    throw Error(where + ": column 'target_id': " + std::to_string(row.target_id) + " is outside the grid");
  }
  const sim::ModelPtr model = io::load_scene(task.scene);
  std::vector<sim::Demonstration> demos = io::record_task_demos(
      task, chain, row.demo_seed, model, episode::recordings_used(task, spec, row.target_id));
  const sim::Demonstration truth = demos.at(static_cast<std::size_t>(row.target_id));
  episode::EpisodeRunner runner(task, chain, std::move(demos), model);
  const std::string root = renders_dir.empty() ? (fs::path(results_dir) / "renders").string() : renders_dir;
  render::RenderedEpisode r = render::render_episode(runner, task, model, spec, row.target_id, truth, "",
                                     render::episode_dir(root, task.name, spec, row.target_id, row.demo_seed), settings);
  r.session = row.session;
  r.seed = row.demo_seed;
  return r;
}

}  // namespace furrow::suite
