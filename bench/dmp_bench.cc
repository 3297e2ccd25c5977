// DMP fit and rollout speed: 3 DoF x 10 kernels and 6 DoF x 50 kernels over a 1 s trajectory at
// 1 kHz (the movement_primitives JOSS benchmark set-up, where dmpbbo's C++ rollout of 3 x 10
// takes 2.7 ms).
#include <benchmark/benchmark.h>

#include <cmath>

#include "furrow/planner/dmp.h"

namespace {

using furrow::Trajectory;
namespace dmp = furrow::dmp;

/// Minimum-jerk trajectory of n_dofs from 0 to 1 in 1 s at 1 kHz.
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

void BM_Fit(benchmark::State& state) {
  const Trajectory demo = min_jerk_demo(static_cast<int>(state.range(0)));
  dmp::DmpConfig config;
  config.n_basis = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(dmp::fit(demo, config));
  state.SetLabel(std::to_string(state.range(0)) + " DoF x " + std::to_string(state.range(1)) +
                 " kernels, 1001 samples");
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

BENCHMARK(BM_Fit)->Args({3, 10})->Args({6, 50})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RolloutSteps)->Args({3, 10})->Args({6, 50})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout)->Args({3, 10})->Args({6, 50})->Unit(benchmark::kMicrosecond);
