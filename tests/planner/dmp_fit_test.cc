// The forcing-term solve (issue 17): global ridge least squares against independent dense
// solves and closed forms, the reproduction of a min-jerk demo against dmpbbo's figures, and the
// in-place refit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "furrow/planner/dmp.h"

namespace furrow::dmp {
namespace {

// Plain least squares recovers weights whose forcing term lies in the span of the basis, up to
// rounding amplified by the condition number of Phi^T Phi (about 1e7 at 30 kernels: the x
// factor takes the last kernels' columns down to x_end = 0.01) [relative to max |w|].
constexpr double kSpanTol = 1e-6;
// The fit and an independent dense solve of the same normal equations [relative to max |w|].
constexpr double kDenseTol = 1e-8;
// dmpbbo's reproduction error max |rollout - demo| of the 1 s min-jerk demo at 1 kHz, with its
// global least squares (issue 17) [DoF units]: the least-squares fit must do at least as well.
constexpr double kDmpbbo6x50 = 4.6e-5;
constexpr double kDmpbbo3x10 = 4.6e-3;

/// Phi (n_samples x n_basis): x Psi_i(x) / sum_j Psi_j(x), from the kernel formula directly.
Eigen::MatrixXd design_matrix(const Basis& basis, const Eigen::VectorXd& x) {
  Eigen::MatrixXd phi(x.size(), basis.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    double sum = 0.0;
    for (int i = 0; i < basis.size(); ++i) {
      const double d = x(k) - basis.centers(i);
      phi(k, i) = std::exp(-d * d / (2.0 * basis.widths(i) * basis.widths(i)));
      sum += phi(k, i);
    }
    phi.row(k) *= x(k) / sum;
  }
  return phi;
}

Eigen::VectorXd phases(int n_samples, double alpha_x) {
  Eigen::VectorXd x(n_samples);
  for (int k = 0; k < n_samples; ++k) x(k) = std::exp(-alpha_x * k / (n_samples - 1.0));
  return x;
}

/// Minimum-jerk trajectory of n_dofs from 0 to 1 + 0.1 d in 1 s at 1 kHz (bench/dmp_bench.cc).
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

double max_abs_error(const Trajectory& demo, FitMethod method, int n_basis) {
  DmpConfig config;
  config.n_basis = n_basis;
  config.fit = method;
  const DmpParams p = fit(demo, config);
  return (rollout(p, demo.dt()).values - demo.values).cwiseAbs().maxCoeff();
}

TEST(LeastSquaresFit, RecoversWeightsInTheSpanOfTheBasisWithoutRidge) {
  const double alpha_x = alpha_x_for(0.01);
  for (int n_basis : {10, 30}) {
    const Basis basis = Basis::equally_spaced_in_time(n_basis, alpha_x);
    const Eigen::VectorXd x = phases(700, alpha_x);
    Eigen::MatrixXd w_true(2, n_basis);
    for (int i = 0; i < n_basis; ++i) w_true.col(i) << 100.0 * std::sin(1.3 * i), 50.0 - 7.0 * i;
    const Eigen::MatrixXd f = design_matrix(basis, x) * w_true.transpose();
    const Eigen::MatrixXd w = forcing_weights(basis, x, f, FitMethod::kLeastSquares, 0.0);
    EXPECT_LE((w - w_true).cwiseAbs().maxCoeff(), kSpanTol * w_true.cwiseAbs().maxCoeff()) << n_basis;
  }
}

TEST(LeastSquaresFit, EqualsADenseRidgeSolveByFullPivotQr) {
  const double alpha_x = alpha_x_for(0.01);
  const Basis basis = Basis::equally_spaced_in_time(8, alpha_x);
  const Eigen::VectorXd x = phases(200, alpha_x);
  Eigen::MatrixXd f(x.size(), 3);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double s = k / (x.size() - 1.0);
    f.row(k) << std::sin(6.0 * s), 10.0 * s * (1.0 - s), std::exp(-3.0 * s) - 0.5;
  }
  const Eigen::MatrixXd phi = design_matrix(basis, x);
  // kRidge, and a ridge large enough to move the weights well past kDenseTol
  for (double ridge : {kRidge, 1e-3}) {
    const double lambda = ridge * (phi.transpose() * phi).trace() / basis.size();
    // min |Phi w - f|^2 + lambda |w|^2 as one stacked least-squares problem [Phi; sqrt(lambda) I]
    Eigen::MatrixXd a(phi.rows() + basis.size(), basis.size());
    a << phi, std::sqrt(lambda) * Eigen::MatrixXd::Identity(basis.size(), basis.size());
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(a.rows(), f.cols());
    b.topRows(f.rows()) = f;
    const Eigen::MatrixXd expected = a.fullPivHouseholderQr().solve(b).transpose();
    const Eigen::MatrixXd w = forcing_weights(basis, x, f, FitMethod::kLeastSquares, ridge);
    EXPECT_LE((w - expected).cwiseAbs().maxCoeff(), kDenseTol * expected.cwiseAbs().maxCoeff()) << ridge;
    // and the ridge's bias is the closed form (G + lambda I)^-1 G w_ls of the plain solution
    const Eigen::MatrixXd g = phi.transpose() * phi;
    const Eigen::MatrixXd w_ls = forcing_weights(basis, x, f, FitMethod::kLeastSquares, 0.0);
    const Eigen::MatrixXd biased =
        ((g + lambda * Eigen::MatrixXd::Identity(basis.size(), basis.size())).inverse() * g * w_ls.transpose()).transpose();
    EXPECT_LE((w - biased).cwiseAbs().maxCoeff(), kDenseTol * expected.cwiseAbs().maxCoeff()) << ridge;
  }
}

TEST(LwrFit, EqualsThePerKernelClosedForm) {
  const double alpha_x = alpha_x_for(0.01);
  const Basis basis = Basis::equally_spaced_in_time(12, alpha_x);
  const Eigen::VectorXd x = phases(300, alpha_x);
  Eigen::MatrixXd f(x.size(), 2);
  for (Eigen::Index k = 0; k < x.size(); ++k) f.row(k) << std::cos(5.0 * x(k)), x(k) * x(k);
  const Eigen::MatrixXd w = forcing_weights(basis, x, f, FitMethod::kLwr);
  for (int i = 0; i < basis.size(); ++i) {
    for (Eigen::Index d = 0; d < f.cols(); ++d) {
      double num = 0.0, den = 0.0;
      for (Eigen::Index k = 0; k < x.size(); ++k) {
        const double psi = basis.value(i, x(k));
        num += psi * x(k) * f(k, d);
        den += psi * x(k) * x(k);
      }
      EXPECT_NEAR(w(d, i), num / den, kDenseTol * std::abs(num / den) + 1e-300) << i << " " << d;
    }
  }
}

TEST(LeastSquaresFit, ReproducesAMinJerkDemoAsWellAsDmpbbo) {
  EXPECT_LE(max_abs_error(min_jerk_demo(6), FitMethod::kLeastSquares, 50), kDmpbbo6x50);
  EXPECT_LE(max_abs_error(min_jerk_demo(3), FitMethod::kLeastSquares, 10), kDmpbbo3x10);
}

TEST(LeastSquaresFit, OrientationUsesTheSameSolve) {
  // the orientation DMP has the same forcing-term structure (epsilon = x) and the same option:
  // both methods reproduce a min-jerk turn about z
  Trajectory demo = min_jerk_demo(2);
  demo.names.insert(demo.names.end(), {"qw", "qx", "qy", "qz"});
  demo.values.conservativeResize(Eigen::NoChange, 6);
  for (int k = 0; k < demo.n_samples(); ++k) {
    const double a = 0.8 * demo.values(k, 0);  // a turn about z of 0.8 rad, min-jerk in time
    demo.values.block<1, 4>(k, 2) << std::cos(a / 2), 0.0, 0.0, std::sin(a / 2);
  }
  for (FitMethod m : {FitMethod::kLwr, FitMethod::kLeastSquares}) {
    DmpConfig config;
    config.fit = m;
    const DmpParams p = fit(demo, config);
    const Trajectory r = rollout(p, demo.dt());
    double angle = 0.0;
    for (int k = 0; k < demo.n_samples(); ++k) {
      const Eigen::Quaterniond a(demo.values(k, 2), demo.values(k, 3), demo.values(k, 4), demo.values(k, 5));
      const Eigen::Quaterniond b(r.values(k, 2), r.values(k, 3), r.values(k, 4), r.values(k, 5));
      angle = std::max(angle, a.angularDistance(b));
    }
    EXPECT_LT(angle, 1e-2) << to_string(m);  // [rad]: both reproduce the turn
  }
}

TEST(Fit, IntoExistingParamsEqualsAFreshFit) {
  for (FitMethod m : {FitMethod::kLwr, FitMethod::kLeastSquares}) {
    DmpConfig config;
    config.fit = m;
    DmpParams p;
    fit(min_jerk_demo(6), config, p);   // a larger fit first: the refit must resize
    config.n_basis = 10;
    fit(min_jerk_demo(3), config, p);
    EXPECT_EQ(to_bytes(p), to_bytes(fit(min_jerk_demo(3), config)));
  }
}

TEST(Fit, ParseFitMethodRoundTripsAndRejectsUnknownNames) {
  for (FitMethod m : {FitMethod::kLwr, FitMethod::kLeastSquares}) EXPECT_EQ(parse_fit_method(to_string(m)), m);
  try {
    parse_fit_method("ridge");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected lwr or ls, got 'ridge'"), std::string::npos);
  }
}

}  // namespace
}  // namespace furrow::dmp
