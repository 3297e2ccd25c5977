// promp and contextual-dmp: closed-form properties of Gaussian conditioning and GP regression of
// the DMP parameters on the target, on fitted and on synthetic (affine) databases.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "furrow/planner/generalize.h"
#include "furrow/planner/quaternion.h"

namespace furrow::generalize {
namespace {

/// Rounding of a weighted sum of 9 examples, relative to the parameters' magnitude [-].
constexpr double kRoundingTol = 1e-12;
/// promp.cc's sigma_t, the demonstrator's target repeatability [m].
constexpr double kTargetNoise = 0.003;
/// contextual_dmp.cc's nugget, relative to the GP's unit signal variance [-].
constexpr double kNugget = 1e-6;
/// Spacing of the test grid [m]: also contextual-dmp's length scale there (median NN distance).
constexpr double kSpacing = 0.1;
constexpr double kPlaneY = 0.2;  // the targets' constant coordinate: a coplanar grid [m]

double min_jerk(double s) { return 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5); }

/// A reach in (x, z) to g with a downward bump; with orientation, also a turn that depends on g.
Trajectory reach(const Eigen::Vector2d& g, bool orientation) {
  const Eigen::Vector2d y0(0.3, 0.9);
  const double bump = 0.1 * g(0) + 0.3 * g(1) * g(1), duration = 1.5 + g(0) * g(1);
  const double dt = 0.01;
  const int n = static_cast<int>(std::lround(duration / dt)) + 1;
  Trajectory demo;
  demo.names = {"x", "z"};
  if (orientation) demo.names.insert(demo.names.end(), {"qw", "qx", "qy", "qz"});
  demo.t.resize(n);
  demo.values.resize(n, demo.n_columns());
  const Eigen::Vector3d r_start(0.1 * g(1), 0.0, 0.05);
  const Eigen::Vector3d r_goal(0.4 * g(0), -0.6 * g(1) * g(0), 0.9 - g(1));
  for (int k = 0; k < n; ++k) {
    const double s = k * dt / duration;
    demo.t(k) = k * dt;
    demo.values(k, 0) = y0(0) + (g(0) - y0(0)) * min_jerk(s);
    demo.values(k, 1) =
        y0(1) + (g(1) - y0(1)) * min_jerk(s) - bump * std::pow(std::sin(M_PI * s), 2);
    if (orientation) {
      const Eigen::Vector3d r = r_start + (r_goal - r_start) * min_jerk(s) +
                                Eigen::Vector3d(0.0, 0.2, 0.0) * std::pow(std::sin(M_PI * s), 2);
      const Eigen::Quaterniond q = quat::exp(0.5 * r);
      demo.values.row(k).tail(4) << q.w(), q.x(), q.y(), q.z();
    }
  }
  return demo;
}

/// 3 x 3 fitted relative examples; targets (x, kPlaneY, z), coplanar, spacing kSpacing.
std::vector<Example> database(bool orientation) {
  dmp::DmpConfig config;
  config.formulation = dmp::Formulation::kRelative;
  std::vector<Example> ex;
  for (double gx : {0.5, 0.6, 0.7}) {
    for (double gz : {0.4, 0.5, 0.6}) {
      ex.push_back(
          {Eigen::Vector3d(gx, kPlaneY, gz), dmp::fit(reach({gx, gz}, orientation), config)});
    }
  }
  return ex;
}

/// theta: what the methods combine, stacked (weights row-major, tau, orientation weights, e0,
/// rotation vectors of q0 and qg from `ref`'s).
Eigen::VectorXd theta(const dmp::DmpParams& p, const dmp::DmpParams& ref) {
  std::vector<double> v;
  for (Eigen::Index r = 0; r < p.weights.rows(); ++r) {
    for (Eigen::Index c = 0; c < p.weights.cols(); ++c) v.push_back(p.weights(r, c));
  }
  v.push_back(p.tau);
  if (p.has_orientation()) {
    for (Eigen::Index r = 0; r < 3; ++r) {
      for (Eigen::Index c = 0; c < p.orientation_weights.cols(); ++c)
        v.push_back(p.orientation_weights(r, c));
    }
    for (const Eigen::Vector3d& x : {p.orientation_e0, quat::rotation_between(ref.q0, p.q0),
                                     quat::rotation_between(ref.qg, p.qg)}) {
      v.insert(v.end(), x.data(), x.data() + 3);
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Examples' theta by column.
Eigen::MatrixXd thetas(const std::vector<Example>& ex) {
  Eigen::MatrixXd m(theta(ex[0].dmp, ex[0].dmp).size(), static_cast<Eigen::Index>(ex.size()));
  for (size_t i = 0; i < ex.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) = theta(ex[i].dmp, ex[0].dmp);
  return m;
}

Query query_at(const std::vector<Example>& ex, const Eigen::VectorXd& target) {
  return Query{target, ex[0].dmp.y0, Eigen::Vector2d(target(0), target(2)), std::nullopt,
               std::nullopt};
}

Eigen::VectorXd mean_target(const std::vector<Example>& ex) {
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(ex[0].target.size());
  for (const Example& e : ex) mu += e.target / static_cast<double>(ex.size());
  return mu;
}

/// Synthetic database whose theta is an affine function of the target: weights = B + Ax tx + Az tz,
/// tau, orientation weights and e0 likewise; q0 and qg kept from one demo (constant).
std::vector<Example> affine_database() {
  std::vector<Example> ex = database(true);
  const dmp::DmpParams base = ex[4].dmp;
  const Eigen::Index k = base.weights.cols();
  const Eigen::MatrixXd ax = Eigen::MatrixXd::NullaryExpr(
      2, k, [](Eigen::Index r, Eigen::Index c) { return 50.0 * std::sin(1.0 + r + 0.3 * c); });
  const Eigen::MatrixXd az = Eigen::MatrixXd::NullaryExpr(
      2, k, [](Eigen::Index r, Eigen::Index c) { return 80.0 * std::cos(2.0 * r + 0.7 * c); });
  const Eigen::MatrixXd ox = Eigen::MatrixXd::NullaryExpr(
      3, k, [](Eigen::Index r, Eigen::Index c) { return 5.0 * std::sin(r - 0.2 * c); });
  for (Example& e : ex) {
    const double tx = e.target(0), tz = e.target(2);
    e.dmp = base;
    e.dmp.weights = base.weights + ax * tx + az * tz;
    e.dmp.tau = 1.0 + 2.0 * tx - 0.5 * tz;
    e.dmp.orientation_weights = base.orientation_weights + ox * (tx - tz);
    e.dmp.orientation_e0 = base.orientation_e0 + Eigen::Vector3d(0.3, -0.2, 0.1) * tx;
  }
  return ex;
}

/// The magnitude of the examples' parameters, which rounding errors scale with.
double scale(const Eigen::MatrixXd& th) { return 1.0 + th.cwiseAbs().maxCoeff(); }

// --- both -----------------------------------------------------------------------------------

TEST(NewMethods, AreRegisteredWithADatabaseOf2ToNTargets) {
  const std::vector<std::string> ids = method_ids();
  Grid grid{5, 5, {}, 12, {{0, 24}}};
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) grid.targets.push_back(Eigen::Vector3d(0.1 * c, kPlaneY, 0.1 * r));
  }
  for (const std::string id : {"promp", "contextual-dmp"}) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
    const auto m = make_method(id);
    EXPECT_EQ(m->id(), id);
    EXPECT_EQ(m->formulation(), dmp::Formulation::kRelative);
    EXPECT_TRUE(m->takes_db_size());
    EXPECT_EQ(m->default_db_size(), 9);
    EXPECT_EQ(m->label(9), id + "/9");
    EXPECT_THROW(m->check_db_size(1, 25), Error) << id;
    EXPECT_THROW(m->check_db_size(26, 25), Error) << id;
    EXPECT_NO_THROW(m->check_db_size(2, 25));
    EXPECT_NO_THROW(m->check_db_size(25, 25));
    EXPECT_EQ(m->demos(grid, 9), farthest_point_targets(grid, 9)) << id;
    const std::vector<Example> ex = database(false);
    EXPECT_THROW(m->generalize({ex[0]}, query_at(ex, ex[0].target)), Error) << id;
  }
}

TEST(NewMethods, BlendSumsToOneAndGeneralizeIsThatBlendOfTheExamples) {
  for (bool orientation : {false, true}) {
    const std::vector<Example> ex = database(orientation);
    const Eigen::MatrixXd th = thetas(ex);
    for (const std::string id : {"promp", "contextual-dmp"}) {
      const auto m = make_method(id);
      for (const Eigen::Vector3d& t :
           {Eigen::Vector3d(0.63, kPlaneY, 0.47), Eigen::Vector3d(0.74, 0.25, 0.38)}) {
        const std::vector<std::pair<int, double>> w = m->blend(ex, t);
        ASSERT_EQ(w.size(), ex.size());
        double sum = 0.0;
        Eigen::VectorXd expected = Eigen::VectorXd::Zero(th.rows());
        for (size_t i = 0; i < w.size(); ++i) {
          EXPECT_EQ(w[i].first, static_cast<int>(i));
          sum += w[i].second;
          expected += w[i].second * th.col(w[i].first);
        }
        EXPECT_NEAR(sum, 1.0, kRoundingTol) << id;
        const Generalization plan = m->generalize(ex, query_at(ex, t));
        EXPECT_EQ(plan.examples_used.size(), ex.size());
        EXPECT_EQ(plan.extrapolated, t(0) > 0.7) << id;
        EXPECT_LT((theta(plan.dmp, ex[0].dmp) - expected).cwiseAbs().maxCoeff(),
                  kRoundingTol * scale(th))
            << id << " orientation " << orientation;
        EXPECT_EQ(plan.dmp.g, Eigen::Vector2d(t(0), t(2)));
      }
    }
  }
}

// --- promp ----------------------------------------------------------------------------------

TEST(ProMp, AtTheMeanTargetReturnsTheExamplesMeanParameters) {
  for (bool orientation : {false, true}) {
    const std::vector<Example> ex = database(orientation);
    const Eigen::MatrixXd th = thetas(ex);
    const Generalization plan = make_method("promp")->generalize(ex, query_at(ex, mean_target(ex)));
    EXPECT_FALSE(plan.extrapolated);
    EXPECT_LT((theta(plan.dmp, ex[0].dmp) - th.rowwise().mean()).cwiseAbs().maxCoeff(),
              kRoundingTol * scale(th));
    double tau = 0.0;
    for (const Example& e : ex) tau += e.dmp.tau / static_cast<double>(ex.size());
    EXPECT_NEAR(plan.dmp.tau, tau, kRoundingTol);
  }
}

// On an affine database theta_i = mu + A (t_i - mu_t), Sigma_theta_t = A Sigma_tt and the
// conditioned mean is mu + A Sigma_tt (Sigma_tt + s^2 I)^-1 (t - mu_t). On the 3 x 3 grid
// Sigma_tt (1/(N-1)) is 0.75 h^2 in the plane and 0 normal to it, so at a demo's own target
// |theta - theta_i| = s^2 / (0.75 h^2 + s^2) |theta_i - mu| per component (1.2e-3 for s = 3 mm,
// h = 0.1 m): the bound, attained.
TEST(ProMp, OnAnAffineDatabaseReproducesEachDemoUpToTheTargetNoiseShrinkage) {
  const std::vector<Example> ex = affine_database();
  const Eigen::MatrixXd th = thetas(ex);
  const Eigen::VectorXd mu = th.rowwise().mean();
  const double s2 = kTargetNoise * kTargetNoise, lambda = 0.75 * kSpacing * kSpacing;
  const double shrink = s2 / (lambda + s2);
  const auto m = make_method("promp");
  for (size_t i = 0; i < ex.size(); ++i) {
    const Eigen::VectorXd got = theta(m->generalize(ex, query_at(ex, ex[i].target)).dmp, ex[0].dmp);
    const Eigen::VectorXd err = (got - th.col(static_cast<Eigen::Index>(i))).cwiseAbs();
    const Eigen::VectorXd bound = shrink * (th.col(static_cast<Eigen::Index>(i)) - mu).cwiseAbs();
    EXPECT_LE((err - bound).maxCoeff(), kRoundingTol * scale(th)) << "demo " << i;
    EXPECT_LE((bound - err).maxCoeff(), kRoundingTol * scale(th)) << "demo " << i;  // attained
  }
}

TEST(ProMp, IgnoresTheOffsetNormalToCoplanarTargetsAndRejectsANegativeTau) {
  const std::vector<Example> ex = affine_database();
  const auto m = make_method("promp");
  const Generalization in = m->generalize(ex, query_at(ex, Eigen::Vector3d(0.63, kPlaneY, 0.47)));
  const Generalization off =
      m->generalize(ex, query_at(ex, Eigen::Vector3d(0.63, kPlaneY + 0.5, 0.47)));
  EXPECT_FALSE(in.extrapolated);
  EXPECT_TRUE(off.extrapolated);
  EXPECT_LT((in.dmp.weights - off.dmp.weights).cwiseAbs().maxCoeff(),
            kRoundingTol * scale(thetas(ex)));
  // tau = 1 + 2 tx - 0.5 tz is negative at tx = -1: affine extrapolation, refused
  EXPECT_THROW(m->generalize(ex, query_at(ex, Eigen::Vector3d(-1.0, kPlaneY, 0.5))), Error);
}

// --- contextual-dmp -------------------------------------------------------------------------

// At the demos the posterior mean is m + K (K + s^2 I)^-1 C, C the centred parameters, so the
// error is -s^2 (K + s^2 I)^-1 C: per component at most s^2 / (lambda_min(K) + s^2) |C_p|_2,
// with K built at l = the grid spacing (the median nearest-neighbour distance on the grid).
TEST(ContextualDmp, ReproducesEachDemoWithinTheNuggetBound) {
  for (bool orientation : {false, true}) {
    const std::vector<Example> ex = database(orientation);
    const Eigen::MatrixXd th = thetas(ex);
    const Eigen::Index n = th.cols();
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        k(i, j) =
            std::exp(-(ex[i].target - ex[j].target).squaredNorm() / (2 * kSpacing * kSpacing));
      }
    }
    const double lambda_min =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues().minCoeff();
    const double shrink = kNugget / (lambda_min + kNugget);
    const Eigen::VectorXd spread = (th.colwise() - th.rowwise().mean()).rowwise().norm();
    const auto m = make_method("contextual-dmp");
    for (Eigen::Index i = 0; i < n; ++i) {
      const Generalization plan = m->generalize(ex, query_at(ex, ex[i].target));
      EXPECT_FALSE(plan.extrapolated);
      const Eigen::VectorXd err = (theta(plan.dmp, ex[0].dmp) - th.col(i)).cwiseAbs();
      EXPECT_LE((err - shrink * spread).maxCoeff(), kRoundingTol * scale(th)) << "demo " << i;
    }
  }
}

TEST(ContextualDmp, FarFromTheDataReturnsTheExamplesMean) {
  for (bool orientation : {false, true}) {
    const std::vector<Example> ex = database(orientation);
    const Eigen::MatrixXd th = thetas(ex);
    // 10 m = 100 length scales away: k(t) = exp(-5000) underflows to 0
    const Generalization plan =
        make_method("contextual-dmp")
            ->generalize(ex, query_at(ex, Eigen::Vector3d(10.6, kPlaneY, 0.5)));
    EXPECT_TRUE(plan.extrapolated);
    EXPECT_LT((theta(plan.dmp, ex[0].dmp) - th.rowwise().mean()).cwiseAbs().maxCoeff(),
              kRoundingTol * scale(th));
    for (const auto& [i, w] :
         make_method("contextual-dmp")->blend(ex, Eigen::Vector3d(10.6, kPlaneY, 0.5))) {
      EXPECT_NEAR(w, 1.0 / 9.0, kRoundingTol) << i;
    }
  }
}

}  // namespace
}  // namespace furrow::generalize
