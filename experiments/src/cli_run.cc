// `furrow run`: the main job. Until the experiment suite exists, it runs a small, clearly
// labelled DMP demonstration instead.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "furrow/experiments/cli.h"
#include "furrow/experiments/csv.h"
#include "furrow/experiments/suite.h"
#include "furrow/planner/error.h"
#include "furrow/planner/generalize.h"
#include "furrow/planner/metrics.h"

namespace furrow::cli {
namespace {

/// A synthetic "seeding-like" reach: x goes out past the goal and comes back (non-monotonic,
/// as in the paper's Fig. 11), y is a monotonic minimum-jerk reach, z dips by a depth that grows
/// with the reach. Illustrative only: it is not the simulated demonstrator.
Trajectory synthetic_demo(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  const double duration = 2.0, dt = 0.01;
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  const double reach = (goal - start).norm();
  Trajectory demo;
  demo.names = {"x", "y", "z"};
  demo.t.resize(n);
  demo.values.resize(n, 3);
  for (int k = 0; k < n; ++k) {
    const double s = k * dt / duration;
    const double min_jerk = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    const double bump = std::pow(std::sin(M_PI * s), 2);
    demo.t(k) = k * dt;
    demo.values.row(k) = (start + (goal - start) * min_jerk).transpose();
    demo.values(k, 0) += 0.10 * bump;                 // out and back along x [m]
    demo.values(k, 2) -= (0.02 + 0.1 * reach) * bump;  // dip deeper for a longer reach [m]
  }
  return demo;
}

void run_dmp_demo(const std::string& out_dir) {
  std::printf("furrow run: the experiment suite (sessions 1-3, report, plots) is not built yet.\n"
              "Running a small DMP demonstration on synthetic data instead. Single episodes on\n"
              "the simulated Tiago work: ./furrow episode --task seeding --method proposed-2 "
              "--target-id 0\n\n");
  std::filesystem::create_directories(out_dir);
  const Eigen::Vector3d start(0.4, -0.2, 0.9);
  const Eigen::Vector3d lower(0.5, -0.5, 0.5), middle(0.6, -0.3, 0.5), upper(0.7, -0.1, 0.5);
  const Eigen::Vector3d far(0.7, -0.5, 0.5);  // a grid corner far from the middle demo

  // fit the demos each method needs, with that method's formulation
  const auto example = [&](const Eigen::Vector3d& goal, dmp::Formulation f) {
    dmp::DmpConfig config;
    config.formulation = f;
    return generalize::Example{goal, dmp::fit(synthetic_demo(start, goal), config)};
  };
  const Trajectory truth = synthetic_demo(start, far);
  generalize::Query query{far, start, far, std::nullopt, std::nullopt};
  std::printf("%-16s %-24s %8s %16s\n", "method", "demos (goals)", "NPE", "x overshoot [m]");
  for (const char* id : {"conventional-1", "pastor2009-1", "proposed-2"}) {
    const auto method = generalize::make_method(id);
    std::vector<generalize::Example> examples;
    if (method->examples_required() == 2) {
      examples = {example(lower, method->formulation()), example(upper, method->formulation())};
    } else {
      examples = {example(middle, method->formulation())};
    }
    const generalize::Generalization plan = method->generalize(examples, query);
    const Trajectory traj = dmp::rollout(plan.dmp, 0.01);
    const double npe = metrics::npe(traj.values, truth.values);
    std::printf("%-16s %-24s %8.4f %16.3f\n", id,
                examples.size() == 2 ? "2 (lower, upper corner)" : "1 (middle)", npe,
                traj.values.col(0).maxCoeff() - far.x());
    io::write_trajectory_csv(out_dir + "/" + std::string(id) + ".csv", traj);
  }
  io::write_trajectory_csv(out_dir + "/truth.csv", truth);
  std::printf("\ntruth (the synthetic demo at the far goal): x overshoot %.3f m\nwrote %s/*.csv\n",
              truth.values.col(0).maxCoeff() - far.x(), out_dir.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct RunArgs {
    std::string suite, out, shard = "1/1";
    int jobs = 0;
    bool resume = false, update_baseline = false;
  };
  auto o = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a suite (models/suites/*.yaml); without one, a small DMP demonstration");
  run->add_option("suite", o->suite, "Suite name (quick, paper) or YAML file");
  run->add_option("--out", o->out, "Output folder (default: results/<suite>, or results/dmp-demo)");
  run->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores)");
  run->add_option("--shard", o->shard, "I/N: run the I-th of N deterministic slices")->capture_default_str();
  run->add_flag("--resume", o->resume, "Skip the episodes already in the output's journal");
  run->add_flag("--update-baseline", o->update_baseline,
                "Rewrite tests/baselines/<suite>.json from this run's success rates");
  run->callback([o] {
    if (o->suite.empty()) {
      run_dmp_demo(o->out.empty() ? "results/dmp-demo" : o->out);
      return;
    }
    const suite::SuiteSpec spec = suite::load_suite(o->suite);
    suite::RunOptions ro;
    ro.out = o->out.empty() ? "results/" + spec.name : o->out;
    ro.jobs = o->jobs;
    ro.resume = o->resume;
    const size_t slash = o->shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      ro.shard = std::stoi(o->shard.substr(0, slash));
      ro.shards = std::stoi(o->shard.substr(slash + 1));
    } catch (const std::exception&) {
      throw Error("--shard: expected I/N, got '" + o->shard + "'");
    }
    const int n = suite::run(spec, ro);
    std::printf("ran %d episode(s) of suite %s; results in %s\n", n, spec.name.c_str(), ro.out.c_str());
    if (o->update_baseline) {
      const std::string path =
          (std::filesystem::path(FURROW_MODEL_DIR) / ".." / "tests" / "baselines" / (spec.name + ".json")).lexically_normal().string();
      io::write_file_atomically(path, suite::baseline_from_summary(ro.out + "/summary.json").dump(2) + "\n");
      std::printf("wrote the success-rate baseline %s\n", path.c_str());
    }
  });

  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("merge", "Merge the output folders of a suite's shards");
  merge->add_option("dirs", m->dirs, "Shard output folders")->required();
  merge->add_option("--out", m->out, "Merged output folder")->required();
  merge->callback([m] {
    const suite::SuiteSpec spec = suite::load_suite(m->dirs.front() + "/suite.yaml");
    suite::merge(spec, m->dirs, m->out);
    std::printf("merged %zu folder(s) of suite %s into %s\n", m->dirs.size(), spec.name.c_str(), m->out.c_str());
  });
}

}  // namespace furrow::cli
