// DMP core: closed forms, identities and the known failure modes of the classic scaling.
#include "furrow/planner/dmp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "furrow/planner/metrics.h"
#include "furrow/planner/quaternion.h"

namespace furrow::dmp {
namespace {

constexpr double kClosedFormTol = 1e-12;   // exact discretisation vs closed form [m]
constexpr double kReproductionNpe = 1e-3;  // issue: 50 kernels reproduce a smooth demo
constexpr double kGoalFraction = 1e-3;     // |y(3 tau) - g| / |g - y0|
constexpr double kLinearityTol = 1e-9;     // relative formulation is linear in (w, y0, g) [m]
constexpr double kAffineTol = 1e-9;        // Ijspeert rollouts are affine in (y0, g) [m]
constexpr double kUnitNormTol = 1e-12;
constexpr double kGoalAngleTol = 1e-3;     // [rad]

const Formulation kAll[] = {Formulation::kIjspeert, Formulation::kRelative,
                            Formulation::kPastor2009};

double min_jerk(double s) { return 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5); }

/// Smooth demo: minimum-jerk reach from y0 to g per DoF plus a bump of height `bump` (a
/// non-monotonic "out and back" added to every DoF), sampled at dt over `duration`.
Trajectory smooth_demo(const Eigen::VectorXd& y0, const Eigen::VectorXd& g, double bump,
                       double duration = 2.0, double dt = 0.01) {
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  Trajectory demo;
  for (int d = 0; d < y0.size(); ++d) demo.names.push_back("d" + std::to_string(d));
  demo.t.resize(n);
  demo.values.resize(n, y0.size());
  for (int k = 0; k < n; ++k) {
    const double s = k * dt / duration;
    demo.t(k) = k * dt;
    for (int d = 0; d < y0.size(); ++d) {
      demo.values(k, d) = y0(d) + (g(d) - y0(d)) * min_jerk(s) + bump * std::pow(std::sin(M_PI * s), 2);
    }
  }
  return demo;
}

Trajectory demo_1d(double y0, double g, double bump) {
  return smooth_demo(Eigen::VectorXd::Constant(1, y0), Eigen::VectorXd::Constant(1, g), bump);
}

DmpParams fit_with(const Trajectory& demo, Formulation f, int n_basis = 50) {
  DmpConfig config;
  config.formulation = f;
  config.n_basis = n_basis;
  return fit(demo, config);
}

DmpParams retargeted(DmpParams p, double y0, double g) {
  p.y0(0) = y0;
  p.g(0) = g;
  return p;
}

// Trajectory::rows: the samples first..last, exactly, with the time shifted to start at 0.
TEST(Trajectory, RowsAreTheSamplesAsTheyAreWithTimeFromZero) {
  const Trajectory demo = smooth_demo(Eigen::Vector2d(0.1, -0.2), Eigen::Vector2d(0.4, 0.3), 0.05, 1.0, 0.01);
  const Trajectory part = demo.rows(20, 60);
  ASSERT_EQ(part.n_samples(), 41);
  EXPECT_EQ(part.names, demo.names);
  EXPECT_EQ(part.values, demo.values.middleRows(20, 41));
  EXPECT_EQ(part.t(0), 0.0);
  for (int k = 0; k < part.n_samples(); ++k) EXPECT_EQ(part.t(k), demo.t(20 + k) - demo.t(20)) << k;
  EXPECT_EQ(demo.rows(0, demo.n_samples() - 1).values, demo.values);
}

TEST(Basis, CentresEquallySpacedInTimeAndHalfHeightCrossing) {
  const double alpha_x = alpha_x_for(0.01);
  const Basis b = Basis::equally_spaced_in_time(10, alpha_x);
  EXPECT_NEAR(b.centers(0), 1.0, 1e-15);
  EXPECT_NEAR(b.centers(9), 0.01, 1e-15);
  for (int i = 0; i + 1 < 10; ++i) {
    const double mid = 0.5 * (b.centers(i) + b.centers(i + 1));
    EXPECT_NEAR(b.value(i, mid), 0.5, 1e-12) << "kernel " << i;
  }
}

TEST(Dmp, ZeroForcingEqualsCriticallyDampedClosedForm) {
  for (Formulation f : {Formulation::kIjspeert, Formulation::kRelative}) {
    DmpParams p = fit_with(demo_1d(0.2, 0.7, 0.0), f);
    p.weights.setZero();
    p.tau = 1.5;
    const Trajectory traj = rollout(p, 0.001, 3.0 * p.tau);
    const double omega = p.alpha_y / (2.0 * p.tau);  // beta = alpha / 4: double pole at -omega
    for (int k = 0; k < traj.n_samples(); ++k) {
      const double t = traj.t(k);
      const double expected = 0.7 + (0.2 - 0.7) * (1.0 + omega * t) * std::exp(-omega * t);
      ASSERT_NEAR(traj.values(k, 0), expected, kClosedFormTol) << to_string(f) << " t=" << t;
    }
  }
}

TEST(Dmp, SmoothDemoReproducesWithFiftyKernels) {
  const Eigen::Vector3d y0(0.4, -0.2, 0.9), g(0.7, -0.5, 0.5);
  const Trajectory demo = smooth_demo(y0, g, 0.1);
  for (Formulation f : kAll) {
    const DmpParams p = fit_with(demo, f);
    const Trajectory rep = rollout(p, demo.dt(), demo.duration());
    ASSERT_EQ(rep.n_samples(), demo.n_samples());
    EXPECT_LT(metrics::npe(rep.values, demo.values), kReproductionNpe) << to_string(f);
  }
}

TEST(Dmp, GoalReachedAtThreeTau) {
  const Trajectory demo = demo_1d(0.1, 0.4, 0.05);
  for (Formulation f : kAll) {
    for (double g : {0.4, 0.9, -0.3}) {
      const DmpParams p = retargeted(fit_with(demo, f), 0.1, g);
      const Trajectory traj = rollout(p, 0.001, 3.0 * p.tau);
      EXPECT_LT(std::abs(traj.values(traj.n_samples() - 1, 0) - g), kGoalFraction * std::abs(g - 0.1))
          << to_string(f) << " g=" << g;
    }
  }
}

TEST(Dmp, IjspeertRolloutIsPerDofAffineMapOfReproduction) {
  const Eigen::Vector3d y0(0.4, -0.2, 0.9), g(0.7, -0.5, 0.5);
  const DmpParams p = fit_with(smooth_demo(y0, g, 0.1), Formulation::kIjspeert);
  const Trajectory rep = rollout(p, 0.005);
  DmpParams q = p;
  q.y0 = Eigen::Vector3d(0.1, 0.3, 1.0);
  q.g = Eigen::Vector3d(0.9, -0.6, 0.2);
  const Trajectory moved = rollout(q, 0.005);
  for (int d = 0; d < 3; ++d) {
    const double scale = (q.g(d) - q.y0(d)) / (p.g(d) - p.y0(d));
    for (int k = 0; k < rep.n_samples(); ++k) {
      const double mapped = q.y0(d) + scale * (rep.values(k, d) - p.y0(d));
      ASSERT_NEAR(moved.values(k, d), mapped, kAffineTol) << "dof " << d << " k " << k;
    }
  }
}

TEST(Dmp, RelativeRolloutIsLinearInWeightsStartAndGoal) {
  const DmpParams a = fit_with(demo_1d(0.2, 0.5, 0.1), Formulation::kRelative);
  const DmpParams b = fit_with(demo_1d(0.3, 0.9, -0.05), Formulation::kRelative);
  for (double lambda : {0.25, 0.5, 1.7}) {
    DmpParams mix = a;
    mix.weights = (1 - lambda) * a.weights + lambda * b.weights;
    mix.y0 = (1 - lambda) * a.y0 + lambda * b.y0;
    mix.g = (1 - lambda) * a.g + lambda * b.g;
    const Trajectory ra = rollout(a, 0.01), rb = rollout(b, 0.01), rm = rollout(mix, 0.01);
    for (int k = 0; k < rm.n_samples(); ++k) {
      ASSERT_NEAR(rm.values(k, 0), (1 - lambda) * ra.values(k, 0) + lambda * rb.values(k, 0),
                  kLinearityTol)
          << "lambda " << lambda << " k " << k;
    }
  }
}

/// Orientation demo: a rotation about a tilted axis with a smooth out-and-back wobble.
Trajectory orientation_demo() {
  const int n = 201;
  const double dt = 0.01;
  Trajectory demo;
  demo.names = {"x", "qw", "qx", "qy", "qz"};
  demo.t.resize(n);
  demo.values.resize(n, 5);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (int k = 0; k < n; ++k) {
    const double s = k * dt / 2.0;
    const Eigen::Vector3d r = axis * (1.2 * min_jerk(s)) +
                              Eigen::Vector3d(0.2, 0, 0) * std::pow(std::sin(M_PI * s), 2);
    const Eigen::Quaterniond q = quat::exp(0.5 * r);
    demo.t(k) = k * dt;
    demo.values.row(k) << 0.1 * min_jerk(s), q.w(), q.x(), q.y(), q.z();
  }
  return demo;
}

TEST(OrientationDmp, StaysUnitNormReproducesAndReachesGoal) {
  const Trajectory demo = orientation_demo();
  for (Formulation f : kAll) {
    DmpParams p = fit_with(demo, f);
    ASSERT_TRUE(p.has_orientation());
    ASSERT_EQ(p.orientation_column, 1);
    // reproduction
    const Trajectory rep = rollout(p, demo.dt(), demo.duration());
    double worst = 0.0;
    for (int k = 0; k < rep.n_samples(); ++k) {
      const Eigen::Quaterniond qr(rep.values(k, 1), rep.values(k, 2), rep.values(k, 3), rep.values(k, 4));
      const Eigen::Quaterniond qd(demo.values(k, 1), demo.values(k, 2), demo.values(k, 3), demo.values(k, 4));
      ASSERT_NEAR(qr.norm(), 1.0, kUnitNormTol);
      worst = std::max(worst, quat::angle_between(qr, qd));
    }
    EXPECT_LT(worst, 0.02) << to_string(f);  // [rad] within ~1 degree along the whole demo
    // a new goal orientation, reached at 3 tau
    p.qg = quat::exp(Eigen::Vector3d(-0.4, 0.2, 0.5)) * p.qg;
    const Trajectory moved = rollout(p, 0.002, 3.0 * p.tau);
    const auto last = moved.values.row(moved.n_samples() - 1);
    const Eigen::Quaterniond q_end(last(1), last(2), last(3), last(4));
    EXPECT_NEAR(q_end.norm(), 1.0, kUnitNormTol);
    EXPECT_LT(quat::angle_between(q_end, p.qg), kGoalAngleTol) << to_string(f);
  }
}

TEST(DmpBytes, EqualForACopyAndDifferentAfterAChangeToAnyField) {
  const DmpParams p = fit_with(orientation_demo(), Formulation::kIjspeert);
  ASSERT_TRUE(p.has_orientation());
  EXPECT_EQ(to_bytes(p), to_bytes(DmpParams(p)));
  EXPECT_EQ(to_bytes(p), to_bytes(fit_with(orientation_demo(), Formulation::kIjspeert))) << "a refit";
  const std::vector<std::pair<const char*, void (*)(DmpParams&)>> changes = {
      {"formulation", [](DmpParams& q) { q.formulation = Formulation::kRelative; }},
      {"alpha_y", [](DmpParams& q) { q.alpha_y *= 2.0; }},
      {"beta_y", [](DmpParams& q) { q.beta_y *= 2.0; }},
      {"alpha_x", [](DmpParams& q) { q.alpha_x *= 2.0; }},
      {"tau", [](DmpParams& q) { q.tau *= 2.0; }},
      {"dt", [](DmpParams& q) { q.dt *= 2.0; }},
      {"basis centre", [](DmpParams& q) { q.basis.centers(3) += 1e-3; }},
      {"basis width", [](DmpParams& q) { q.basis.widths(3) += 1e-3; }},
      {"DoF name", [](DmpParams& q) { q.dof_names[0] += "'"; }},
      {"y0", [](DmpParams& q) { q.y0(0) += 1e-3; }},
      {"g", [](DmpParams& q) { q.g(0) += 1e-3; }},
      {"weight", [](DmpParams& q) { q.weights(0, 7) += 1e-3; }},
      {"orientation column", [](DmpParams& q) { q.orientation_column = 0; }},
      {"q0", [](DmpParams& q) { q.q0 = quat::exp(Eigen::Vector3d(1e-3, 0, 0)) * q.q0; }},
      {"qg", [](DmpParams& q) { q.qg = quat::exp(Eigen::Vector3d(1e-3, 0, 0)) * q.qg; }},
      {"orientation weight", [](DmpParams& q) { q.orientation_weights(1, 7) += 1e-3; }},
      {"orientation e0", [](DmpParams& q) { q.orientation_e0(2) += 1e-3; }},
  };
  for (const auto& [field, change] : changes) {
    DmpParams q = p;
    change(q);
    EXPECT_NE(to_bytes(p), to_bytes(q)) << field;
  }
}

TEST(OrientationDmp, ReproducesARotationOfMoreThanHalfATurn) {
  // 1.3 pi about a tilted axis: the short way round to the goal is the other direction
  const int n = 301;
  Trajectory demo;
  demo.names = {"qw", "qx", "qy", "qz"};
  demo.t.resize(n);
  demo.values.resize(n, 4);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 0.9, -0.3).normalized();
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond q = quat::exp(0.5 * 1.3 * M_PI * min_jerk(k / (n - 1.0)) * axis);
    demo.t(k) = 0.01 * k;
    demo.values.row(k) << q.w(), q.x(), q.y(), q.z();
  }
  const DmpParams p = fit_with(demo, Formulation::kRelative);
  EXPECT_NEAR(p.orientation_e0.norm(), 1.3 * M_PI, 1e-6) << "the demo's own branch, past pi";
  const Trajectory rep = rollout(p, demo.dt(), demo.duration());
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond a(rep.values(k, 0), rep.values(k, 1), rep.values(k, 2), rep.values(k, 3));
    const Eigen::Quaterniond b(demo.values(k, 0), demo.values(k, 1), demo.values(k, 2), demo.values(k, 3));
    worst = std::max(worst, quat::angle_between(a, b));
  }
  EXPECT_LT(worst, 0.02);  // [rad]: not the short way round (which is off by up to 0.7 pi)
}

// Known failure modes of the classic (g - y0) scaling (dmp-landscape.md, paper Sec. III.C):
// each shows the effect under kIjspeert and its absence under kPastor2009 and kRelative.

double overshoot(const Trajectory& t, double g) { return t.values.col(0).maxCoeff() - std::max(g, t.values(0, 0)); }

TEST(ClassicScalingFailure, AmplificationWhenTheGoalMovesAway) {
  // demo 0 -> 0.1 that first goes up by 0.1 past its goal; the new goal is 5x farther
  const Trajectory demo = demo_1d(0.0, 0.1, 0.1);
  const double demo_overshoot = overshoot(demo, 0.1);
  for (Formulation f : kAll) {
    const Trajectory far = rollout(retargeted(fit_with(demo, f), 0.0, 0.5), 0.01);
    const double ratio = overshoot(far, 0.5) / demo_overshoot;
    if (f == Formulation::kIjspeert) {
      EXPECT_GT(ratio, 4.0) << "the bump scales with (g - y0): 5x";
    } else {
      EXPECT_LT(ratio, 1.5) << to_string(f) << " keeps the demonstrated bump";
    }
  }
}

TEST(ClassicScalingFailure, MirroringWhenTheSignOfGMinusY0Flips) {
  // demo 0 -> 0.05 with a 0.1 upward bump; the new goal is -0.05. Mirrored: nothing above the
  // start, a bump below the new goal. Not mirrored: an upward excursion of at least a tenth of the
  // bump (numerical noise is < 1e-6), and no undershoot past the new goal.
  const double bump = 0.1;
  const Trajectory demo = demo_1d(0.0, 0.05, bump);
  for (Formulation f : kAll) {
    const Trajectory flipped = rollout(retargeted(fit_with(demo, f), 0.0, -0.05), 0.01);
    const double highest = flipped.values.col(0).maxCoeff();
    const double lowest = flipped.values.col(0).minCoeff();
    if (f == Formulation::kIjspeert) {
      EXPECT_LT(highest, 1e-3) << "the upward bump disappears above the start";
      EXPECT_LT(lowest, -0.1) << "and reappears mirrored, far below the new goal";
    } else {
      EXPECT_GT(highest, 0.1 * bump) << to_string(f) << " keeps the bump upward";
      EXPECT_GT(lowest, -0.05 - 0.005) << to_string(f) << " does not undershoot the new goal";
    }
  }
}

TEST(ClassicScalingFailure, GoalCloseToStartBlowsUp) {
  // a scoop that returns almost to its start (g - y0 = 1 mm) with a 0.2 m excursion
  const Trajectory demo = demo_1d(0.0, 0.001, -0.2);
  for (Formulation f : kAll) {
    const Trajectory moved = rollout(retargeted(fit_with(demo, f), 0.0, 0.1), 0.01);
    const double excursion = -moved.values.col(0).minCoeff();
    if (f == Formulation::kIjspeert) {
      EXPECT_GT(excursion, 5.0) << "x(g - y0) scaling multiplies the scoop by 100";
    } else {
      EXPECT_LT(excursion, 0.3) << to_string(f) << " keeps the scoop's depth";
    }
  }
}

TEST(Dmp, IjspeertRefusesADofWhoseStartEqualsItsGoal) {
  const Trajectory demo = demo_1d(0.3, 0.3, 0.1);
  try {
    fit_with(demo, Formulation::kIjspeert);
    FAIL() << "expected DegenerateDofError";
  } catch (const DegenerateDofError& e) {
    EXPECT_EQ(e.dof(), "d0");
    EXPECT_NE(std::string(e.what()).find("start equals goal"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(fit_with(demo, Formulation::kRelative));
  EXPECT_NO_THROW(fit_with(demo, Formulation::kPastor2009));
}

TEST(Dmp, RejectsTooFewSamplesAndNonFiniteValues) {
  Trajectory demo = demo_1d(0.0, 1.0, 0.0);
  Trajectory short_demo = demo;
  short_demo.t.conservativeResize(9);
  short_demo.values.conservativeResize(9, 1);
  EXPECT_THROW(fit_with(short_demo, Formulation::kRelative), Error);
  demo.values(5, 0) = std::nan("");
  EXPECT_THROW(fit_with(demo, Formulation::kRelative), Error);
}

TEST(Dmp, ParseFormulationRejectsUnknownNames) {
  EXPECT_EQ(parse_formulation("pastor2009"), Formulation::kPastor2009);
  try {
    parse_formulation("hoffmann");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'hoffmann'"), std::string::npos);
  }
}

}  // namespace
}  // namespace furrow::dmp
