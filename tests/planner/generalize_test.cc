// Generalisation methods: identities at the demonstrations, Eq. (8), look-up, edge cases, and
// the registry (which demonstrations each method picks from a grid, labels, database sizes).
#include "furrow/planner/generalize.h"

#include <gtest/gtest.h>

#include <cmath>

namespace furrow::generalize {
namespace {

constexpr double kIdentityTol = 1e-12;  // lambda = 0 or 1 reproduces a demo up to rounding [m]

Trajectory reach(const Eigen::Vector2d& y0, const Eigen::Vector2d& g, double bump, double duration) {
  const double dt = 0.01;
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  Trajectory demo;
  demo.names = {"x", "z"};
  demo.t.resize(n);
  demo.values.resize(n, 2);
  for (int k = 0; k < n; ++k) {
    const double s = k * dt / duration;
    const double mj = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    demo.t(k) = k * dt;
    demo.values.row(k) = (y0 + (g - y0) * mj).transpose();
    demo.values(k, 1) -= bump * std::pow(std::sin(M_PI * s), 2);
  }
  return demo;
}

Example example(const Trajectory& demo, dmp::Formulation f) {
  dmp::DmpConfig config;
  config.formulation = f;
  Example e{Eigen::VectorXd(), dmp::fit(demo, config)};
  e.target = e.dmp.g;
  return e;
}

Query query_for(const Example& e, const Eigen::VectorXd& g) {
  return Query{g, e.dmp.y0, g, std::nullopt, std::nullopt};
}

TEST(Proposed2, AtEitherBoundaryTargetEqualsThatDemosReproduction) {
  const Eigen::Vector2d start(0.3, 0.9);
  const std::vector<Example> ex = {
      example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative),
      example(reach(start, {0.8, 0.4}, 0.15, 2.6), dmp::Formulation::kRelative)};
  const auto method = make_method("proposed-2");
  for (int i = 0; i < 2; ++i) {
    const Generalization plan = method->generalize(ex, query_for(ex[i], ex[i].target));
    EXPECT_FALSE(plan.extrapolated);
    EXPECT_NEAR(plan.dmp.tau, ex[i].dmp.tau, kIdentityTol);
    const Trajectory a = dmp::rollout(plan.dmp, 0.01), b = dmp::rollout(ex[i].dmp, 0.01);
    ASSERT_EQ(a.n_samples(), b.n_samples());
    EXPECT_LT((a.values - b.values).cwiseAbs().maxCoeff(), kIdentityTol) << "demo " << i;
  }
}

TEST(Proposed2, InterpolatesWeightsPerDofWithEq8AndTauWithProjection) {
  const Eigen::Vector2d start(0.3, 0.9);
  const std::vector<Example> ex = {
      example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative),
      example(reach(start, {0.8, 0.4}, 0.15, 3.0), dmp::Formulation::kRelative)};
  const Eigen::Vector2d g(0.56, 0.47);  // lambda_x = 0.2, lambda_z = 0.3
  const Generalization plan = make_method("proposed-2")->generalize(ex, query_for(ex[0], g));
  const Eigen::VectorXd w0x = ex[0].dmp.weights.row(0), w2x = ex[1].dmp.weights.row(0);
  const Eigen::VectorXd w0z = ex[0].dmp.weights.row(1), w2z = ex[1].dmp.weights.row(1);
  EXPECT_LT((plan.dmp.weights.row(0).transpose() - (w0x + 0.2 * (w2x - w0x))).norm(), 1e-9);
  EXPECT_LT((plan.dmp.weights.row(1).transpose() - (w0z + 0.3 * (w2z - w0z))).norm(), 1e-9);
  const double lambda = projection_weight(ex[0].target, ex[1].target, g);
  EXPECT_NEAR(plan.dmp.tau, 2.0 + lambda * 1.0, 1e-12);
}

TEST(Proposed2, EqualDemoGoalsOnADofUseTheProjectionWeightAndSaySo) {
  const Eigen::Vector2d start(0.3, 0.9);
  const std::vector<Example> ex = {
      example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative),
      example(reach(start, {0.8, 0.5}, 0.15, 2.0), dmp::Formulation::kRelative)};
  const Eigen::Vector2d g(0.65, 0.5);
  const Generalization plan = make_method("proposed-2")->generalize(ex, query_for(ex[0], g));
  EXPECT_TRUE(plan.warnings.empty());  // a documented fallback, not a warning
  ASSERT_EQ(plan.notes.size(), 1u);
  EXPECT_NE(plan.notes[0].find("DoF 'z'"), std::string::npos) << plan.notes[0];
  const Eigen::VectorXd w0 = ex[0].dmp.weights.row(1), w2 = ex[1].dmp.weights.row(1);
  EXPECT_LT((plan.dmp.weights.row(1).transpose() - (w0 + 0.5 * (w2 - w0))).norm(), 1e-9);
}

TEST(Proposed2, FlagsExtrapolationOutsideTheDemonstratedRange) {
  const Eigen::Vector2d start(0.3, 0.9);
  const std::vector<Example> ex = {
      example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative),
      example(reach(start, {0.8, 0.4}, 0.15, 2.0), dmp::Formulation::kRelative)};
  const auto method = make_method("proposed-2");
  EXPECT_FALSE(method->generalize(ex, query_for(ex[0], Eigen::Vector2d(0.6, 0.45))).extrapolated);
  const Generalization out = method->generalize(ex, query_for(ex[0], Eigen::Vector2d(0.9, 0.45)));
  EXPECT_TRUE(out.extrapolated);
}

TEST(ConventionalDb, PicksTheNearestTargetThenScales) {
  const Eigen::Vector2d start(0.3, 0.9);
  std::vector<Example> ex;
  for (double gx : {0.4, 0.6, 0.8}) {
    ex.push_back(example(reach(start, {gx, 0.5}, 0.1, 2.0), dmp::Formulation::kIjspeert));
  }
  const Generalization plan =
      make_method("conventional-db")->generalize(ex, query_for(ex[0], Eigen::Vector2d(0.66, 0.5)));
  EXPECT_EQ(plan.examples_used, std::vector<int>{1});
  EXPECT_EQ(plan.dmp.weights, ex[1].dmp.weights);
  EXPECT_DOUBLE_EQ(plan.dmp.g(0), 0.66);
}

TEST(SingleDemoMethods, RetargetStartAndGoalAndWarnWhenIjspeertMirrors) {
  const Eigen::Vector2d start(0.3, 0.9);
  const Example ij = example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kIjspeert);
  const Generalization plan =
      make_method("conventional-1")->generalize({ij}, query_for(ij, Eigen::Vector2d(0.1, 0.5)));
  EXPECT_TRUE(plan.extrapolated);
  bool mirrored = false;
  for (const std::string& w : plan.warnings) mirrored |= w.find("mirrors") != std::string::npos;
  EXPECT_TRUE(mirrored);
  const Trajectory traj = dmp::rollout(plan.dmp, 0.01, 3 * plan.dmp.tau);
  EXPECT_NEAR(traj.values(traj.n_samples() - 1, 0), 0.1, 1e-3);
}

TEST(Methods, RejectWrongDemoCountsAndFormulations) {
  const Eigen::Vector2d start(0.3, 0.9);
  const Example rel = example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative);
  const Query q = query_for(rel, rel.target);
  EXPECT_THROW(make_method("proposed-2")->generalize({rel}, q), Error);
  EXPECT_THROW(make_method("conventional-1")->generalize({rel}, q), Error);  // not ijspeert
  EXPECT_THROW(make_method("pastor2009-1")->generalize({}, q), Error);
  Query bad = q;
  bad.g = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_THROW(make_method("proposed-2")->generalize({rel, rel}, bad), Error);
  EXPECT_THROW(make_method("nearest"), Error);
}

/// Four relative examples on a 2 x 2 grid of targets (x, z), each with its own shape.
std::vector<Example> grid_examples() {
  const Eigen::Vector2d start(0.3, 0.9);
  std::vector<Example> ex;
  for (double gx : {0.5, 0.8}) {
    for (double gz : {0.4, 0.6}) {
      ex.push_back(example(reach(start, {gx, gz}, 0.1 * gx + 0.2 * gz, 1.5 + gx), dmp::Formulation::kRelative));
    }
  }
  return ex;
}

TEST(InterpN, AtEveryGridDemoEqualsThatDemosReproduction) {
  const std::vector<Example> ex = grid_examples();
  const auto method = make_method("interp-n");
  for (size_t i = 0; i < ex.size(); ++i) {
    const Generalization plan = method->generalize(ex, query_for(ex[i], ex[i].target));
    EXPECT_FALSE(plan.extrapolated);
    const Trajectory a = dmp::rollout(plan.dmp, 0.01), b = dmp::rollout(ex[i].dmp, 0.01);
    ASSERT_EQ(a.n_samples(), b.n_samples());
    EXPECT_LT((a.values - b.values).cwiseAbs().maxCoeff(), kIdentityTol) << "demo " << i;
  }
}

TEST(InterpN, BilinearWeightsAtTheCellCentreAreTheMean) {
  const std::vector<Example> ex = grid_examples();
  const Eigen::Vector2d centre(0.65, 0.5);
  const Generalization plan = make_method("interp-n")->generalize(ex, query_for(ex[0], centre));
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(ex[0].dmp.weights.rows(), ex[0].dmp.weights.cols());
  double tau = 0.0;
  for (const Example& e : ex) {
    mean += 0.25 * e.dmp.weights;
    tau += 0.25 * e.dmp.tau;
  }
  EXPECT_LT((plan.dmp.weights - mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(plan.dmp.tau, tau, 1e-12);
  EXPECT_EQ(plan.examples_used.size(), 4u);
  EXPECT_TRUE(make_method("interp-n")->generalize(ex, query_for(ex[0], Eigen::Vector2d(0.9, 0.5))).extrapolated);
}

TEST(InterpN, OnTwoDemosAlongALineMatchesProposed2) {
  const Eigen::Vector2d start(0.3, 0.9);
  const std::vector<Example> ex = {
      example(reach(start, {0.5, 0.5}, 0.05, 2.0), dmp::Formulation::kRelative),
      example(reach(start, {0.8, 0.5}, 0.15, 3.0), dmp::Formulation::kRelative)};
  const Query q = query_for(ex[0], Eigen::Vector2d(0.62, 0.5));
  const Generalization a = make_method("interp-n")->generalize(ex, q);
  const Generalization b = make_method("proposed-2")->generalize(ex, q);
  EXPECT_LT((a.dmp.weights - b.dmp.weights).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(a.dmp.tau, b.dmp.tau, 1e-12);
}

TEST(InterpN, RejectsTargetsThatAreNotAGrid) {
  std::vector<Example> ex = grid_examples();
  ex.pop_back();
  EXPECT_THROW(make_method("interp-n")->generalize(ex, query_for(ex[0], ex[0].target)), Error);
}

TEST(ProjectionWeight, ClosedForm) {
  const Eigen::Vector2d a(0, 0), b(2, 0);
  EXPECT_DOUBLE_EQ(projection_weight(a, b, Eigen::Vector2d(1, 5)), 0.5);
  EXPECT_DOUBLE_EQ(projection_weight(a, b, Eigen::Vector2d(3, -1)), 1.5);
  EXPECT_DOUBLE_EQ(projection_weight(a, a, Eigen::Vector2d(3, -1)), 0.0);
}

/// The paper's 5 x 5 grid, 5 cm apart (ids row-major), middle 12, boundary corners 0 and 24.
Grid paper_grid() {
  Grid grid;
  grid.rows = grid.columns = 5;
  for (int id = 0; id < 25; ++id) grid.targets.push_back(Eigen::Vector3d(0.05 * (id / 5), 0.05 * (id % 5), 0.0));
  grid.middle = 12;
  grid.boundary = {0, 24};
  return grid;
}

TEST(Registry, EachMethodPicksItsDemonstrationsFromTheGrid) {
  const Grid grid = paper_grid();
  EXPECT_EQ(method("conventional-1").demos(grid, 0), std::vector<int>{12});
  EXPECT_EQ(method("pastor2009-1").demos(grid, 0), std::vector<int>{12});
  EXPECT_EQ(method("proposed-2").demos(grid, 0), (std::vector<int>{0, 24}));
  EXPECT_EQ(method("interp-n").demos(grid, 4), (std::vector<int>{0, 4, 20, 24}));
  EXPECT_EQ(method("interp-n").demos(grid, 9), (std::vector<int>{0, 2, 4, 10, 12, 14, 20, 22, 24}));
  // farthest-point from the middle: the four corners (2 sqrt2 steps away, ties to the lowest id)
  EXPECT_EQ(method("conventional-db").demos(grid, 5), (std::vector<int>{12, 0, 4, 20, 24}));
  EXPECT_EQ(method("conventional-db").demos(grid, 25).size(), 25u);
  for (const std::string& id : method_ids()) {
    const Method& m = method(id);
    const int db = m.default_db_size();
    EXPECT_EQ(m.demos_recorded(grid, db), static_cast<int>(m.demos(grid, db).size())) << id;
    EXPECT_EQ(m.label(db), m.takes_db_size() ? id + "/" + std::to_string(db) : id);
    EXPECT_EQ(make_method(id)->id(), id);
  }
}

TEST(Registry, RejectsDatabaseSizesAMethodCannotUse) {
  EXPECT_THROW(method("conventional-1").check_db_size(3, 25), Error);
  EXPECT_NO_THROW(method("conventional-1").check_db_size(0, 25));
  EXPECT_THROW(method("conventional-db").check_db_size(0, 25), Error);
  EXPECT_THROW(method("conventional-db").check_db_size(26, 25), Error);
  EXPECT_NO_THROW(method("conventional-db").check_db_size(25, 25));
  EXPECT_THROW(method("interp-n").check_db_size(5, 25), Error);
  EXPECT_FALSE(is_method("replay"));  // the ceiling is not a generalisation method
  try {
    method("nearest");
    ADD_FAILURE() << "an unknown id was accepted";
  } catch (const Error& e) {
    for (const std::string& id : method_ids()) EXPECT_NE(std::string(e.what()).find(id), std::string::npos) << id;
  }
}

}  // namespace
}  // namespace furrow::generalize
