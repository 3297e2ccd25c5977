// A rollout step and a steady-state fit allocate nothing (built with EIGEN_RUNTIME_NO_MALLOC and
// assertions on: an Eigen allocation inside step() or fit() aborts this test; every other heap
// allocation goes through the counting operator new below).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "furrow/planner/dmp.h"

namespace {
std::atomic<long> g_news{0};  // calls of the global operator new since the program started
}  // namespace

void* operator new(std::size_t size) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace furrow::dmp {
namespace {

/// Demo of `n` samples at 1 kHz: `dofs` position DoFs, then qw..qz (a growing turn about z).
Trajectory pose_demo(int n, int dofs) {
  Trajectory demo;
  for (int d = 0; d < dofs; ++d) demo.names.push_back("d" + std::to_string(d));
  demo.names.insert(demo.names.end(), {"qw", "qx", "qy", "qz"});
  demo.t.resize(n);
  demo.values.resize(n, dofs + 4);
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    const double a = 0.5 * s * s;
    demo.t(k) = 0.001 * k;
    for (int d = 0; d < dofs; ++d) demo.values(k, d) = (1.0 + 0.1 * d) * s * s * (3.0 - 2.0 * s);
    demo.values.block<1, 4>(k, dofs) << std::cos(a), 0.0, 0.0, std::sin(a);
  }
  return demo;
}

TEST(DmpFit, SteadyStateFitIntoExistingParamsDoesNotAllocate) {
  // the largest case (50 DoF x 60 kernels) and a smaller one after it on the same
  // thread: the workspace only grows, so neither refit allocates
  const Trajectory large = pose_demo(1001, 50), small = pose_demo(300, 3);
  for (FitMethod m : {FitMethod::kLwr, FitMethod::kLeastSquares}) {
    for (Formulation f : {Formulation::kIjspeert, Formulation::kRelative, Formulation::kPastor2009}) {
      DmpConfig config;
      config.formulation = f;
      config.fit = m;
      config.n_basis = 60;
      DmpParams p_large, p_small;
      fit(large, config, p_large);  // warm: sizes the workspace and the params
      DmpConfig small_config = config;
      small_config.n_basis = 10;
      fit(small, small_config, p_small);
      const long before = g_news.load();
      Eigen::internal::set_is_malloc_allowed(false);
      fit(large, config, p_large);
      fit(small, small_config, p_small);
      Eigen::internal::set_is_malloc_allowed(true);
      EXPECT_EQ(g_news.load() - before, 0) << to_string(m) << " " << to_string(f);
      EXPECT_TRUE(p_large.weights.allFinite() && p_small.orientation_weights.allFinite());
    }
  }
}

TEST(DmpStep, DoesNotAllocate) {
  Trajectory demo;
  demo.names = {"x", "y", "qw", "qx", "qy", "qz"};
  const int n = 100;
  demo.t.resize(n);
  demo.values.resize(n, 6);
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    const double a = 0.5 * s * s;
    demo.t(k) = 0.01 * k;
    demo.values.row(k) << s, std::sin(3 * s), std::cos(a), std::sin(a), 0.0, 0.0;
  }
  for (Formulation f : {Formulation::kIjspeert, Formulation::kRelative, Formulation::kPastor2009}) {
    DmpConfig config;
    config.formulation = f;
    const DmpParams p = fit(demo, config);
    DmpState state(p, 0.004);  // sub-stepped orientation
    Eigen::internal::set_is_malloc_allowed(false);
    StepStatus status = StepStatus::kOk;
    for (int k = 0; k < 500 && status == StepStatus::kOk; ++k) status = step(p, state);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(status, StepStatus::kOk);
    EXPECT_TRUE(state.y.allFinite());
  }
}

}  // namespace
}  // namespace furrow::dmp
