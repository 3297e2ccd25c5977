// `furrow run`: the main job. Until the experiment suite exists, it runs a small, clearly
// labelled DMP demonstration instead.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "furrow/experiments/cli.h"
#include "furrow/experiments/csv.h"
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
  auto out = std::make_shared<std::string>("results/dmp-demo");
  CLI::App* run = app.add_subcommand("run", "Run the main job (for now: a small DMP demonstration)");
  run->add_option("--out", *out, "Output folder")->capture_default_str();
  run->callback([out] { run_dmp_demo(*out); });
}

}  // namespace furrow::cli
