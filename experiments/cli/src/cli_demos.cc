// `furrow demos`: record the simulated demonstrator's 25 demonstrations of a task (or import a
// user's joint recording), write them as CSV, optionally plot them with gnuplot.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>

#include "furrow/cli/cli.h"
#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/io/plot.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/error.h"
#include "furrow/io/progress.h"

namespace furrow::cli {
namespace {

struct DemosOptions {
  std::string task, out, import;
  std::uint64_t seed = io::kDefaultDemoSeed;
  bool plot = false, force = false;
};

/// What marks a folder as furrow's demonstrations (io::check_output_folder).
const std::vector<std::pair<std::string, std::string>> kDemosMarker = {{"index.csv", "target_id,target_x,target_y,target_z,joints_file"}};

void run_demos(const DemosOptions& o) {
  const kinematics::Chain chain = io::load_tiago_chain();
  if (!o.import.empty()) {
    const Trajectory joints = io::read_trajectory_csv(o.import);
    const Trajectory tool = sim::tool_from_joints(chain, joints, o.import);
    std::filesystem::create_directories(o.out);
    const std::string out = o.out + "/" + std::filesystem::path(o.import).stem().string() + "_tool.csv";
    io::refuse_overwriting_input(out, {o.import}, "--out");
    io::write_trajectory_csv(out, tool);
    std::printf("FK of %d samples of %s; wrote %s\n", joints.n_samples(), o.import.c_str(), out.c_str());
    return;
  }
  if (o.task.empty()) throw Error("demos: give --task NAME (or --import joints.csv)");
  if (o.seed > UINT32_MAX) throw Error("--seed: expected a seed, an integer 0..4294967295, got " + std::to_string(o.seed));
  const sim::TaskSpec task = io::load_task_by_name(o.task);
  io::check_output_folder(o.out, kDemosMarker, o.force);
  const auto n = static_cast<size_t>(task.n_targets());
  ui::Progress progress("demos " + task.name, n, ::isatty(STDERR_FILENO) == 1, "demonstrations");
  const sim::ModelPtr scene = io::load_scene(task.scene);  // every recording is replayed there
  std::set<int> every;
  for (int id = 0; id < task.n_targets(); ++id) every.insert(id);
  const std::vector<sim::Demonstration> demos = io::record_task_demos(
      task, chain, o.seed, scene, every,
      n >= ui::kShowDemoProgress ? std::function<void()>([&] { progress.episode_done(); }) : nullptr);
  io::write_demos(o.out, task, demos);
  double total = 0.0;
  int fallbacks = 0;
  std::string retaken;  // the targets demonstrated again, their replay not clean at first
  for (const sim::Demonstration& d : demos) {
    total += d.duration();
    fallbacks += d.joint_space_fallbacks;
    if (d.take > 0) retaken += " " + std::to_string(d.target_id) + " (take " + std::to_string(d.take + 1) + ")";
  }
  std::printf("recorded %zu demonstrations of %s (seed %llu, %.1f s of motion on average); wrote %s/index.csv\n",
              demos.size(), task.name.c_str(), static_cast<unsigned long long>(o.seed),
              total / static_cast<double>(demos.size()), o.out.c_str());
  if (!retaken.empty()) std::printf("demonstrated again, their first take not clean: target%s\n", retaken.c_str());
  if (fallbacks > 0) {
    std::printf("%d transfer(s) the arm could not follow by hand path were moved in joint space\n", fallbacks);
  }
  if (o.plot) {
    const std::string png = io::path_under(o.out, task.name + "_paths.png");
    io::plot_demos(png, task, demos);
    std::printf("plotted the tool paths; wrote %s\n", png.c_str());
  }
}

}  // namespace

void add_demos_command(CLI::App& app) {
  auto o = std::make_shared<DemosOptions>();
  CLI::App* demos = app.add_subcommand("demos", "Record the simulated demonstrator's demonstrations of a task");
  demos->add_option("--task", o->task, "digging | seeding | irrigation | harvesting, or a task YAML");
  demos->add_option("--seed", o->seed, "Demonstrator seed")->capture_default_str();
  demos->add_option("--out", o->out, "Output folder")->required();
  demos->add_flag("--plot", o->plot, "Plot the tool paths (top and side views) with gnuplot");
  demos->add_option("--import", o->import, "A joint CSV (t,<joint names>) to convert to a tool CSV by FK");
  demos->add_flag("--force", o->force, "Write into a non-empty --out that holds no demonstrations of furrow's");
  demos->callback([o] { run_demos(*o); });
}

}  // namespace furrow::cli
