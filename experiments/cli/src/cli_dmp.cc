// `furrow dmp fit|rollout|generalize`: DMPs on the user's own CSV data. No method logic lives
// here: fitting is planner/dmp, generalisation is planner/generalize.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "furrow/cli/cli.h"
#include "furrow/io/csv.h"
#include "furrow/io/dmp_json.h"
#include "furrow/io/files.h"
#include "furrow/planner/generalize.h"
#include "furrow/planner/metrics.h"

namespace furrow::cli {
namespace {

/// Values given on the command line for every column of a model (positions and, when present,
/// qw qx qy qz), split into the position vector and the orientation.
struct ColumnValues {
  Eigen::VectorXd position;
  std::optional<Eigen::Quaterniond> orientation;
};

ColumnValues split_columns(const dmp::DmpParams& p, const std::vector<double>& values,
                           const std::string& option) {
  const std::vector<std::string> names = p.column_names();
  if (values.size() != names.size()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : " ") + n;
    throw Error(option + ": expected " + std::to_string(names.size()) + " values (" + list +
                "), got " + std::to_string(values.size()));
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error(option + ": value for '" + names[i] + "' is " + io::format_double(values[i]) +
                  ", expected a finite number");
    }
  }
  ColumnValues out;
  out.position.resize(p.n_dofs());
  const int oc = p.orientation_column;
  for (int d = 0; d < p.n_dofs(); ++d) out.position(d) = values[(oc >= 0 && d >= oc) ? d + 4 : d];
  if (oc >= 0) {
    Eigen::Quaterniond q(values[oc], values[oc + 1], values[oc + 2], values[oc + 3]);
    if (q.norm() < 1e-9) throw Error(option + ": the quaternion qw qx qy qz has zero norm");
    out.orientation = q.normalized();
  }
  return out;
}

/// Kernels per DoF: more than this is no model of a demonstration (and its matrices would not fit).
constexpr int kMaxKernels = 1000;
/// Samples of a rollout: 10^7 (about a day at 100 Hz, 0.5 GB for 7 columns).
constexpr double kMaxSamples = 1e7;

void check_kernels(int kernels) {
  if (kernels > kMaxKernels) {
    throw Error("--kernels: expected at most " + std::to_string(kMaxKernels) + " kernels per DoF, got " +
                std::to_string(kernels));
  }
}

void check_samples(double duration, double dt) {
  if (duration / dt > kMaxSamples) {
    throw Error("--dt " + io::format_double(dt) + " over " + io::format_double(duration) + " s: " +
                io::format_double(std::floor(duration / dt)) + " samples, more than 10000000");
  }
}

void check_step(double dt, const char* option) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw Error(std::string(option) + ": expected a positive number of seconds, got " +
                io::format_double(dt));
  }
}

/// Fit the demo read from `path`, prefixing errors with the file name.
dmp::DmpParams fit_demo(const Trajectory& demo, const std::string& path, const dmp::DmpConfig& config) {
  try {
    return dmp::fit(demo, config);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

/// NPE of a rollout against the demo it was fitted on, positions only.
double reproduction_npe(const Trajectory& demo, const dmp::DmpParams& p) {
  const Trajectory rep = dmp::rollout(p, demo.dt(), demo.duration());
  const std::vector<int> cols = demo.position_columns();
  const int n = std::min(demo.n_samples(), rep.n_samples());
  Eigen::MatrixXd a(n, cols.size()), b(n, cols.size());
  for (size_t c = 0; c < cols.size(); ++c) {
    a.col(static_cast<Eigen::Index>(c)) = rep.values.col(cols[c]).head(n);
    b.col(static_cast<Eigen::Index>(c)) = demo.values.col(cols[c]).head(n);
  }
  return metrics::npe(a, b);
}

struct FitOptions {
  std::string demo, out, formulation = "ijspeert";
  std::string fit = dmp::to_string(dmp::DmpConfig{}.fit);
  int kernels = 50;
};

void run_fit(const FitOptions& o) {
  dmp::DmpConfig config;
  config.formulation = dmp::parse_formulation(o.formulation);
  config.fit = fit_option(o.fit);
  config.n_basis = o.kernels;
  check_kernels(o.kernels);
  io::refuse_overwriting_input(o.out, {o.demo}, "--out");
  const Trajectory demo = io::read_trajectory_csv(o.demo);
  const dmp::DmpParams p = fit_demo(demo, o.demo, config);
  const double npe = reproduction_npe(demo, p);
  io::save_dmp(o.out, p);
  std::printf("fitted a DMP (%s, %s fit) to %s: %d position DoF(s)%s, %d kernels, tau %.4g s, dt %.4g s\n",
              dmp::to_string(p.formulation), dmp::to_string(config.fit), o.demo.c_str(), p.n_dofs(),
              p.has_orientation() ? " + orientation" : "", p.basis.size(), p.tau, p.dt);
  std::printf("reproduction NPE (Eq. 9) %.3g; wrote %s\n", npe, o.out.c_str());
}

struct RolloutOptions {
  std::string model, out;
  std::vector<double> start, goal;
  double tau = -1.0, dt = -1.0, duration = -1.0;
};

void run_rollout(const RolloutOptions& o) {
  io::refuse_overwriting_input(o.out, {o.model}, "--out");
  dmp::DmpParams p = io::load_dmp(o.model);
  if (!o.start.empty()) {
    const ColumnValues s = split_columns(p, o.start, "--start");
    p.y0 = s.position;
    if (s.orientation) p.q0 = *s.orientation;
  }
  if (!o.goal.empty()) {
    const ColumnValues g = split_columns(p, o.goal, "--goal");
    p.g = g.position;
    if (g.orientation) p.qg = *g.orientation;
  }
  if (o.tau != -1.0) {
    check_step(o.tau, "--tau");
    p.tau = o.tau;
  }
  const double dt = o.dt == -1.0 ? p.dt : o.dt;
  check_step(dt, "--dt");
  double duration = p.tau;
  if (o.duration != -1.0) {
    check_step(o.duration, "--duration");
    duration = o.duration;
  }
  check_samples(duration, dt);
  const Trajectory traj = dmp::rollout(p, dt, duration);
  io::write_trajectory_csv(o.out, traj);
  std::printf("rolled out %s for %.4g s at dt %.4g s (%d samples); wrote %s\n", o.model.c_str(),
              duration, dt, traj.n_samples(), o.out.c_str());
}

struct GeneralizeOptions {
  std::string method, out;
  std::vector<std::string> demos;
  std::vector<double> start, goal;
  int kernels = 50;
  double dt = -1.0;
};

void run_generalize(const GeneralizeOptions& o) {
  const std::unique_ptr<generalize::Method> method = generalize::make_method(o.method);
  dmp::DmpConfig config;
  config.formulation = method->formulation();
  config.n_basis = o.kernels;
  check_kernels(o.kernels);
  io::refuse_overwriting_input(o.out, o.demos, "--out");

  // every demo is an example labelled by its own goal
  std::vector<generalize::Example> examples;
  for (const std::string& path : o.demos) {
    generalize::Example e;
    e.dmp = fit_demo(io::read_trajectory_csv(path), path, config);
    e.target = e.dmp.g;
    if (!examples.empty() && e.dmp.column_names() != examples.front().dmp.column_names()) {
      throw Error(path + ": columns differ from those of " + o.demos.front());
    }
    examples.push_back(std::move(e));
  }
  const dmp::DmpParams& first = examples.front().dmp;
  generalize::Query query;
  const ColumnValues g = split_columns(first, o.goal, "--goal");
  query.g = g.position;
  query.qg = g.orientation;
  query.target = query.g;
  query.y0 = first.y0;
  if (!o.start.empty()) {
    const ColumnValues s = split_columns(first, o.start, "--start");
    query.y0 = s.position;
    query.q0 = s.orientation;
  }
  const generalize::Generalization plan = method->generalize(examples, query);
  for (const std::string& w : plan.warnings) warn(o.method + ": " + w);
  for (const std::string& n : plan.notes) std::fprintf(stderr, "furrow: note: %s: %s\n", o.method.c_str(), n.c_str());
  const double dt = o.dt == -1.0 ? plan.dmp.dt : o.dt;
  check_step(dt, "--dt");
  check_samples(plan.dmp.tau, dt);
  const Trajectory traj = dmp::rollout(plan.dmp, dt);
  io::write_trajectory_csv(o.out, traj);
  std::printf("%s from %zu demo(s): tau %.4g s%s; wrote %s\n", o.method.c_str(), o.demos.size(),
              plan.dmp.tau, plan.extrapolated ? " (extrapolated)" : "", o.out.c_str());
}

}  // namespace

dmp::FitMethod fit_option(const std::string& value) {
  try {
    return dmp::parse_fit_method(value);
  } catch (const Error& e) {
    throw Error(std::string("--") + e.what());
  }
}

void warn(const std::string& text) { std::fprintf(stderr, "furrow: warning: %s\n", text.c_str()); }

void add_dmp_commands(CLI::App& app) {
  CLI::App* dmp = app.add_subcommand("dmp", "Fit, roll out and generalise DMPs on your own CSV data");
  dmp->require_subcommand(1);

  auto fit_o = std::make_shared<FitOptions>();
  CLI::App* fit = dmp->add_subcommand("fit", "Fit a DMP to a demonstration CSV (t,<dof names>)");
  fit->add_option("demo", fit_o->demo, "Demonstration CSV")->required();
  fit->add_option("--out", fit_o->out, "Model JSON to write")->required();
  fit->add_option("--kernels", fit_o->kernels, "Gaussian kernels per DoF")->capture_default_str();
  fit->add_option("--formulation", fit_o->formulation, "ijspeert | relative | pastor2009")
      ->capture_default_str();
  fit->add_option("--fit", fit_o->fit,
                  "lwr (per-kernel locally weighted regression) | ls (global ridge least squares)")
      ->capture_default_str();
  fit->callback([fit_o] { run_fit(*fit_o); });

  auto roll_o = std::make_shared<RolloutOptions>();
  CLI::App* roll = dmp->add_subcommand("rollout", "Roll out a DMP model to a trajectory CSV");
  roll->add_option("model", roll_o->model, "Model JSON")->required();
  roll->add_option("--out", roll_o->out, "Trajectory CSV to write")->required();
  roll->add_option("--start", roll_o->start, "Start, one value per column (default: the demo's)");
  roll->add_option("--goal", roll_o->goal, "Goal, one value per column (default: the demo's)");
  roll->add_option("--tau", roll_o->tau, "Duration tau [s] (default: the demo's)");
  roll->add_option("--dt", roll_o->dt, "Output step [s] (default: the demo's)");
  roll->add_option("--duration", roll_o->duration, "Time to roll out [s] (default: tau)");
  roll->callback([roll_o] { run_rollout(*roll_o); });

  auto gen_o = std::make_shared<GeneralizeOptions>();
  CLI::App* gen = dmp->add_subcommand("generalize", "Plan for a new goal from demonstrations");
  std::string ids;
  for (const std::string& id : generalize::method_ids()) ids += (ids.empty() ? "" : " | ") + id;
  gen->add_option("--method", gen_o->method, ids)->required();
  gen->add_option("--demo", gen_o->demos, "Demonstration CSV (repeat for several)")->required();
  gen->add_option("--goal", gen_o->goal, "New goal, one value per column")->required();
  gen->add_option("--start", gen_o->start, "New start (default: the first demo's)");
  gen->add_option("--out", gen_o->out, "Trajectory CSV to write")->required();
  gen->add_option("--kernels", gen_o->kernels, "Gaussian kernels per DoF")->capture_default_str();
  gen->add_option("--dt", gen_o->dt, "Output step [s] (default: the demo's)");
  gen->callback([gen_o] { run_generalize(*gen_o); });
}

}  // namespace furrow::cli
