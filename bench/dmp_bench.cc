// DMP fit and rollout speed: 3 DoF x 10 kernels and 6 DoF x 50 kernels over a 1 s trajectory at
// 1 kHz (the movement_primitives JOSS benchmark set-up, where dmpbbo's C++ rollout of 3 x 10
// takes 2.7 ms), and a 50 DoF x 60 kernels fit (issue 17).
// BM_Fit's third argument is the fit method (0 lwr, 1 ls); its counter max_abs_error is the
// reproduction error max |rollout - demo| over samples and DoFs (dmpbbo: 4.6e-5 at 6 x 50 and
// 4.6e-3 at 3 x 10). Compare lwr and ls with
//   furrow_bench --benchmark_filter=BM_Fit --benchmark_repetitions=10
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// (one command line).
#include <benchmark/benchmark.h>

#include <cmath>

#include "furrow/planner/dmp.h"

namespace {

using furrow::Trajectory;
namespace dmp = furrow::dmp;

/// Minimum-jerk trajectory of n_dofs from 0 to 1 + 0.1 d in 1 s at 1 kHz (as tests/planner/dmp_fit_test.cc).
Trajectory min_jerk_demo(int n_dofs) {
  const int n = 1001;
  Trajectory demo;
  demo.t.resize(n);
  demo.values.resize(n, n_dofs);
  for (int d = 0; d < n_dofs; ++d) demo.names.push_back("d" + std::to_string(d));
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    demo.t(k) = 0.001 * k;
    for (int d = 0; d < n_dofs; ++d) {
      demo.values(k, d) = (1.0 + 0.1 * d) * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    }
  }
  return demo;
}

dmp::FitMethod method_of(int64_t arg) { return arg == 0 ? dmp::FitMethod::kLwr : dmp::FitMethod::kLeastSquares; }

/// Reproduction error max |rollout - demo| over samples and DoFs [DoF units].
double max_abs_error(const Trajectory& demo, const dmp::DmpParams& p) {
  return (dmp::rollout(p, demo.dt()).values - demo.values).cwiseAbs().maxCoeff();
}

void BM_Fit(benchmark::State& state) {
  const Trajectory demo = min_jerk_demo(static_cast<int>(state.range(0)));
  dmp::DmpConfig config;
  config.n_basis = static_cast<int>(state.range(1));
  config.fit = method_of(state.range(2));
  for (auto _ : state) benchmark::DoNotOptimize(dmp::fit(demo, config));
  state.counters["max_abs_error"] = max_abs_error(demo, dmp::fit(demo, config));
  state.SetLabel(std::to_string(state.range(0)) + " DoF x " + std::to_string(state.range(1)) +
                 " kernels, 1001 samples, " + dmp::to_string(config.fit));
}

/// The allocation-free refit into an existing DmpParams.
void BM_FitInto(benchmark::State& state) {
  const Trajectory demo = min_jerk_demo(static_cast<int>(state.range(0)));
  dmp::DmpConfig config;
  config.n_basis = static_cast<int>(state.range(1));
  config.fit = method_of(state.range(2));
  dmp::DmpParams p;
  for (auto _ : state) {
    dmp::fit(demo, config, p);
    benchmark::DoNotOptimize(p.weights.data());
  }
  state.SetLabel(std::to_string(state.range(0)) + " DoF x " + std::to_string(state.range(1)) +
                 " kernels, 1001 samples, " + dmp::to_string(config.fit));
}

/// The integration alone: 1000 allocation-free steps into a preallocated (1001 x n) buffer.
void BM_RolloutSteps(benchmark::State& state) {
  dmp::DmpConfig config;
  config.n_basis = static_cast<int>(state.range(1));
  const dmp::DmpParams p = dmp::fit(min_jerk_demo(static_cast<int>(state.range(0))), config);
  dmp::DmpState s(p, 0.001);
  Eigen::MatrixXd out(1001, p.n_dofs());
  for (auto _ : state) {
    s.reset(p);
    out.row(0) = s.y.transpose();
    for (int k = 1; k <= 1000; ++k) {
      dmp::step(p, s);
      out.row(k) = s.y.transpose();
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(std::to_string(state.range(0)) + " DoF x " + std::to_string(state.range(1)) +
                 " kernels, 1000 steps");
}

/// dmp::rollout(): state construction (matrix exponential), validation, output allocation.
void BM_Rollout(benchmark::State& state) {
  dmp::DmpConfig config;
  config.n_basis = static_cast<int>(state.range(1));
  const dmp::DmpParams p = dmp::fit(min_jerk_demo(static_cast<int>(state.range(0))), config);
  for (auto _ : state) benchmark::DoNotOptimize(dmp::rollout(p, 0.001));
}

}  // namespace

BENCHMARK(BM_Fit)
    ->ArgsProduct({{3}, {10}, {0, 1}})
    ->ArgsProduct({{6}, {50}, {0, 1}})
    ->ArgsProduct({{50}, {60}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitInto)->ArgsProduct({{50}, {60}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RolloutSteps)->Args({3, 10})->Args({6, 50})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout)->Args({3, 10})->Args({6, 50})->Unit(benchmark::kMicrosecond);
