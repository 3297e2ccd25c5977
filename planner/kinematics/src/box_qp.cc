#include "furrow/kinematics/box_qp.h"

#include <algorithm>
#include <cassert>

namespace furrow::kinematics {

namespace {

// 0.5 x^T H x + g^T x, with hx as scratch (no allocation)
double objective(const Eigen::Ref<const Eigen::MatrixXd>& h,
                 const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::VectorXd& x,
                 Eigen::VectorXd& hx) {
  hx.noalias() = h * x;
  return 0.5 * x.dot(hx) + g.dot(x);
}

}  // namespace

BoxQpWorkspace::BoxQpWorkspace(int n) { resize(n); }

void BoxQpWorkspace::resize(int n) {
  h_free.setZero(n, n);
  // factor the identity to size the storage: moving in LLT(n) copied its uninitialised m_info
  // (UBSan: an invalid ComputationInfo load)
  llt.compute(Eigen::MatrixXd::Identity(n, n));
  grad.setZero(n);
  step.setZero(n);
  trial.setZero(n);
  hx.setZero(n);
  clamped.setConstant(n, false);
}

BoxQpResult solve_box_qp(const Eigen::Ref<const Eigen::MatrixXd>& h,
                         const Eigen::Ref<const Eigen::VectorXd>& g,
                         const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper,
                         Eigen::Ref<Eigen::VectorXd> x, BoxQpWorkspace& ws, int max_iterations,
                         double tolerance) {
  const Eigen::Index n = x.size();
  assert(ws.grad.size() == n && "BoxQpWorkspace sized for another n");
  constexpr double kArmijo = 0.1;  // sufficient-decrease fraction [-]
  constexpr double kBacktrack = 0.5;
  constexpr int kMaxLineSearch = 30;

  BoxQpResult result;
  x = x.cwiseMax(lower).cwiseMin(upper);
  ws.trial = x;
  double f = objective(h, g, ws.trial, ws.hx);

  for (int it = 0; it < max_iterations; ++it) {
    result.iterations = it + 1;

    // gradient and the set held at a bound
    ws.grad.noalias() = h * x;
    ws.grad += g;
    double projected_gradient = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool at_lower = x[i] <= lower[i] && ws.grad[i] > 0.0;
      const bool at_upper = x[i] >= upper[i] && ws.grad[i] < 0.0;
      ws.clamped[i] = at_lower || at_upper;
      if (!ws.clamped[i]) projected_gradient = std::max(projected_gradient, std::abs(ws.grad[i]));
    }
    if (projected_gradient <= tolerance) {
      result.converged = true;
      break;
    }

    // Newton step on the free variables (clamped rows/cols replaced by identity)
    ws.h_free = h;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!ws.clamped[i]) continue;
      ws.h_free.row(i).setZero();
      ws.h_free.col(i).setZero();
      ws.h_free(i, i) = 1.0;
    }
    ws.llt.compute(ws.h_free);
    for (Eigen::Index i = 0; i < n; ++i) ws.step[i] = ws.clamped[i] ? 0.0 : -ws.grad[i];
    ws.llt.solveInPlace(ws.step);

    // projected line search (Armijo along the projection arc)
    double alpha = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < kMaxLineSearch; ++ls) {
      ws.trial = (x + alpha * ws.step).cwiseMax(lower).cwiseMin(upper);
      const double f_trial = objective(h, g, ws.trial, ws.hx);
      const double decrease = ws.grad.dot(ws.trial - x);  // < 0 for a descent direction
      if (f_trial <= f + kArmijo * decrease) {
        accepted = true;
        f = f_trial;
        break;
      }
      alpha *= kBacktrack;
    }
    if (!accepted) break;  // no progress possible at machine precision
    const bool moved = (ws.trial - x).lpNorm<Eigen::Infinity>() > 0.0;
    x = ws.trial;
    if (!moved) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace furrow::kinematics
