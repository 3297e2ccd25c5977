// `furrow plan` and `furrow episode`: one method, one target, through the whole pipeline.
#include <cstdio>
#include <filesystem>

#include "furrow/cli/cli.h"
#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/error.h"
#include "furrow/planner/generalize.h"
#include "furrow/sim/model.h"

namespace furrow::cli {
namespace {

struct EpisodeOptions {
  std::string task, method = "proposed-2", demos, out, plan, fit;
  int target_id = -1;
  std::vector<double> target;
  int db_size = 0;
  bool guard = false, json = false, plant = false, joints = false;
};

episode::MethodSpec method_spec(const EpisodeOptions& o) {
  const int db = o.db_size == 0 && o.method != episode::kReplay ? generalize::method(o.method).default_db_size() : o.db_size;
  return episode::MethodSpec(o.method, db, o.guard);
}

/// The task's runner: demonstrations from --demos, or recorded now with the default seed, each
/// one the command uses checked in the lab (episode::recordings_used: the method's, none for a
/// plan file, and the --target-id's own if `own_target`); on the plant scene (session 3) if
/// `plant`. The method and --target-id are checked before anything is recorded.
std::unique_ptr<episode::EpisodeRunner> make_runner(const EpisodeOptions& o, sim::TaskSpec& task,
                                                    sim::ModelPtr& model, bool own_target, bool plant = false) {
  task = io::load_task_by_name(o.task);
  if (!o.fit.empty()) task.fit = fit_option(o.fit);
  if (plant && task.name != "harvesting") throw Error("--plant: the plant is harvesting's scene, not " + task.name + "'s");
  if (!plant && o.target_id >= task.n_targets()) {
    throw Error(task.source + ": target id " + std::to_string(o.target_id) + " outside 0.." + std::to_string(task.n_targets() - 1) + " (--target-id)");
  }
  const episode::MethodSpec spec = method_spec(o);
  std::set<int> used;
  if (o.plan.empty()) {
    episode::validate(spec, task);
    used = episode::recordings_used(task, spec, own_target ? o.target_id : -1);
  }
  const kinematics::Chain chain = io::load_tiago_chain();
  model = io::load_scene(task.scene);
  std::vector<sim::Demonstration> demos;
  if (o.demos.empty()) demos = io::record_task_demos(task, chain, io::kDefaultDemoSeed, model, used);
  if (plant) {
    task = episode::plant_task(task);
    model = io::load_scene(task.scene);
  }
  if (!o.demos.empty()) demos = io::read_demos(o.demos, task);
  return std::make_unique<episode::EpisodeRunner>(task, chain, std::move(demos), model);
}

void add_common(CLI::App* cmd, EpisodeOptions& o) {
  cmd->add_option("--task", o.task, "digging | seeding | irrigation | harvesting, or a task YAML")->required();
  std::string ids = "replay";
  for (const std::string& id : generalize::method_ids()) ids += " | " + id;
  cmd->add_option("--method", o.method, ids)->capture_default_str();
  cmd->add_option("--demos", o.demos, "Demonstrations written by `furrow demos` (default: record them now)");
  cmd->add_option("--db-size", o.db_size, "Demos in the database of a method that takes one (default: the method's)");
  cmd->add_flag("--workspace-guard", o.guard, "Clamp the plan into the task's workspace box");
  cmd->add_option("--fit", o.fit, "lwr | ls: how the DMPs are fitted (default: the task file's fit, else lwr)");
}

}  // namespace

void add_episode_commands(CLI::App& app) {
  auto po = std::make_shared<EpisodeOptions>();
  CLI::App* plan = app.add_subcommand("plan", "Plan a task for a target with one method, to CSV");
  add_common(plan, *po);
  plan->add_option("--target-id", po->target_id, "Grid target id");
  plan->add_option("--target", po->target, "Target X Y Z [m] (instead of --target-id)")->expected(3);
  plan->add_option("--out", po->out, "Plan CSV (t,x,y,z,qw,qx,qy,qz, then the segment index)")->required();
  plan->add_flag("--joints", po->joints, "Write the plan on the robot instead: t,<joint names>,segment");
  plan->callback([po] {
    sim::TaskSpec task;
    sim::ModelPtr model;
    if ((po->target_id >= 0) == !po->target.empty()) throw Error("plan: give either --target-id or --target X Y Z");
    auto runner = make_runner(*po, task, model, false);  // a plan reads the method's recordings only
    Eigen::Vector3d target;
    if (po->target_id >= 0) {
      target = task.target(po->target_id);
    } else {
      target = Eigen::Vector3d(po->target[0], po->target[1], po->target[2]);
      if (!target.allFinite()) throw Error("--target: expected three finite numbers");
    }
    const episode::TaskPlan p = runner->plan(method_spec(*po), target);
    if (!p.degenerate.empty()) throw Error("plan: " + p.degenerate);
    if (po->joints && !p.ik_reason.empty()) throw Error("plan --joints: the arm cannot follow the plan: " + p.ik_detail);
    Trajectory out = p.tool;
    if (po->joints) {
      out.names = runner->plan_request(target).joint_names;
      out.values = p.joints;
    }
    out.names.push_back("segment");
    out.values.conservativeResize(Eigen::NoChange, out.values.cols() + 1);
    for (int k = 0, s = 0; k < out.n_samples(); ++k) {
      while (k > p.segment_end[s]) ++s;
      out.values(k, out.values.cols() - 1) = s;
    }
    if (!po->demos.empty()) {  // never over one of the demonstrations it planned from
      for (const auto& e : std::filesystem::directory_iterator(po->demos)) io::refuse_overwriting_input(po->out, {e.path().string()}, "--out");
    }
    io::write_trajectory_csv(po->out, out);
    for (const std::string& w : p.warnings) warn(w);
    std::printf("%s plan of %s at (%.3f, %.3f, %.3f): %d samples, %s; wrote %s\n",
                method_spec(*po).label().c_str(), task.name.c_str(), target.x(), target.y(), target.z(),
                out.n_samples(), p.paper_success ? "inside the workspace box" : "LEAVES the workspace box",
                po->out.c_str());
  });

  auto eo = std::make_shared<EpisodeOptions>();
  CLI::App* ep = app.add_subcommand("episode", "Run one episode (plan, IK, MuJoCo) and judge it");
  add_common(ep, *eo);
  ep->add_option("--target-id", eo->target_id, "Grid target id")->required();
  ep->add_flag("--json", eo->json, "Print the result as JSON");
  ep->add_flag("--plant", eo->plant, "Session 3: harvesting on the plant scene; --target-id is the fruit (0-4)");
  ep->add_option("--plan", eo->plan, "Execute and judge this plan file (furrow plan's CSV) instead of planning");
  ep->callback([eo] {
    sim::TaskSpec task;
    sim::ModelPtr model;
    episode::EpisodeResult r;
    if (eo->plant) {
      // session 3: the lab's demonstrations, executed on the plant scene at a fruit
      if (eo->target_id < 0 || eo->target_id >= episode::kPlantFruits) {
        throw Error("--plant: expected a fruit number 0.." + std::to_string(episode::kPlantFruits - 1) +
                    " as --target-id, got " + std::to_string(eo->target_id));
      }
      auto runner = make_runner(*eo, task, model, false, true);
      const Eigen::Vector3d fruit = episode::plant_fruits(model, task.scene)[size_t(eo->target_id)];
      // the demonstrator at the fruit (NPE's reference), checked on the plant as the suite does
      const sim::Demonstration truth = sim::Demonstrator(task, io::load_tiago_chain(), model).record_at(fruit, eo->target_id, io::kDefaultDemoSeed);
      r = runner->run_at(method_spec(*eo), fruit, eo->target_id, truth);
    } else if (!eo->plan.empty()) {
      auto runner = make_runner(*eo, task, model, false);
      const sim::Demonstration truth = sim::Demonstrator(task, io::load_tiago_chain(), model).record_at(task.target(eo->target_id), eo->target_id, io::kDefaultDemoSeed);
      r = episode::run_plan_file(*runner, eo->plan, task.target(eo->target_id), eo->target_id, truth);
    } else {
      r = make_runner(*eo, task, model, true)->run(method_spec(*eo), eo->target_id);
    }
    std::printf("%s\n", (eo->json ? episode::format_result_json(r) : episode::format_result_table(r)).c_str());
  });
}

}  // namespace furrow::cli
