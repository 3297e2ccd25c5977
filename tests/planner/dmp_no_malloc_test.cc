// A rollout step allocates nothing (built with EIGEN_RUNTIME_NO_MALLOC and assertions on:
// an allocation inside step() aborts this test).
#include <gtest/gtest.h>

#include <cmath>

#include "furrow/planner/dmp.h"

namespace furrow::dmp {
namespace {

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
